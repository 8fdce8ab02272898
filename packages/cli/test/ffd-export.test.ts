import { readFileSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { Document, NodeIO } from "@gltf-transform/core";
import type { BufferGeometry, Mesh } from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { OBJLoader } from "three/addons/loaders/OBJLoader.js";
import { beforeAll, describe, expect, it } from "vitest";
import { animlab, root, scratch as scratchDir } from "./runAnimlab.js";

// `animlab export`: the built executable on the repository's FFD examples. The reference values
// are `animlab sample` (core's sampleFfdScene), printed as JSON (float64 round trip).
const rod = join(root, "examples", "ffd-twisting-rod.json");
const scratch = () => scratchDir("ffd-export");

interface Sample {
  vertexCount: number;
  triangleCount: number;
  frames: { time: number; positions: number[] }[];
}

/** The distance from x to the next float32 (one rounding step). */
function ulp32(x: number): number {
  const f = Math.abs(Math.fround(x));
  if (f === 0) return 2 ** -149;
  return 2 ** (Math.floor(Math.log2(f)) - 23);
}

function parseGltf(bytes: Uint8Array): Promise<{
  scene: { traverse(f: (o: unknown) => void): void };
  animations: { tracks: { name: string; times: Float32Array; values: Float32Array }[] }[];
}> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(buffer as ArrayBuffer, "", resolve as never, reject),
  );
}

function firstMesh(scene: { traverse(f: (o: unknown) => void): void }): Mesh {
  let found: Mesh | null = null;
  scene.traverse((object) => {
    if (!found && (object as Mesh).isMesh) found = object as Mesh;
  });
  if (!found) throw new Error("no mesh");
  return found;
}

let sample: Sample;
beforeAll(() => {
  const run = animlab(["sample", rod]);
  expect(run.code).toBe(0);
  sample = JSON.parse(run.stdout);
});

