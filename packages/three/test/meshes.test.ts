import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  builtinMesh,
  checkMeshFileSize,
  MESH_LIMITS,
  MeshFileError,
  readMeshFile,
  readMeshFileSync,
  toTriangleMesh,
} from "../src/index.js";

// Globals of Node and browsers alike; this package type-checks against lib ES2022 only.
declare const TextEncoder: new () => { encode(text: string): Uint8Array };
declare const btoa: (binary: string) => string;

const utf8 = (s: string) => new TextEncoder().encode(s);

/** A binary STL of `triangles` facets (normal 0, 3 vertices, attribute 0). */
function binaryStl(triangles: number[][]): Uint8Array {
  const out = new DataView(new ArrayBuffer(84 + 50 * triangles.length));
  out.setUint32(80, triangles.length, true);
  triangles.forEach((tri, t) => {
    for (const [k, value] of tri.entries()) out.setFloat32(84 + 50 * t + 12 + 4 * k, value, true);
  });
  return new Uint8Array(out.buffer);
}

/** A .gltf (JSON, buffer as a data URI) of one triangle (0,0,0), (1,0,0), (0,1,0) under a node translated by (10, 0, 0). */
function translatedTriangleGltf(uri?: string): Uint8Array {
  const bytes = new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
  const base64 = btoa(String.fromCharCode(...bytes));
  return utf8(
    JSON.stringify({
      asset: { version: "2.0" },
      scene: 0,
      scenes: [{ nodes: [0] }],
      nodes: [{ mesh: 0, translation: [10, 0, 0] }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
      buffers: [{ byteLength: 36, uri: uri ?? `data:application/octet-stream;base64,${base64}` }],
      bufferViews: [{ buffer: 0, byteLength: 36 }],
      accessors: [
        { bufferView: 0, componentType: 5126, count: 3, type: "VEC3", min: [0, 0, 0], max: [1, 1, 0] },
      ],
    }),
  );
}

describe("built-in meshes (the studio's and the CLI's)", () => {
  it("the teapot is three's TeapotGeometry closed at 1e-4: 2073 vertices, 4032 triangles", () => {
    const teapot = builtinMesh({ type: "builtin", name: "teapot", resolution: 8 } as never);
    expect(teapot.positions.length / 3).toBe(2073);
    expect(teapot.indices.length / 3).toBe(4032);
  });

  it("the bunny keeps the npm package's numbers as doubles; the triangle mesh rounds them to float32", () => {
    const bunny = builtinMesh({ type: "builtin", name: "bunny", resolution: 8 } as never);
    expect(bunny.positions.length / 3).toBe(1839);
    expect(bunny.positions[0]).toBe(1.301895);
    expect(toTriangleMesh(bunny, "bunny").positions[0]).toBe(Math.fround(1.301895));
  });
});

describe("mesh files over bytes, one weld policy", () => {
  it("OBJ: vertices as the file has them, in double precision, faces fanned; no hidden merge", () => {
    const obj = "v 0 0 0\nv 0.1 0 0\nv 0.10000001 0 0\nv 0 1 0\nf 1 2 4\nf 1 3 4\n";
    const kept = readMeshFileSync("near.obj", utf8(obj));
    expect(Array.from(kept.positions)).toEqual([0, 0, 0, 0.1, 0, 0, 0.10000001, 0, 0, 0, 1, 0]);
    expect(Array.from(kept.indices)).toEqual([0, 1, 3, 0, 2, 3]);
    const welded = readMeshFileSync("near.obj", utf8(obj), { weld: 1e-6 });
    expect(welded.positions.length / 3).toBe(3);
    expect(Array.from(welded.indices)).toEqual([0, 1, 2, 0, 1, 2]);
  });

  it("STL: a triangle soup joins identical corners only", () => {
    const stl = binaryStl([
      [0, 0, 0, 1, 0, 0, 0, 1, 0],
      [1, 0, 0, 1, 1, 0, 0, 1, 0],
    ]);
    const quad = readMeshFileSync("quad.stl", stl);
    expect(quad.positions.length / 3).toBe(4);
    expect(Array.from(quad.indices)).toEqual([0, 1, 2, 1, 3, 2]);
  });

  it("glTF: triangles placed by the node's world matrix; an external buffer comes from the resource reader", async () => {
    const expected = [10, 0, 0, 11, 0, 0, 10, 1, 0];
    const inline = await readMeshFile("tri.gltf", translatedTriangleGltf());
    expect(Array.from(inline.positions)).toEqual(expected);
    const bin = new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
    const external = await readMeshFile("tri.gltf", translatedTriangleGltf("tri.bin"), {
      resource: (uri) => (uri === "tri.bin" ? bin : null),
    });
    expect(Array.from(external.positions)).toEqual(expected);
    await expect(readMeshFile("tri.gltf", translatedTriangleGltf("missing.bin"))).rejects.toThrow(
      "tri.gltf: buffers[0] has no data",
    );
  });

  it("refuses bad files with one line naming the file (a MeshFileError)", () => {
    const error = (() => {
      try {
        readMeshFileSync("cut.stl", binaryStl([[0, 0, 0, 1, 0, 0, 0, 1, 0]]).slice(0, 100));
      } catch (e) {
        return e;
      }
    })();
    expect(error).toBeInstanceOf(MeshFileError);
    expect((error as Error).message).toBe(
      "cut.stl: binary STL header claims 1 triangles (134 bytes) but the file has 100 bytes",
    );
    expect(() => readMeshFileSync("p.csv", utf8("0,0,0\n"))).toThrow(/^p\.csv: not a mesh file \(\.csv\)/);
    expect(
      Array.from(readMeshFileSync("p.csv", utf8("x,y,z\n1,2,3\n"), { pointLists: true }).positions),
    ).toEqual([1, 2, 3]);
    expect(() => toTriangleMesh(readMeshFileSync("v.obj", utf8("v 1 2 3\n")), "v.obj")).toThrow(
      /^v\.obj: no faces in the OBJ file/,
    );
    expect(() => readMeshFileSync("w.obj", utf8("v 1 2 3\n"), { weld: -1 })).toThrow(
      "weld must be a finite number >= 0; got -1",
    );
  });

  it("one limits table: a file over MESH_LIMITS.fileBytes is refused before it is read", () => {
    expect(MESH_LIMITS).toEqual({ fileBytes: 64 * 2 ** 20, vertices: 1_000_000, triangles: 2_000_000 });
    expect(() => checkMeshFileSize("huge.glb", MESH_LIMITS.fileBytes + 1)).toThrow(
      "huge.glb: 64.0 MiB is over the 64 MiB limit for mesh files",
    );
    expect(checkMeshFileSize("ok.GLB", MESH_LIMITS.fileBytes)).toBe("glb");
  });

  it("property: an OBJ written with every digit reads back the same doubles and triangles", () => {
    const coordinate = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate, coordinate), { minLength: 3, maxLength: 30 }),
        (points) => {
          const faces = points.slice(2).map((_, i) => `f 1 ${i + 2} ${i + 3}`);
          const text = `${points.map((p) => `v ${p.map((x) => (Object.is(x, -0) ? "-0" : String(x))).join(" ")}`).join("\n")}\n${faces.join("\n")}\n`;
          const mesh = readMeshFileSync("p.obj", utf8(text));
          expect(Array.from(mesh.positions)).toEqual(points.flat());
          expect(mesh.indices.length).toBe(3 * (points.length - 2));
        },
      ),
      { numRuns: 200 },
    );
  });
});

describe("the studio and the CLI build the same built-in meshes", () => {
  it("ffdMesh (studio) and loadFfdMesh (CLI) give identical positions and triangles", async () => {
    // Imported by a path in a variable: the studio's and the CLI's sources type-check in their
    // own packages (DOM, Node), not against this package's lib.
    type Mesh = { positions: Float32Array; indices: Uint32Array };
    const studioMeshes = "../../studio/src/ffd/ffdMeshes.js";
    const cliMeshes = "../../cli/src/meshes.js";
    const { ffdMesh } = (await import(studioMeshes)) as { ffdMesh: (spec: unknown) => Mesh };
    const { loadFfdMesh } = (await import(cliMeshes)) as {
      loadFfdMesh: (spec: unknown, sceneFile: string) => Mesh;
    };
    for (const name of ["cylinder", "plane", "teapot", "bunny"] as const) {
      const spec = { type: "builtin", name, resolution: 12 } as const;
      const studio = ffdMesh(spec);
      const cli = loadFfdMesh(spec, "scene.json");
      expect(Array.from(studio.positions), name).toEqual(Array.from(cli.positions));
      expect(Array.from(studio.indices), name).toEqual(Array.from(cli.indices));
    }
  });
});
