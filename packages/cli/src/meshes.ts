import { readFileSync, statSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, extname, resolve } from "node:path";
import { cylinderMesh, type FfdMeshSpec, planeMesh, type TriangleMesh, weldVertices } from "@animlab/core";
import type { BufferGeometry } from "three";
import { TeapotGeometry } from "three/addons/geometries/TeapotGeometry.js";
import { PLYLoader } from "three/addons/loaders/PLYLoader.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "./exitCodes.js";
import { gltfTriangles } from "./gltfInput.js";
import { checkObjText, checkPlyBytes, checkStlBytes, quietly } from "./meshFileChecks.js";
import { objVerticesAndTriangles } from "./objText.js";
import { isPointListPath, readPointList } from "./pointListFile.js";

const require = createRequire(import.meta.url);
/** Mesh files larger than this are refused before reading. */
export const MAX_MESH_BYTES = 256 * 1024 * 1024;

/**
 * How mesh files are turned into vertices. `weld`: vertices closer than this (Euclidean, scene
 * units) become one (core's weldVertices: the earliest kept, its coordinates unchanged). Without
 * it, formats that store each vertex once (OBJ `v` lines, PLY vertices, a point list) keep
 * every vertex as the file has it, and triangle soups (STL, and glTF, whose primitives are read
 * corner by corner) get their shared corners back by joining identical coordinates only
 * (tolerance 0). Nothing is merged by a hidden tolerance.
 */
export interface MeshReadOptions {
  weld?: number;
}

/**
 * What an FFD deforms: positions in double precision (as the file wrote them: OBJ text, point
 * lists and the bunny's numbers are read as doubles; STL, PLY, glTF and three.js's teapot are
 * float32 at the source) and triangles (none for a point set).
 */
export interface FfdVertexSet {
  positions: Float64Array;
  indices: Uint32Array;
  /** `points` for a point list (or an OBJ with vertices and no faces, a PLY with no faces). */
  kind: "mesh" | "points";
}

/** Weld by the option, else by `fallback` (0: identical coordinates; undefined: none). */
function welded(
  positions: ArrayLike<number>,
  indices: ArrayLike<number> | null,
  options: MeshReadOptions,
  fallback: number | undefined,
  source: string,
): { positions: Float64Array; indices: Uint32Array } {
  const tolerance = options.weld ?? fallback;
  checkFinite(positions, source);
  if (indices) {
    for (let i = 0; i < indices.length; i++) {
      if (indices[i]! >= positions.length / 3)
        throw new CliError(
          `${source}: triangle index ${indices[i]} is out of range (${positions.length / 3} vertices)`,
          EXIT_BAD_INPUT,
        );
    }
  }
  if (tolerance === undefined)
    return {
      positions: Float64Array.from(positions),
      indices: indices
        ? Uint32Array.from(indices)
        : Uint32Array.from({ length: positions.length / 3 }, (_, i) => i),
    };
  const result = weldVertices(positions, indices, tolerance);
  return { positions: result.positions, indices: result.indices };
}

function checkFinite(positions: ArrayLike<number>, source: string): void {
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i]))
      throw new CliError(
        `${source}: vertex ${Math.floor(i / 3)} has a coordinate that is not a finite number`,
        EXIT_BAD_INPUT,
      );
  }
}

/**
 * The vertices of a three.js geometry (a loader's result): its own index if it has one (PLY),
 * else its corners as a triangle soup joined at identical coordinates (STL). A geometry with no
 * index whose file has no faces (a PLY point cloud) is a point set.
 */
function fromGeometry(
  geometry: BufferGeometry,
  source: string,
  options: MeshReadOptions,
  pointsIfUnindexed = false,
): FfdVertexSet {
  const position = geometry.getAttribute("position");
  if (!position || position.count === 0)
    throw new CliError(`${source}: the mesh has no vertices`, EXIT_BAD_INPUT);
  const array = position.array as ArrayLike<number>;
  const index = geometry.getIndex();
  if (!index && pointsIfUnindexed) {
    const points = welded(array, null, options, undefined, source);
    return { positions: points.positions, indices: new Uint32Array(0), kind: "points" };
  }
  const mesh = index
    ? welded(array, index.array as ArrayLike<number>, options, undefined, source)
    : welded(array, null, options, 0, source);
  return { ...mesh, kind: "mesh" };
}

/** The Stanford bunny from the `bunny` npm package (positions and triangle cells, as doubles). */
function bunnyMesh(options: MeshReadOptions): FfdVertexSet {
  const bunny = require("bunny") as { positions: number[][]; cells: number[][] };
  return { ...welded(bunny.positions.flat(), bunny.cells.flat(), options, undefined, "bunny"), kind: "mesh" };
}

/**
 * The built-in teapot: three.js's TeapotGeometry (size 1, 8 segments per patch) with its Bézier
 * patches' seams closed by three's mergeVertices (tolerance 1e-4: exact joining leaves 2177 of
 * the 2592 vertices, the seams differing by float32 rounding), exactly as the studio builds it —
 * a fixed model, so the studio and the CLI deform the same 2073 vertices.
 */
function teapotMesh(options: MeshReadOptions): FfdVertexSet {
  const geometry = mergeVertices(new TeapotGeometry(1, 8).deleteAttribute("normal").deleteAttribute("uv"));
  return fromGeometry(geometry, "teapot", options);
}

/**
 * The vertices an FFD scene deforms, in double precision: a built-in model (cylinder and plane
 * from core, the Utah teapot from three.js, the Stanford bunny from npm `bunny`), an OBJ file
 * (read as doubles), STL or PLY (three.js's loaders), glTF/GLB (glTF Transform), or a point list
 * (.json or .csv, no faces), relative to the scene file; welded as `options` says (see
 * MeshReadOptions). Bad files are a one-line CliError (exit 2).
 */