describe("animlab export: OBJ", { timeout: 120_000 }, () => {
  it("writes every vertex of frame 48 (t = 2 s) exactly as core computes it, with normals and the triangles", () => {
    const out = join(scratch(), "rod.obj");
    const run = animlab(["export", rod, "-o", out, "--frame", "48"]);
    expect(run.code).toBe(0);
    expect(run.stderr).toBe(`wrote ${out} (2354 vertices, 4704 triangles, 1 frame)\n`);
    const text = readFileSync(out, "utf8");
    const expected = sample.frames[48]!.positions;
    expect(sample.frames[48]!.time).toBe(2);
    // The printed decimals round-trip float64: parsing them gives core's values exactly.
    const v = text.split("\n").filter((line) => line.startsWith("v "));
    expect(v).toHaveLength(sample.vertexCount);
    const printed = v.flatMap((line) => line.slice(2).split(" ").map(Number));
    expect(printed).toEqual(expected);
    const vn = text.split("\n").filter((line) => line.startsWith("vn "));
    expect(vn).toHaveLength(sample.vertexCount);
    for (const line of vn) expect(Math.hypot(...line.slice(3).split(" ").map(Number))).toBeCloseTo(1, 6);
    const faces = text
      .split("\n")
      .filter((line) => line.startsWith("f "))
      .map((line) =>
        line
          .slice(2)
          .split(" ")
          .map((corner) => Number(corner.split("/")[0]) - 1),
      );
    expect(faces).toHaveLength(sample.triangleCount);
    // three.js's OBJLoader (float32 attributes): each face corner is the float32 rounding.
    const group = new OBJLoader().parse(text);
    const geometry = (group.children[0] as Mesh).geometry as BufferGeometry;
    const loaded = geometry.getAttribute("position").array as Float32Array;
    expect(loaded.length).toBe(9 * faces.length);
    faces.flat().forEach((vertex, corner) => {
      for (let a = 0; a < 3; a++) expect(loaded[3 * corner + a]).toBe(Math.fround(expected[3 * vertex + a]!));
    });
    expect(geometry.getAttribute("normal").count).toBe(3 * faces.length);
  });

  it("refuses an animation in OBJ, an existing file without --force, a frame out of range, and a path scene", () => {
    const dir = scratch();
    const out = join(dir, "rod.obj");
    const animation = animlab(["export", rod, "-o", out, "--animation"]);
    expect(animation.code).toBe(2);
    expect(animation.stderr).toMatch(/OBJ holds one mesh, not an animation/);
    writeFileSync(out, "keep");
    const exists = animlab(["export", rod, "-o", out]);
    expect(exists.code).toBe(2);
    expect(exists.stderr).toMatch(/exists; pass --force/);
    expect(readFileSync(out, "utf8")).toBe("keep");
    expect(animlab(["export", rod, "-o", out, "--force", "--time", "4"]).code).toBe(0);
    expect(
      readFileSync(out, "utf8")
        .split("\n")
        .filter((l) => l.startsWith("v "))
        .flatMap((l) => l.slice(2).split(" ").map(Number)),
    ).toEqual(sample.frames.at(-1)!.positions);
    const range = animlab(["export", rod, "-o", join(dir, "x.obj"), "--frame", "97"]);
    expect(range.code).toBe(2);
    expect(range.stderr).toBe(
      'animlab: --frame: expected a frame number in [0, 96] (97 frames at 24 fps); got "97"\n',
    );
    const both = animlab(["export", rod, "-o", join(dir, "x.obj"), "--frame", "1", "--time", "1"]);
    expect(both.code).toBe(2);
    const path = animlab(["export", join(root, "examples", "path-reference.json"), "-o", join(dir, "x.obj")]);
    expect(path.code).toBe(2);
    expect(path.stderr).toMatch(/a path scene has no mesh to export/);
    const huge = animlab([
      "export",
      rod,
      "-o",
      join(dir, "x.glb"),
      "--animation",
      "--fps",
      "240",
      "--duration",
      "100",
    ]);
    expect(huge.code).toBe(2);
    expect(huge.stderr).toBe(
      "animlab: --animation: 24001 frames of 2354 vertices make about 3491 MiB (limit 1024 MiB); lower --fps or --duration\n",
    );
    const type = animlab(["export", rod, "-o", join(dir, "x.stl")]);
    expect(type.code).toBe(2);
    expect(type.stderr).toMatch(/unsupported export type "\.stl"; use \.obj, \.glb or \.gltf/);
  });
});

