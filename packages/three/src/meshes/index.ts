// Mesh reading and the built-in models, shared by the studio and the CLI (no DOM, no Node APIs).
export { type BuiltinMeshSpec, builtinMesh } from "./builtinMeshes.js";
export type { GltfResourceReader } from "./gltfTriangles.js";
export { MeshFileError } from "./meshFileError.js";
export {
  MESH_FILE_ACCEPT,
  type MeshFileFormat,
  meshFileFormat,
  type PointListFormat,
  pointListFormat,
} from "./meshFileFormat.js";
export { MESH_LIMITS } from "./meshLimits.js";
export {
  checkMeshReadOptions,
  type MeshReadOptions,
  type MeshVertexSet,
  toTriangleMesh,
} from "./meshVertexSet.js";
export {
  checkMeshFileSize,
  type MeshFileReadOptions,
  readMeshFile,
  readMeshFileSync,
} from "./readMeshFile.js";