export async function readFfdVerticesAsync(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): Promise<FfdVertexSet> {
  if (spec.type === "file" && isGltf(spec.path)) {
    const file = meshFile(spec.path, sceneFile);
    try {
      return { ...welded(await gltfTriangles(file), null, options, 0, file), kind: "mesh" };
    } catch (error) {
      throw readableError(error, file, extname(file));
    }
  }
  return readFfdVertices(spec, sceneFile, options);
}

/** {@link readFfdVerticesAsync} without glTF (whose reader is asynchronous), for synchronous callers. */
export function readFfdVertices(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): FfdVertexSet {
  if (options.weld !== undefined && !(Number.isFinite(options.weld) && options.weld >= 0))
    throw new CliError(`--weld must be a finite number >= 0; got ${options.weld}`, EXIT_BAD_INPUT);
  if (spec.type === "builtin") {
    switch (spec.name) {
      case "cylinder":
      case "plane": {
        const mesh =
          spec.name === "cylinder"
            ? cylinderMesh(0.5, 4, spec.resolution, spec.resolution)
            : planeMesh(4, spec.resolution);
        return { ...welded(mesh.positions, mesh.indices, options, undefined, spec.name), kind: "mesh" };
      }
      case "teapot":
        return teapotMesh(options);
      case "bunny":
        return bunnyMesh(options);
    }
  }
  const file = meshFile(spec.path, sceneFile);
  if (isGltf(file))
    throw new CliError(`${file}: glTF meshes are read asynchronously (readFfdVerticesAsync)`, EXIT_RUNTIME);
  const bytes = readFileSync(file);
  const extension = extname(file).toLowerCase();
  try {
    if (isPointListPath(file)) {
      const points = readPointList(bytes.toString("utf8"), file);
      return {
        ...welded(points, null, options, undefined, file),
        indices: new Uint32Array(0),
        kind: "points",
      };
    }
    if (extension === ".obj") {
      const text = bytes.toString("utf8");
      checkObjText(text, file);
      const obj = objVerticesAndTriangles(text);
      if (obj.indices.length === 0) {
        if (obj.positions.length === 0)
          throw new CliError(`${file}: no faces in the OBJ file (and no vertices)`, EXIT_BAD_INPUT);
        const points = welded(obj.positions, null, options, undefined, file);
        return { positions: points.positions, indices: new Uint32Array(0), kind: "points" };
      }
      return { ...welded(obj.positions, obj.indices, options, undefined, file), kind: "mesh" };
    }
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    if (extension === ".stl") {
      checkStlBytes(bytes, file);
      return fromGeometry(quietly(() => new STLLoader().parse(buffer)).result, file, options);
    }
    if (extension === ".ply") {
      checkPlyBytes(bytes, file);
      return fromGeometry(quietly(() => new PLYLoader().parse(buffer)).result, file, options, true);
    }
  } catch (error) {
    throw readableError(error, file, extension);
  }
  throw new CliError(
    `${file}: unsupported mesh type "${extension || "(none)"}"; use .obj, .stl, .ply, .gltf, .glb, or a point list .json or .csv`,
    EXIT_BAD_INPUT,
  );
}

/**
 * The triangle mesh an FFD scene names, for drawing and export (float32 positions, as WebGL
 * and the exporters take them): {@link readFfdVerticesAsync}, refusing a point set (no faces).
 */
export async function loadFfdMeshAsync(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): Promise<TriangleMesh> {
  return triangleMesh(await readFfdVerticesAsync(spec, sceneFile, options), spec);
}

/** {@link loadFfdMeshAsync} without glTF (whose reader is asynchronous), for synchronous callers. */
export function loadFfdMesh(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): TriangleMesh {
  return triangleMesh(readFfdVertices(spec, sceneFile, options), spec);
}

function triangleMesh(vertices: FfdVertexSet, spec: FfdMeshSpec): TriangleMesh {
  if (vertices.kind === "points") {
    const file = spec.type === "file" ? spec.path : spec.name;
    const what = /\.obj$/i.test(file) ? "no faces in the OBJ file" : "a point list has no faces";
    throw new CliError(
      `${file}: ${what}; \`animlab sample\` deforms a point set, drawing and export need triangles`,
      EXIT_BAD_INPUT,
    );
  }
  return { positions: Float32Array.from(vertices.positions), indices: vertices.indices };
}

function isGltf(path: string): boolean {
  const extension = extname(path).toLowerCase();
  return extension === ".gltf" || extension === ".glb";
}

/** The mesh file a scene names, resolved beside the scene and checked for size. */
function meshFile(path: string, sceneFile: string): string {
  const file = resolve(dirname(sceneFile), path);
  let size: number;
  try {
    size = statSync(file).size;
  } catch {
    throw new CliError(`${sceneFile}: mesh.path: cannot read ${file}`, EXIT_BAD_INPUT);
  }
  if (size > MAX_MESH_BYTES)
    throw new CliError(
      `${file}: mesh file too large (${size} bytes, limit ${MAX_MESH_BYTES})`,
      EXIT_BAD_INPUT,
    );
  return file;
}

function readableError(error: unknown, file: string, extension: string): CliError {
  if (error instanceof CliError) return error;
  const reason = ((error as Error).message ?? String(error)).split("\n")[0];
  return new CliError(
    `${file}: not a readable ${extension.slice(1).toUpperCase()} file: ${reason}`,
    EXIT_BAD_INPUT,
  );
}
