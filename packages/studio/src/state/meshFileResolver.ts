import type { TriangleMesh } from "@animlab/core";

/**
 * Where the shell finds the mesh file an FFD scene names (`mesh: {type: "file", path}`) — for the
 * Versions… panel's picture of an FFD version: the FFD lab's mesh store (files imported in this
 * browser, kept in IndexedDB), which the lab registers here when it is built, since the store's
 * reader and messages come with the lab, not with the shell. Null before that, and for a file
 * this browser does not have.
 */
export type MeshFileResolver = (path: string) => Promise<TriangleMesh | null>;

let current: MeshFileResolver | null = null;

/** The FFD lab registers its mesh store's reader (or null to withdraw it). */
export function setMeshFileResolver(resolver: MeshFileResolver | null): void {
  current = resolver;
}

/** The mesh file named `path`, parsed as the FFD lab parses it, or null when it cannot be had. */
export async function resolveMeshFile(path: string): Promise<TriangleMesh | null> {
  if (!current) return null;
  try {
    return await current(path);
  } catch {
    return null; // a stored file that no longer parses has no picture; the lab says why when opened
  }
}
