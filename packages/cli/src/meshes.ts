import { readFileSync, statSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, extname, resolve } from "node:path";
import { cylinderMesh, type FfdMeshSpec, planeMesh, type TriangleMesh } from "@animlab/core";
import { BufferGeometry, Float32BufferAttribute } from "three";
import { TeapotGeometry } from "three/addons/geometries/TeapotGeometry.js";
import { OBJLoader } from "three/addons/loaders/OBJLoader.js";
import { PLYLoader } from "three/addons/loaders/PLYLoader.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "./exitCodes.js";
import { gltfGeometry } from "./gltfInput.js";
import { checkObjText, checkPlyBytes, checkStlBytes, quietly } from "./meshFileChecks.js";

const require = createRequire(import.meta.url);
/** Mesh files larger than this are refused before reading. */
export const MAX_MESH_BYTES = 256 * 1024 * 1024;

/** An indexed triangle mesh from a three.js geometry (positions welded where they coincide). */
function fromGeometry(geometry: BufferGeometry, source: string): TriangleMesh {
  // Indices are checked before welding, which would read past the positions (NaN).
  const given = geometry.getIndex();
  const count = geometry.getAttribute("position")?.count ?? 0;
  if (given) {
    for (let i = 0; i < given.count; i++) {
      if (given.getX(i) >= count)
        throw new CliError(
          `${source}: triangle index ${given.getX(i)} is out of range (${count} vertices)`,
          EXIT_BAD_INPUT,
        );
    }
  }
  const welded = mergeVertices(geometry.deleteAttribute("normal").deleteAttribute("uv"));
  const position = welded.getAttribute("position");
  if (!position || position.count === 0)
    throw new CliError(`${source}: the mesh has no vertices`, EXIT_BAD_INPUT);
  const positions = Float32Array.from(position.array as ArrayLike<number>);
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i]))
      throw new CliError(
        `${source}: vertex ${Math.floor(i / 3)} has a coordinate that is not a finite number`,
        EXIT_BAD_INPUT,
      );
  }
  const index = welded.getIndex();
  const indices = index
    ? Uint32Array.from(index.array as ArrayLike<number>)
    : Uint32Array.from({ length: position.count }, (_, i) => i);
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= position.count)
      throw new CliError(
        `${source}: triangle index ${indices[i]} is out of range (${position.count} vertices)`,
        EXIT_BAD_INPUT,
      );
  }
  return { positions, indices };
}

/** The Stanford bunny from the `bunny` npm package (positions and triangle cells). */
function bunnyMesh(): TriangleMesh {
  const bunny = require("bunny") as { positions: number[][]; cells: number[][] };
  return {
    positions: Float32Array.from(bunny.positions.flat()),
    indices: Uint32Array.from(bunny.cells.flat()),
  };
}

/**
 * Loads the mesh an FFD scene names: built-in cylinder and plane from core, the Utah teapot from
 * three.js (TeapotGeometry), the Stanford bunny (npm `bunny`), an OBJ, STL or PLY file with
 * three.js's loaders, or a glTF/GLB file with glTF Transform (relative to the scene file). Bad
 * files are a one-line CliError (exit 2).
 */
export async function loadFfdMeshAsync(spec: FfdMeshSpec, sceneFile: string): Promise<TriangleMesh> {
  if (spec.type === "file" && isGltf(spec.path)) {
    const file = meshFile(spec.path, sceneFile);
    try {
      return fromGeometry(await gltfGeometry(file), file);
    } catch (error) {
      throw readableError(error, file, extname(file));
    }
  }
  return loadFfdMesh(spec, sceneFile);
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

/**
 * {@link loadFfdMeshAsync} without glTF (whose reader is asynchronous), for synchronous callers.
 */
export function loadFfdMesh(spec: FfdMeshSpec, sceneFile: string): TriangleMesh {
  if (spec.type === "builtin") {
    switch (spec.name) {
      case "cylinder":
        return cylinderMesh(0.5, 4, spec.resolution, spec.resolution);
      case "plane":
        return planeMesh(4, spec.resolution);
      case "teapot":
        return fromGeometry(new TeapotGeometry(1, 8), "teapot");
      case "bunny":
        return bunnyMesh();
    }
  }
  const file = meshFile(spec.path, sceneFile);
  if (isGltf(file))
    throw new CliError(`${file}: glTF meshes are read asynchronously (loadFfdMeshAsync)`, EXIT_RUNTIME);
  const bytes = readFileSync(file);
  const extension = extname(file).toLowerCase();
  try {
    if (extension === ".obj") {
      const text = bytes.toString("utf8");
      checkObjText(text, file);
      const group = quietly(() => new OBJLoader().parse(text)).result;
      const parts: BufferGeometry[] = [];
      group.traverse((object) => {
        const geometry = (object as { geometry?: BufferGeometry }).geometry;
        if (geometry) parts.push(geometry);
      });
      if (parts.length === 0) throw new CliError(`${file}: no faces in the OBJ file`, EXIT_BAD_INPUT);
      const merged = new BufferGeometry();
      const all = parts.flatMap((g) => Array.from(g.getAttribute("position").array as ArrayLike<number>));
      merged.setAttribute("position", new Float32BufferAttribute(all, 3));
      return fromGeometry(merged, file);
    }
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    if (extension === ".stl") {
      checkStlBytes(bytes, file);
      return fromGeometry(quietly(() => new STLLoader().parse(buffer)).result, file);
    }
    if (extension === ".ply") {
      checkPlyBytes(bytes, file);
      return fromGeometry(quietly(() => new PLYLoader().parse(buffer)).result, file);
    }
  } catch (error) {
    throw readableError(error, file, extension);
  }
  throw new CliError(
    `${file}: unsupported mesh type "${extension || "(none)"}"; use .obj, .stl, .ply, .gltf or .glb`,
    EXIT_BAD_INPUT,
  );
}