describe("animlab export: glTF", { timeout: 120_000 }, () => {
  it("writes a GLB of one frame: positions are the float32 rounding of core's, read by glTF Transform and three.js", async () => {
    const out = join(scratch(), "rod.glb");
    expect(animlab(["export", rod, "-o", out, "--time", "2"]).code).toBe(0);
    const expected = Float32Array.from(sample.frames[48]!.positions);
    const bytes = new Uint8Array(readFileSync(out));
    const document = await new NodeIO().readBinary(bytes);
    const primitive = document.getRoot().listMeshes()[0]!.listPrimitives()[0]!;
    expect(primitive.getAttribute("POSITION")!.getArray()).toEqual(expected);
    expect(primitive.getAttribute("NORMAL")!.getCount()).toBe(sample.vertexCount);
    expect(primitive.getIndices()!.getCount()).toBe(3 * sample.triangleCount);
    expect(primitive.listTargets()).toHaveLength(0);
    const gltf = await parseGltf(bytes);
    const mesh = firstMesh(gltf.scene);
    const position = mesh.geometry.getAttribute("position");
    expect(position.count).toBe(sample.vertexCount);
    for (let v = 0; v < position.count; v++)
      expect([position.getX(v), position.getY(v), position.getZ(v)]).toEqual(
        Array.from(expected.subarray(3 * v, 3 * v + 3)),
      );
    expect(mesh.geometry.getIndex()!.count).toBe(3 * sample.triangleCount);
  });

  it("writes the animation as one morph target per frame, shown one at a time at the frame times", async () => {
    const out = join(scratch(), "rod-animation.glb");
    const run = animlab(["export", rod, "-o", out, "--animation"]);
    expect(run.code).toBe(0);
    expect(run.stderr).toMatch(/97 frames as morph targets/);
    const frames = sample.frames;
    const bytes = new Uint8Array(readFileSync(out));
    const document = await new NodeIO().readBinary(bytes);
    const primitive = document.getRoot().listMeshes()[0]!.listPrimitives()[0]!;
    const targets = primitive.listTargets();
    expect(targets).toHaveLength(frames.length);
    const base = primitive.getAttribute("POSITION")!.getArray() as Float32Array;
    expect(base).toEqual(Float32Array.from(frames[0]!.positions));
    for (const f of [0, 1, 48, 96]) {
      const delta = targets[f]!.getAttribute("POSITION")!.getArray() as Float32Array;
      frames[f]!.positions.forEach((x, i) => {
        // A reader adds the displacement in float32: core's value, the stored displacement
        // and the sum are each rounded once (half a step each), so frame f is within 1.5
        // float32 steps of the largest of them.
        const step = 1.5 * ulp32(Math.max(Math.abs(x), Math.abs(base[i]!), Math.abs(delta[i]!)));
        expect(Math.abs(Math.fround(base[i]! + delta[i]!) - x)).toBeLessThanOrEqual(step);
      });
      expect(targets[f]!.getAttribute("NORMAL")!.getCount()).toBe(sample.vertexCount);
    }
    const [animation] = document.getRoot().listAnimations();
    const [channel] = animation!.listChannels();
    expect(channel!.getTargetPath()).toBe("weights");
    const sampler = channel!.getSampler()!;
    expect(sampler.getInterpolation()).toBe("STEP");
    expect(Array.from(sampler.getInput()!.getArray()!)).toEqual(frames.map((f) => Math.fround(f.time)));
    expect(frames.at(-1)!.time).toBe(4);
    const weights = sampler.getOutput()!.getArray()!;
    for (let f = 0; f < frames.length; f++)
      for (let t = 0; t < frames.length; t++) expect(weights[f * frames.length + t]).toBe(f === t ? 1 : 0);

    const gltf = await parseGltf(bytes);
    const mesh = firstMesh(gltf.scene);
    expect(mesh.geometry.morphAttributes.position).toHaveLength(frames.length);
    expect(mesh.geometry.morphAttributes.normal).toHaveLength(frames.length);
    const track = gltf.animations[0]!.tracks[0]!;
    expect(track.name).toMatch(/\.morphTargetInfluences$/);
    expect(Array.from(track.times)).toEqual(frames.map((f) => Math.fround(f.time)));
  });

  it("writes a self-contained .gltf (buffer as a data URI) with --fps and --duration", async () => {
    const out = join(scratch(), "rod.gltf");
    expect(animlab(["export", rod, "-o", out, "--animation", "--fps", "4", "--duration", "1"]).code).toBe(0);
    const json = JSON.parse(readFileSync(out, "utf8"));
    expect(json.buffers).toHaveLength(1);
    expect(json.buffers[0].uri).toMatch(/^data:application\/octet-stream;base64,/);
    const document = await new NodeIO().read(out);
    const primitive = document.getRoot().listMeshes()[0]!.listPrimitives()[0]!;
    expect(primitive.listTargets()).toHaveLength(5);
    const input = document.getRoot().listAnimations()[0]!.listSamplers()[0]!.getInput()!.getArray();
    expect(Array.from(input!)).toEqual([0, 0.25, 0.5, 0.75, 1]);
  });
});

/** A GLB of a tetrahedron in a node moved by (10, 0, 0), written with glTF Transform. */
async function tetrahedronGlb(positions: number[], indices: number[]): Promise<Uint8Array> {
  const document = new Document();
  const buffer = document.createBuffer();
  const primitive = document
    .createPrimitive()
    .setAttribute(
      "POSITION",
      document.createAccessor().setType("VEC3").setArray(Float32Array.from(positions)).setBuffer(buffer),
    )
    .setIndices(
      document.createAccessor().setType("SCALAR").setArray(Uint16Array.from(indices)).setBuffer(buffer),
    );
  const node = document
    .createNode("tet")
    .setTranslation([10, 0, 0])
    .setMesh(document.createMesh("tet").addPrimitive(primitive));
  document.createScene().addChild(node);
  return new NodeIO().writeBinary(document);
}

