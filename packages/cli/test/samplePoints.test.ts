import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { FreeFormDeformation } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { animlab, root, scratch } from "./runAnimlab.js";

/**
 * `animlab sample` on FFD point sets (issue 16 point 5): a point list (.json, .csv) or an OBJ
 * read in double precision, deformed and printed as the shortest decimals that read back as the
 * same doubles; welding only on request (--weld), identical corners of a triangle soup (STL).
 */

/** A unit-cube lattice, 1 × 1 × 1 (trilinear), whose corner P_111 moves by (0.5, 0, 0). */
const scene = (mesh: string) => ({
  version: 1,
  kind: "ffd",
  mesh: { type: "file", path: mesh },
  lattice: {
    divisions: [1, 1, 1],
    frame: { origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1] },
  },
  animation: {
    duration: 1,
    fps: 1,
    keyframes: [{ time: 0, moves: [{ point: [1, 1, 1], offset: [0.5, 0, 0] }] }],
  },
});

/** Inside (moved by 0.5 s t u along x), on the face s = 0 (not moved), outside (unchanged). */
const POINTS = [
  [0.1, 0.2, 0.3],
  [0, 0.7, 0.3],
  [5.123456789012345, -2.000000000000001, 3e-300],
  [0.1234567890123456, 0.9876543210987654, 0.5000000000000001],
];

/** The reference: core's FreeFormDeformation on the same lattice and control points, in double. */
function coreDeformed(points: number[][]): number[] {
  const ffd = new FreeFormDeformation({
    origin: [0, 0, 0],
    s: [1, 0, 0],
    t: [0, 1, 0],
    u: [0, 0, 1],
    l: 1,
    m: 1,
    n: 1,
  });
  ffd.moveControlPoint(ffd.index(1, 1, 1), 0.5, 0, 0);
  const flat = points.flat();
  return Array.from(ffd.deform(ffd.bind(flat), new Float64Array(flat.length)));
}

function sampleIn(
  dir: string,
  files: Record<string, string>,
  args: string[] = [],
  mesh = Object.keys(files)[0]!,
) {
  for (const [name, text] of Object.entries(files)) writeFileSync(join(dir, name), text);
  writeFileSync(join(dir, "scene.json"), JSON.stringify(scene(mesh)));
  return animlab(["sample", join(dir, "scene.json"), ...args]);
}

