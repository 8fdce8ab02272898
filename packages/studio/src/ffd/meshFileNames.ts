/** The mesh files the FFD lab reads (three.js loaders), by file-name ending. */
export type MeshFileFormat = "obj" | "stl" | "ply" | "gltf" | "glb";

/** The file picker's filter. */
export const MESH_FILE_ACCEPT = ".obj,.stl,.ply,.gltf,.glb";

const FORMATS: Record<string, MeshFileFormat> = {
  obj: "obj",
  stl: "stl",
  ply: "ply",
  gltf: "gltf",
  glb: "glb",
};

/** The format of a file name by its ending, or null for a file that is not a mesh file. */
export function meshFileFormat(name: string): MeshFileFormat | null {
  const dot = name.lastIndexOf(".");
  return dot < 0 ? null : (FORMATS[name.slice(dot + 1).toLowerCase()] ?? null);
}
