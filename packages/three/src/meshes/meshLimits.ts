/**
 * The one table of mesh-file limits, used by the studio and the CLI alike (issue 14: the studio
 * refused files over 64 MiB, the CLI over 256 MiB). A file is refused before it is read when it
 * has more bytes than `fileBytes`; after reading (and welding), a mesh with more vertices or
 * triangles than these is refused: the studio and the CLI deform every vertex at every frame,
 * and the studio keeps the file's bytes in memory and IndexedDB.
 */
export const MESH_LIMITS: Readonly<{ fileBytes: number; vertices: number; triangles: number }> =
  Object.freeze({
    fileBytes: 64 * 1024 * 1024,
    vertices: 1_000_000,
    triangles: 2_000_000,
  });