describe("animlab sample on FFD point sets", () => {
  it("a CSV point list: every point deformed in double precision, printed to round-trip", () => {
    const run = sampleIn(scratch("points"), {
      "points.csv": `x,y,z\n${POINTS.map((p) => p.join(",")).join("\n")}\n`,
    });
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    const sample = JSON.parse(run.stdout);
    expect(sample.vertexCount).toBe(4);
    expect(sample.triangleCount).toBe(0);
    const positions: number[] = sample.frames[0].positions;
    // Bit for bit core's double-precision result.
    expect(positions).toEqual(coreDeformed(POINTS));
    // The closed form of the trilinear lattice: x' = x + 0.5 s t u.
    expect(Math.abs(positions[0]! - (0.1 + 0.5 * 0.1 * 0.2 * 0.3))).toBeLessThanOrEqual(2 ** -55);
    expect(positions.slice(1, 3)).toEqual([0.2, 0.3]);
    // On the face s = 0 and outside the lattice: the input's own doubles, every digit.
    expect(positions.slice(3, 9)).toEqual([0, 0.7, 0.3, 5.123456789012345, -2.000000000000001, 3e-300]);
    const q = POINTS[3]!;
    expect(positions[9]).toBe(coreDeformed(POINTS)[9]);
    expect(Math.abs(positions[9]! - (q[0]! + 0.5 * q[0]! * q[1]! * q[2]!))).toBeLessThanOrEqual(2 ** -53);
    expect(positions.slice(10)).toEqual([q[1], q[2]]);
    // The printed text is the shortest round-trip decimal (not float32: 0.1 stays 0.1).
    expect(run.stdout).toContain(
      '"positions":[0.10300000000000001,0.2,0.3,0,0.7,0.3,5.123456789012345,-2.000000000000001,3e-300,',
    );
  });

  it("JSON ([[x,y,z]] or {points}), CSV and an OBJ of vertices only give the same numbers", () => {
    const dir = scratch("points");
    const outputs = [
      sampleIn(dir, { "a.json": JSON.stringify(POINTS) }),
      sampleIn(dir, { "b.json": JSON.stringify({ points: POINTS }) }),
      sampleIn(dir, { "c.csv": POINTS.map((p) => p.join(", ")).join("\r\n") }),
      sampleIn(dir, { "d.obj": POINTS.map((p) => `v ${p.join(" ")}`).join("\n") }),
    ].map((run) => {
      expect(run.stderr).toBe("");
      return JSON.parse(run.stdout).frames;
    });
    for (const frames of outputs.slice(1)) expect(frames).toEqual(outputs[0]);
    expect(outputs[0][0].positions).toEqual(coreDeformed(POINTS));
  });

  it("--points deforms another file with the scene's lattice; --digits still rounds", () => {
    const dir = scratch("points");
    writeFileSync(join(dir, "other.csv"), "0.1,0.2,0.3\n");
    const run = sampleIn(dir, { "points.json": JSON.stringify(POINTS) }, [
      "--points",
      join(dir, "other.csv"),
    ]);
    expect(JSON.parse(run.stdout).frames[0].positions).toEqual(coreDeformed([POINTS[0]!]));
    const rounded = sampleIn(dir, { "points.json": JSON.stringify(POINTS) }, ["--digits", "3"]);
    expect(JSON.parse(rounded.stdout).frames[0].positions.slice(0, 3)).toEqual([0.103, 0.2, 0.3]);
  });

  it("an OBJ mesh is read as doubles, with its own vertices: no silent merge of near ones", () => {
    // Two triangles sharing an edge, and a third whose first corner is 1e-6 from vertex 1.
    const obj = [
      "v 0.1 0.2 0.3",
      "v 0.9 0.2 0.3",
      "v 0.1 0.8 0.3",
      "v 0.9 0.8 0.3",
      "v 0.100001 0.2 0.3",
      "v 0.5 0.5 0.9",
      "f 1 2 3",
      "f 2 4 3",
      "f 5 6 3",
    ].join("\n");
    const dir = scratch("points");
    const plain = JSON.parse(sampleIn(dir, { "m.obj": obj }).stdout);
    expect(plain.vertexCount).toBe(6);
    expect(plain.triangleCount).toBe(3);
    // The first vertex's x: 0.1 as a double (three's OBJLoader gives 0.10000000149011612) and deformed.
    const ffd = coreDeformed([[0.1, 0.2, 0.3]]);
    expect(plain.frames[0].positions.slice(0, 3)).toEqual(ffd);
    expect(plain.frames[0].positions[12]).toBe(coreDeformed([[0.100001, 0.2, 0.3]])[0]);
    const welded = JSON.parse(sampleIn(dir, { "m.obj": obj }, ["--weld", "1e-5"]).stdout);
    expect(welded.vertexCount).toBe(5);
    expect(welded.triangleCount).toBe(3);
    expect(welded.frames[0].positions.slice(0, 3)).toEqual(ffd);
    // A tolerance below the distance joins nothing.
    expect(JSON.parse(sampleIn(dir, { "m.obj": obj }, ["--weld", "1e-7"]).stdout).vertexCount).toBe(6);
  });

  it("a PLY mesh keeps the precision its properties declare: double as doubles, float as float32", () => {
    const ply = (type: string, format = "ascii") =>
      [
        "ply",
        `format ${format} 1.0`,
        "element vertex 4",
        `property ${type} x`,
        `property ${type} y`,
        `property ${type} z`,
        "element face 2",
        "property list uchar int vertex_indices",
        "end_header",
        "0.1 0.2 0.3",
        "0.9 0.2 0.3",
        "0.1 0.8 0.3",
        "0.1234567890123456 0.9876543210987654 0.5000000000000001",
        "3 0 1 2",
        "3 1 3 2",
      ].join("\n");
    const corners = [
      [0.1, 0.2, 0.3],
      [0.9, 0.2, 0.3],
      [0.1, 0.8, 0.3],
      [0.1234567890123456, 0.9876543210987654, 0.5000000000000001],
    ];
    const dir = scratch("ply");
    const doubles = JSON.parse(sampleIn(dir, { "m.ply": ply("double") }).stdout);
    expect(doubles.vertexCount).toBe(4);
    expect(doubles.triangleCount).toBe(2);
    // Every digit the file wrote: 0.1 is the double 0.1, not float32's 0.10000000149011612.
    expect(doubles.frames[0].positions).toEqual(coreDeformed(corners));
    const floats = JSON.parse(sampleIn(dir, { "f.ply": ply("float") }).stdout);
    expect(floats.frames[0].positions).toEqual(coreDeformed(corners.map((p) => p.map(Math.fround))));
  });

  it("an STL triangle soup joins identical corners only (a tetrahedron: 12 corners, 4 vertices)", () => {
    const corners = [
      [0, 0, 0],
      [0.5, 0, 0],
      [0, 0.5, 0],
      [0, 0, 0.5],
    ];
    const faces = [
      [0, 2, 1],
      [0, 1, 3],
      [0, 3, 2],
      [1, 2, 3],
    ];
    const facet = (f: number[]) =>
      `facet normal 0 0 0\nouter loop\n${f.map((v) => `vertex ${corners[v]!.join(" ")}`).join("\n")}\nendloop\nendfacet\n`;
    const stl = `solid t\n${faces.map(facet).join("")}endsolid t\n`;
    const sample = JSON.parse(sampleIn(scratch("points"), { "t.stl": stl }).stdout);
    expect(sample.vertexCount).toBe(4);
    expect(sample.triangleCount).toBe(4);
  });

  it("the built-in teapot is as before: 2073 vertices, as the studio builds it", () => {
    const teapot = JSON.parse(
      animlab(["sample", join(root, "examples/ffd-teapot-squash.json"), "--summary"]).stdout,
    );
    expect(teapot.vertexCount).toBe(2073);
  });

  it("names what is wrong: a CSV line, a JSON entry, a --weld value, --points on a path scene", () => {
    const dir = scratch("points");
    const csv = sampleIn(dir, { "bad.csv": "x,y,z\n0,0,0\n1,two,3\n" });
    expect(csv.code).toBe(2);
    expect(csv.stderr).toMatch(/bad\.csv: line 3: "two" is not a finite number/);
    const short = sampleIn(dir, { "short.csv": "0,0,0\n1,2\n" });
    expect(short.stderr).toMatch(/short\.csv: line 2: 2 values; a point is x,y,z \(3 values\)/);
    const json = sampleIn(dir, {
      "bad.json": JSON.stringify({
        points: [
          [0, 0, 0],
          [1, 2],
        ],
      }),
    });
    expect(json.code).toBe(2);
    expect(json.stderr).toMatch(/bad\.json: points\[1\] must be a point \[x, y, z\]; got \[1,2\]/);
    const empty = sampleIn(dir, { "empty.csv": "# nothing\n" });
    expect(empty.stderr).toMatch(/empty\.csv: no points in the point list/);
    const weld = sampleIn(dir, { "p.csv": "0,0,0\n" }, ["--weld", "-1"]);
    expect(weld.code).toBe(2);
    expect(weld.stderr).toMatch(/--weld expects a distance >= 0 in scene units, got "-1"/);
    const path = animlab([
      "sample",
      join(root, "examples/path-reference.json"),
      "--points",
      join(dir, "p.csv"),
    ]);
    expect(path.code).toBe(2);
    expect(path.stderr).toMatch(/--points applies to an FFD scene; this is a "path" scene/);
    // Drawing and export need triangles: a point set is refused with the reason.
    const render = animlab(["export", join(dir, "scene.json"), "-o", join(dir, "x.obj")]);
    expect(render.code).toBe(2);
    expect(render.stderr).toMatch(/a point list has no faces; `animlab sample` deforms a point set/);
  });
});
