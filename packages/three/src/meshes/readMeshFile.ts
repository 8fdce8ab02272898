import type { BufferGeometry } from "three";
import { PLYLoader } from "three/addons/loaders/PLYLoader.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { type GltfResourceReader, gltfTriangles } from "./gltfTriangles.js";
import { checkObjText, checkPlyBytes, checkStlBytes, quietly } from "./meshFileChecks.js";
import { failMeshFile, MeshFileError } from "./meshFileError.js";
import {
  type MeshFileFormat,
  meshFileFormat,
  type PointListFormat,
  pointListFormat,
} from "./meshFileFormat.js";
import { MESH_LIMITS } from "./meshLimits.js";
import {
  checkMeshReadOptions,
  type MeshReadOptions,
  type MeshVertexSet,
  vertexSet,
} from "./meshVertexSet.js";
import { objVerticesAndTriangles } from "./objText.js";
import { readPointList } from "./pointList.js";
import { utf8Text } from "./textDecoding.js";

/** How a mesh file is read: the weld policy, external glTF buffers, whether point lists are accepted. */
export interface MeshFileReadOptions extends MeshReadOptions {
  /** The bytes of an external buffer a .gltf names (the CLI reads them beside the file). */
  resource?: GltfResourceReader;
  /** Accept .csv and .json point lists (the CLI's `sample`); the studio reads meshes only. */
  pointLists?: boolean;
}

/**
 * Refuses a file before it is read: an ending that is not a mesh file (or point list, when
 * accepted), or more bytes than MESH_LIMITS.fileBytes. Returns the format.
 */
export function checkMeshFileSize(
  name: string,
  size: number,
  pointLists = false,
): MeshFileFormat | PointListFormat {
  const format = meshFileFormat(name) ?? (pointLists ? pointListFormat(name) : null);
  if (!format) {
    const dot = name.lastIndexOf(".");
    const ending = dot < 0 ? "(none)" : name.slice(dot);
    failMeshFile(
      name,
      `not a mesh file (${ending}): use .obj, .stl, .ply, .gltf or .glb${pointLists ? ", or a point list .json or .csv" : ""}`,
    );
  }
  if (size > MESH_LIMITS.fileBytes)
    failMeshFile(
      name,
      `${(size / 2 ** 20).toFixed(1)} MiB is over the ${MESH_LIMITS.fileBytes / 2 ** 20} MiB limit for mesh files`,
    );
  return format!;
}

/**
 * The vertices of a mesh file's bytes, in double precision, welded as `options` says
 * (MeshReadOptions): OBJ as text (doubles, checked line by line), STL and PLY by three.js's
 * loaders after checks of their headers and sizes, glTF/GLB by glTF Transform (every triangle
 * primitive in world coordinates), a point list (.csv, .json) when accepted. Every problem is a
 * MeshFileError naming `name`: its ending, size, a bad line or header, a loader's exception, no
 * triangles, an index out of range, a coordinate that is not finite, too many vertices or
 * triangles (MESH_LIMITS).
 */
export async function readMeshFile(
  name: string,
  bytes: Uint8Array,
  options: MeshFileReadOptions = {},
): Promise<MeshVertexSet> {
  checkMeshReadOptions(options);
  const format = checkMeshFileSize(name, bytes.byteLength, options.pointLists);
  if (format !== "gltf" && format !== "glb") return readMeshFileSync(name, bytes, options);
  try {
    return vertexSet(
      await gltfTriangles(name, bytes, format === "glb", options.resource),
      null,
      "mesh",
      options,
      name,
      0,
    );
  } catch (error) {
    throw readableError(error, name, format);
  }
}

/** {@link readMeshFile} without glTF (whose reader is asynchronous), for synchronous callers. */
export function readMeshFileSync(
  name: string,
  bytes: Uint8Array,
  options: MeshFileReadOptions = {},
): MeshVertexSet {
  checkMeshReadOptions(options);
  const format = checkMeshFileSize(name, bytes.byteLength, options.pointLists);
  try {
    switch (format) {
      case "csv":
      case "json":
        return vertexSet(readPointList(utf8Text(bytes), format, name), null, "points", options, name);
      case "obj": {
        const text = utf8Text(bytes);
        checkObjText(text, name);
        const obj = objVerticesAndTriangles(text);
        if (obj.indices.length > 0) return vertexSet(obj.positions, obj.indices, "mesh", options, name);
        if (obj.positions.length === 0) failMeshFile(name, "no faces in the OBJ file (and no vertices)");
        return vertexSet(obj.positions, null, "points", options, name);
      }
      case "stl":
        checkStlBytes(bytes, name);
        return fromGeometry(quietly(() => new STLLoader().parse(arrayBuffer(bytes))).result, name, options);
      case "ply":
        checkPlyBytes(bytes, name);
        return fromGeometry(
          quietly(() => new PLYLoader().parse(arrayBuffer(bytes))).result,
          name,
          options,
          true,
        );
      case "gltf":
      case "glb":
        return failMeshFile(name, "glTF meshes are read asynchronously (readMeshFile)");
    }
  } catch (error) {
    throw readableError(error, name, format);
  }
}

/** The bytes as an ArrayBuffer of their own (three.js's loaders take an ArrayBuffer). */
function arrayBuffer(bytes: Uint8Array): ArrayBuffer {
  if (
    bytes.byteOffset === 0 &&
    bytes.byteLength === bytes.buffer.byteLength &&
    bytes.buffer instanceof ArrayBuffer
  )
    return bytes.buffer;
  // A view into a larger buffer (Node's Buffer pool, a subarray): copied, never shared.
  const copy = new Uint8Array(bytes.byteLength);
  copy.set(bytes);
  return copy.buffer;
}

/**
 * The vertices of a three.js loader's geometry: its own index if it has one (PLY), else its
 * corners as a triangle soup joined at identical coordinates (STL). A geometry with no index
 * whose file has no faces (a PLY point cloud) is a point set.
 */
function fromGeometry(
  geometry: BufferGeometry,
  name: string,
  options: MeshReadOptions,
  pointsIfUnindexed = false,
): MeshVertexSet {
  const position = geometry.getAttribute("position");
  if (!position || position.count === 0) failMeshFile(name, "the mesh has no vertices");
  const array = position.array as ArrayLike<number>;
  const index = geometry.getIndex();
  if (index) return vertexSet(array, index.array as ArrayLike<number>, "mesh", options, name);
  return pointsIfUnindexed
    ? vertexSet(array, null, "points", options, name)
    : vertexSet(array, null, "mesh", options, name, 0);
}

function readableError(error: unknown, name: string, format: string): MeshFileError {
  if (error instanceof MeshFileError) return error;
  const reason = ((error as Error)?.message ?? String(error)).split("\n")[0];
  return new MeshFileError(name, `not a readable ${format.toUpperCase()} file: ${reason}`);
}