describe("glTF and GLB input meshes", { timeout: 120_000 }, () => {
  const tet = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
  const faces = [0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3];
  const scene = (path: string) => ({
    version: 1,
    kind: "ffd",
    mesh: { type: "file", path },
    animation: { duration: 1, fps: 2 },
  });
  const sampleOf = (dir: string, file: string) => {
    writeFileSync(join(dir, `${file}.json`), JSON.stringify(scene(file)));
    return animlab(["sample", join(dir, `${file}.json`)]);
  };

  it("loads a GLB's triangles placed by the node transform, and a .gltf with an external .bin", async () => {
    const dir = scratch();
    writeFileSync(join(dir, "tet.glb"), await tetrahedronGlb(tet, faces));
    const run = sampleOf(dir, "tet.glb");
    expect(run.code).toBe(0);
    const loaded = JSON.parse(run.stdout);
    expect(loaded.vertexCount).toBe(4);
    expect(loaded.triangleCount).toBe(4);
    const x = loaded.frames[0].positions.filter((_: number, i: number) => i % 3 === 0).sort();
    expect(x).toEqual([10, 10, 10, 11]);
    // The same document as .gltf + .bin beside it.
    const document = await new NodeIO().readBinary(await tetrahedronGlb(tet, faces));
    await new NodeIO().write(join(dir, "tet.gltf"), document);
    expect(statSync(join(dir, "tet.bin")).size).toBeGreaterThan(0);
    expect(JSON.parse(sampleOf(dir, "tet.gltf").stdout).vertexCount).toBe(4);
  });

  it("reports truncated files, NaN coordinates, indices out of range and counts beyond the bytes in one line", async () => {
    const dir = scratch();
    const good = await tetrahedronGlb(tet, faces);
    writeFileSync(join(dir, "cut.glb"), good.subarray(0, good.length - 40));
    const cut = sampleOf(dir, "cut.glb");
    expect(cut.code).toBe(2);
    expect(cut.stderr).toMatch(/cut\.glb: not a readable GLB file: .+\n$/);
    expect(cut.stderr.trim().split("\n")).toHaveLength(1);

    writeFileSync(join(dir, "nan.glb"), await tetrahedronGlb([Number.NaN, ...tet.slice(1)], faces));
    const nan = sampleOf(dir, "nan.glb");
    expect(nan.code).toBe(2);
    expect(nan.stderr).toMatch(/nan\.glb: vertex 0 has a coordinate that is not a finite number\n$/);

    writeFileSync(join(dir, "range.glb"), await tetrahedronGlb(tet, [0, 1, 2, 0, 1, 7]));
    const range = sampleOf(dir, "range.glb");
    expect(range.code).toBe(2);
    expect(range.stderr).toMatch(
      /range\.glb: mesh "tet" primitive 0: triangle index 7 is out of range \(4 vertices\)\n$/,
    );

    // A .gltf whose POSITION accessor claims 1000 vertices in a 48-byte buffer.
    const bytes = Buffer.from(Float32Array.from(tet).buffer);
    const claims = {
      asset: { version: "2.0" },
      buffers: [
        { byteLength: bytes.length, uri: `data:application/octet-stream;base64,${bytes.toString("base64")}` },
      ],
      bufferViews: [{ buffer: 0, byteLength: bytes.length }],
      accessors: [{ bufferView: 0, componentType: 5126, count: 1000, type: "VEC3" }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
      nodes: [{ mesh: 0 }],
      scenes: [{ nodes: [0] }],
    };
    writeFileSync(join(dir, "claims.gltf"), JSON.stringify(claims));
    const over = sampleOf(dir, "claims.gltf");
    expect(over.code).toBe(2);
    expect(over.stderr).toMatch(
      /claims\.gltf: accessors\[0\] claims 1000 elements \(12000 bytes\) but its bufferView holds 48 bytes\n$/,
    );
    expect(over.stderr.trim().split("\n")).toHaveLength(1);
  });
});
