import { mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { CliError, EXIT_BAD_INPUT } from "../src/exitCodes.js";
import { loadFfdMesh } from "../src/meshes.js";
import { animlab } from "./runAnimlab.js";

// Malformed and hostile OBJ, STL and PLY meshes (what an FFD scene's mesh.path may name): each
// is one clear line (exit code 2) in bounded memory; well-formed files of each flavour load.
const dir = mkdtempSync(join(tmpdir(), "animlab-hostile-"));
const scene = join(dir, "scene.json");

function file(name: string, content: string | Uint8Array): string {
  writeFileSync(join(dir, name), content);
  return name;
}

function load(name: string) {
  return loadFfdMesh({ type: "file", path: name }, scene);
}

const f32 = (...values: number[]) => new Uint8Array(new Float32Array(values).buffer);
const u32 = (value: number) => new Uint8Array(new Uint32Array([value]).buffer);
const concat = (...parts: (string | Uint8Array)[]) =>
  Buffer.concat(parts.map((p) => (typeof p === "string" ? Buffer.from(p, "latin1") : Buffer.from(p))));
const plyHeader = (format: string, vertices: number | string, faces?: number) =>
  `ply\nformat ${format} 1.0\nelement vertex ${vertices}\nproperty float x\nproperty float y\nproperty float z\n${
    faces === undefined ? "" : `element face ${faces}\nproperty list uchar int vertex_indices\n`
  }end_header\n`;
const asciiStl = (vertex: string) =>
  `solid t\nfacet normal 0 0 1\nouter loop\nvertex ${vertex}\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n`;

const HOSTILE: [string, string | Uint8Array, RegExp][] = [
  ["truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1", /line 3: a vertex needs 3 coordinates, got 2/],
  [
    "nan.obj",
    "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
    /line 2: vertex coordinate "nan" is not a finite number/,
  ],
  ["infinite.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", /line 2: vertex coordinate "1e999"/],
  [
    "range.obj",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 999\n",
    /line 4: face index 999 is out of range \(3 vertices\)/,
  ],
  ["billions.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4000000000\n", /face index 4000000000 is out of range/],
  [
    "relative.obj",
    "v 0 0 0\nv 1 0 0\nf -1 -2 -5\n",
    /line 3: relative face index -5 is before the first vertex/,
  ],
  [
    "letters.obj",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n",
    /line 4: face index "two" is not a vertex number/,
  ],
  ["empty.obj", "", /no faces in the OBJ file/],
  [
    "binary.obj",
    new Uint8Array(1024).map((_, i) => i % 256),
    /not a text OBJ file \(binary data at character 0\)/,
  ],
  [
    "billions.stl",
    concat(new Uint8Array(80), u32(1_000_000_000), new Uint8Array(50)),
    /binary STL header claims 1000000000 triangles \(50000000084 bytes\) but the file has 134 bytes/,
  ],
  ["short.stl", new Uint8Array(40), /not an STL file: 40 bytes/],
  ["nan.stl", asciiStl("nan 0 0"), /line 4: vertex coordinate "nan" is not a finite number/],
  ["truncated.stl", asciiStl("0 0 0").slice(0, 70), /truncated ASCII STL/],
  [
    "billions-ascii.ply",
    `${plyHeader("ascii", 4_000_000_000, 1)}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n`,
    /PLY header claims 4000000000 vertex and 1 face lines but 4 follow it/,
  ],
  [
    "billions-binary.ply",
    concat(plyHeader("binary_little_endian", 4_000_000_000), f32(0, 0, 0, 1, 0, 0, 0, 1, 0)),
    /claims 4000000000 vertex \(at least 48000000000 bytes\) but 36 bytes follow it/,
  ],
  [
    "count.ply",
    `${plyHeader("ascii", "1e99")}0 0 0\n`,
    /element "vertex" has count "1e99", not a whole number/,
  ],
  ["truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", /truncated PLY header/],
  [
    "range.ply",
    `${plyHeader("ascii", 3, 1)}0 0 0\n1 0 0\n0 1 0\n3 0 1 70000\n`,
    /triangle index 70000 is out of range \(3 vertices\)/,
  ],
  [
    "nan.ply",
    `${plyHeader("ascii", 3, 1)}0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n`,
    /vertex 1 has a coordinate that is not a finite number/,
  ],
  ["format.ply", "ply\nformat fancy 1.0\nend_header\n", /unknown PLY format "fancy"/],
  ["notply.ply", "plx\nend_header\n", /not a PLY file/],
];

describe("hostile mesh imports", () => {
  it.each(HOSTILE)("%s: one clear line, exit code 2, bounded memory", (name, content, expected) => {
    file(name, content);
    const before = process.memoryUsage();
    let caught: unknown;
    try {
      load(name);
    } catch (error) {
      caught = error;
    }
    const after = process.memoryUsage();
    expect(caught).toBeInstanceOf(CliError);
    const error = caught as CliError;
    expect(error.exitCode).toBe(EXIT_BAD_INPUT);
    expect(error.message).toContain(join(dir, name));
    expect(error.message).toMatch(expected);
    expect(error.message).not.toContain("\n");
    // No allocation from a claimed size: well under 64 MB more than before.
    expect(after.rss - before.rss).toBeLessThan(64 * 1024 * 1024);
    expect(after.arrayBuffers - before.arrayBuffers).toBeLessThan(64 * 1024 * 1024);
  });

  it("well-formed OBJ, ASCII and binary STL, ASCII and binary PLY still load, with their triangles", () => {
    const triangle = [
      [0, 0, 0],
      [1, 0, 0],
      [0, 1, 0],
    ];
    const cases: [string, string | Uint8Array][] = [
      ["ok.obj", "# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 -1//1\n"],
      ["ok-ascii.stl", asciiStl("0 0 0")],
      [
        "ok-binary.stl",
        concat(new Uint8Array(80), u32(1), f32(0, 0, 1, ...triangle.flat()), new Uint8Array(2)),
      ],
      ["ok-ascii.ply", `${plyHeader("ascii", 3, 1)}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n`],
      [
        "ok-binary.ply",
        concat(
          plyHeader("binary_little_endian", 3, 1),
          f32(...triangle.flat()),
          new Uint8Array([3]),
          new Uint8Array(new Int32Array([0, 1, 2]).buffer),
        ),
      ],
    ];
    for (const [name, content] of cases) {
      file(name, content);
      const mesh = load(name);
      expect(mesh.indices.length, name).toBe(3);
      const corners = Array.from(mesh.indices, (i) => Array.from(mesh.positions.subarray(3 * i, 3 * i + 3)));
      expect(corners.sort(), name).toEqual(triangle.map((p) => [...p]).sort());
    }
  });

  it("the animlab command prints the one line and exits 2", () => {
    file("billions-cli.stl", concat(new Uint8Array(80), u32(4_000_000_000), new Uint8Array(50)));
    writeFileSync(
      scene,
      JSON.stringify({ version: 1, kind: "ffd", mesh: { type: "file", path: "billions-cli.stl" } }),
    );
    const result = animlab(["sample", scene, "--summary"]);
    expect(result.code).toBe(2);
    expect(result.stdout).toBe("");
    expect(result.stderr).toBe(
      `animlab: ${join(dir, "billions-cli.stl")}: binary STL header claims 4000000000 triangles (200000000084 bytes) but the file has 134 bytes\n`,
    );
  });
});
