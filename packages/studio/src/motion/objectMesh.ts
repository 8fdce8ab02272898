import type { TriangleMesh } from "@animlab/core";
import { Emitter } from "../state/emitter.js";

/** The user's own mesh for the moving object of the 3D Motion view: its file name and triangles. */
export interface ObjectMesh {
  name: string;
  mesh: TriangleMesh;
}

/** What IndexedDB keeps of it: the file's name and bytes (read again on restore). */
interface StoredObjectMesh {
  name: string;
  bytes: Uint8Array;
}

const DATABASE = "animlab-motion";
const STORE = "object-mesh";
const KEY = "object";

/**
 * The Motion lab's object mesh (issue 15: "the user's own (… a mesh in 3D)"): an OBJ, STL,
 * PLY, glTF or GLB file read by @animlab/three's readMeshFile, the CLI's mesh reader
 * (double-precision OBJ text, glTF Transform for glTF/GLB, MESH_LIMITS, MeshFileError naming the
 * file; the FFD lab still reads its files with three.js's loaders, ffd/meshFiles.ts), drawn as the first object in the 3D view in place of
 * the car or arrow. The scene format has no field for it (motion.object is a model, a size and
 * a 2D outline), so it is this browser's choice, kept in IndexedDB (idb-keyval) across reloads
 * and not written to the scene file. The reader and idb-keyval are fetched on first use, not
 * with the Motion lab.
 */
export class ObjectMeshStore {
  readonly changed = new Emitter<void>();
  private current: ObjectMesh | null = null;
  private restoring: Promise<void> | null = null;

  /** The mesh in use, or null (the scene's model is drawn). */
  get mesh(): ObjectMesh | null {
    return this.current;
  }

  /**
   * Reads `bytes` of file `name` as the object's mesh and keeps it (memory and IndexedDB).
   * Rejects with the reader's MeshFileError (the file named) and keeps the previous mesh then.
   */
  async open(name: string, bytes: Uint8Array): Promise<ObjectMesh> {
    const { readMeshFile, toTriangleMesh } = await import("@animlab/three");
    const mesh = toTriangleMesh(await readMeshFile(name, bytes), name);
    this.current = { name, mesh };
    this.changed.emit();
    await this.write({ name, bytes });
    return this.current;
  }

  /** Goes back to the scene's model (forgets the file here and in IndexedDB). */
  async clear(): Promise<void> {
    this.current = null;
    this.changed.emit();
    await this.write(null);
  }

  /**
   * Brings a mesh kept by an earlier visit back (once; later calls wait for the first). A file
   * that no longer reads is dropped quietly: the scene's model is drawn instead.
   */
  restore(): Promise<void> {
    this.restoring ??= (async () => {
      try {
        const { createStore, get } = await import("idb-keyval");
        const stored = await get<StoredObjectMesh>(KEY, createStore(DATABASE, STORE));
        if (!stored || this.current) return;
        const { readMeshFile, toTriangleMesh } = await import("@animlab/three");
        this.current = {
          name: stored.name,
          mesh: toTriangleMesh(await readMeshFile(stored.name, stored.bytes), stored.name),
        };
        this.changed.emit();
      } catch {
        // No IndexedDB (a private window) or a stored file that no longer reads: no mesh.
      }
    })();
    return this.restoring;
  }

  private async write(value: StoredObjectMesh | null): Promise<void> {
    try {
      const { createStore, del, set } = await import("idb-keyval");
      const store = createStore(DATABASE, STORE);
      if (value) await set(KEY, value, store);
      else await del(KEY, store);
    } catch {
      // Kept for this visit only where IndexedDB refuses (a private window, a full disk).
    }
  }
}

/** The studio's one object mesh (the Motion lab's 3D view and its Objects panel share it). */
export const objectMeshStore = new ObjectMeshStore();
