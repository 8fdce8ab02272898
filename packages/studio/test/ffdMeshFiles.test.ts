import { parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { withMeshFile } from "../src/ffd/ffdEdits.js";
import {
  checkMeshFileSize,
  MAX_MESH_FILE_BYTES,
  MeshFileError,
  parseMeshFile,
} from "../src/ffd/meshFiles.js";
import { CUBE_OBJ, twoNodeGlb } from "./meshFixtures.js";

const text = (s: string) => new TextEncoder().encode(s).buffer as ArrayBuffer;

/** A binary STL of `triangles` facets (normal, 3 vertices, attribute). */
function binaryStl(triangles: number[][][]): ArrayBuffer {
  const out = new DataView(new ArrayBuffer(84 + 50 * triangles.length));
  out.setUint32(80, triangles.length, true);
  triangles.forEach((tri, t) => {
    tri.forEach((vertex, c) => {
      for (const [a, value] of vertex.entries())
        out.setFloat32(84 + 50 * t + 12 + 12 * c + 4 * a, value, true);
    });
  });
  return out.buffer;
}

/** An ASCII PLY of the triangle (0, 0, 0), (2, 0, 0), (0, 3, 0) with one face line. */
const trianglePly = (face: string) =>
  `ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n2 0 0\n0 3 0\n${face}\n`;

describe("mesh files (three.js loaders, welded into the lab's indexed mesh)", () => {
  it("reads an OBJ cube as 8 welded vertices and 12 triangles with its coordinates", async () => {
    const mesh = await parseMeshFile("cube.obj", text(CUBE_OBJ));
    expect(mesh.positions.length / 3).toBe(8);
    expect(mesh.indices.length / 3).toBe(12);
    const xs = Array.from(mesh.positions.filter((_, i) => i % 3 === 0));
    expect(Math.min(...xs)).toBe(0);
    expect(Math.max(...xs)).toBe(1);
  });

  it("merges a glTF scene's meshes with their world transforms", async () => {
    const mesh = await parseMeshFile("two.glb", await twoNodeGlb());
    expect(mesh.positions.length / 3).toBe(6);
    expect(mesh.indices.length / 3).toBe(2);
    const points = Array.from({ length: 6 }, (_, v) => Array.from(mesh.positions.slice(3 * v, 3 * v + 3)));
    expect(points).toEqual(
      expect.arrayContaining([
        [10, 0, 0],
        [11, 0, 0],
        [10, 1, 0],
        [0, 0, 0],
        [2, 0, 0],
        [0, 2, 0],
      ]),
    );
  });

  it("reads binary STL (vertices shared by facets are welded) and ASCII PLY", async () => {
    const stl = binaryStl([
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [1, 0, 0],
        [1, 1, 0],
        [0, 1, 0],
      ],
    ]);
    const fromStl = await parseMeshFile("quad.stl", stl);
    expect(fromStl.positions.length / 3).toBe(4);
    expect(fromStl.indices.length / 3).toBe(2);
    const fromPly = await parseMeshFile("tri.ply", text(trianglePly("3 0 1 2")));
    expect(Array.from(fromPly.positions)).toEqual([0, 0, 0, 2, 0, 0, 0, 3, 0]);
    expect(Array.from(fromPly.indices)).toEqual([0, 1, 2]);
  });

  it("refuses bad files with one line naming the file and the reason", async () => {
    const refused = async (name: string, bytes: ArrayBuffer) => {
      const error = await parseMeshFile(name, bytes).catch((e: unknown) => e);
      expect(error).toBeInstanceOf(MeshFileError);
      const message = (error as Error).message;
      expect(message.startsWith(`${name}: `)).toBe(true);
      expect(message).not.toContain("\n");
      return message;
    };
    expect(await refused("empty.obj", new ArrayBuffer(0))).toBe("empty.obj: the file is empty");
    expect(await refused("bad.obj", text(`${CUBE_OBJ}f 1 2 9\n`))).toContain(
      "line 16: face index 9 is out of range (8 vertices so far)",
    );
    expect(await refused("nan.obj", text(CUBE_OBJ.replace("v 1 1 1", "v 1 nan 1")))).toContain(
      "not a finite number",
    );
    expect(await refused("lines.obj", text("v 0 0 0\nv 1 0 0\nl 1 2\n"))).toContain("no vertices");
    const stl = binaryStl([
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 1, 0],
      ],
    ]);
    expect(await refused("cut.stl", stl.slice(0, 100))).toContain(
      "truncated binary STL: the header gives 1 triangle (134 bytes), the file has 100 bytes",
    );
    expect(await refused("range.ply", text(trianglePly("3 0 1 7")))).toContain(
      "triangle index 7 is out of range (3 vertices)",
    );
    const glb = await twoNodeGlb();
    expect(await refused("cut.glb", glb.slice(0, glb.byteLength - 10))).toContain("the GLB loader failed");
    expect(await refused("notes.txt", text("hello"))).toContain("not a mesh file");
  });

  it("refuses a file over the size cap before reading it", () => {
    expect(() => checkMeshFileSize("huge.stl", MAX_MESH_FILE_BYTES + 1)).toThrow(
      /^huge\.stl: 64\.0 MiB is over the 64 MiB limit/,
    );
    expect(checkMeshFileSize("ok.GLB", 10)).toBe("glb");
  });

  it("a scene with an imported mesh names the file and fits its lattice", () => {
    const scene = parseSceneOfKind(
      {
        version: 1,
        kind: "ffd",
        lattice: { frame: { origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1] } },
      },
      "ffd",
    );
    const next = parseSceneOfKind(withMeshFile(scene, "cube.obj"), "ffd");
    expect(next.mesh).toEqual({ type: "file", path: "cube.obj" });
    expect(next.lattice.frame).toBeUndefined();
    expect(next.lattice.fit).toEqual({ margin: 0.05 });
  });
});
