import { type TriangleMesh, weldVertices } from "@animlab/core";
import { failMeshFile } from "./meshFileError.js";
import { MESH_LIMITS } from "./meshLimits.js";

/**
 * How a mesh is turned into vertices (the weld policy, the same in the studio and the CLI).
 * `weld`: vertices closer than this (Euclidean, scene units) become one (core's weldVertices:
 * the earliest kept, its coordinates unchanged). Without it, formats that store each vertex
 * once (OBJ `v` lines, PLY vertices, a point list, the built-in models) keep every vertex as
 * the source has it, and triangle soups (STL, and glTF, whose primitives are read corner by
 * corner) get their shared corners back by joining identical coordinates only (tolerance 0).
 * Nothing is merged by a hidden tolerance.
 */
export interface MeshReadOptions {
  weld?: number;
}

/**
 * What an FFD deforms: positions in double precision (as the source wrote them: OBJ text, point
 * lists and the bunny's numbers are read as doubles; STL, PLY, glTF and three.js's teapot are
 * float32 at the source) and triangles (none for a point set).
 */
export interface MeshVertexSet {
  positions: Float64Array;
  indices: Uint32Array;
  /** `points` for a point list (or an OBJ with vertices and no faces, a PLY with no faces). */
  kind: "mesh" | "points";
}

/** Refuses a weld tolerance that is not a finite number >= 0, naming the option. */
export function checkMeshReadOptions(options: MeshReadOptions): void {
  const { weld } = options;
  if (weld !== undefined && !(typeof weld === "number" && Number.isFinite(weld) && weld >= 0))
    throw new RangeError(`weld must be a finite number >= 0; got ${weld}`);
}

/**
 * The vertex set of `positions` (flat xyz) and `indices` (three per triangle; null: a point set
 * when `kind` is points, else a triangle soup 0, 1, 2, …), welded by `options.weld`, else by
 * `soupTolerance` (0 for triangle soups: identical coordinates; undefined: none). Checks every
 * coordinate is finite, every index names a vertex, and the limits of MESH_LIMITS; problems
 * throw a MeshFileError naming `source`.
 */
export function vertexSet(
  positions: ArrayLike<number>,
  indices: ArrayLike<number> | null,
  kind: "mesh" | "points",
  options: MeshReadOptions,
  source: string,
  soupTolerance?: number,
): MeshVertexSet {
  const count = positions.length / 3;
  if (count === 0) failMeshFile(source, "the mesh has no vertices");
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i]))
      failMeshFile(source, `vertex ${Math.floor(i / 3)} has a coordinate that is not a finite number`);
  }
  if (indices) {
    if (indices.length % 3 !== 0)
      failMeshFile(source, `${indices.length} triangle corners is not a whole number of triangles`);
    for (let i = 0; i < indices.length; i++) {
      if (!(indices[i]! >= 0 && indices[i]! < count))
        failMeshFile(source, `triangle index ${indices[i]} is out of range (${count} vertices)`);
    }
  }
  const corners = kind === "points" ? 0 : indices ? indices.length : count;
  if (corners / 3 > MESH_LIMITS.triangles)
    failMeshFile(source, `${corners / 3} triangles is over the limit of ${MESH_LIMITS.triangles}`);
  const tolerance = options.weld ?? (indices ? undefined : soupTolerance);
  let out: { positions: Float64Array; indices: Uint32Array };
  if (tolerance === undefined) {
    out = {
      positions: Float64Array.from(positions),
      indices: indices ? Uint32Array.from(indices) : Uint32Array.from({ length: count }, (_, i) => i),
    };
  } else {
    const welded = weldVertices(positions, indices, tolerance);
    out = { positions: welded.positions, indices: welded.indices };
  }
  if (out.positions.length / 3 > MESH_LIMITS.vertices)
    failMeshFile(source, `${out.positions.length / 3} vertices is over the limit of ${MESH_LIMITS.vertices}`);
  return { positions: out.positions, indices: kind === "points" ? new Uint32Array(0) : out.indices, kind };
}

/**
 * The triangle mesh of a vertex set, for drawing and export (float32 positions, as WebGL and
 * three.js's exporters take them); a point set (no faces) throws a MeshFileError naming `source`.
 */
export function toTriangleMesh(vertices: MeshVertexSet, source: string): TriangleMesh {
  if (vertices.kind === "points") {
    const what = /\.obj$/i.test(source) ? "no faces in the OBJ file" : "a point list has no faces";
    failMeshFile(
      source,
      `${what}; \`animlab sample\` deforms a point set, drawing and export need triangles`,
    );
  }
  return { positions: Float32Array.from(vertices.positions), indices: vertices.indices };
}
