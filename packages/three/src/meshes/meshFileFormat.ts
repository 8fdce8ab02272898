/** The mesh files animlab reads (OBJ, STL, PLY, glTF, GLB) and the point lists (CSV, JSON), by file-name ending. */
export type MeshFileFormat = "obj" | "stl" | "ply" | "gltf" | "glb";
/** The formats of a point list file (an FFD point set without faces): CSV x,y,z lines or JSON. */
export type PointListFormat = "csv" | "json";

/** A file picker's filter for the mesh files (point lists are for the CLI's `sample`). */
export const MESH_FILE_ACCEPT = ".obj,.stl,.ply,.gltf,.glb";

const MESH_FORMATS: Record<string, MeshFileFormat> = {
  obj: "obj",
  stl: "stl",
  ply: "ply",
  gltf: "gltf",
  glb: "glb",
};

function ending(name: string): string {
  const dot = name.lastIndexOf(".");
  return dot < 0 ? "" : name.slice(dot + 1).toLowerCase();
}

/** The format of a file name by its ending (any case), or null for a file that is not a mesh file. */
export function meshFileFormat(name: string): MeshFileFormat | null {
  return MESH_FORMATS[ending(name)] ?? null;
}

/** The point-list format of a file name (.csv or .json), or null. */
export function pointListFormat(name: string): PointListFormat | null {
  const e = ending(name);
  return e === "csv" || e === "json" ? e : null;
}
