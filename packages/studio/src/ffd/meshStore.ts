import type { TriangleMesh } from "@animlab/core";
import { createStore, get, set, type UseStore } from "idb-keyval";
import { parseMeshFile } from "./meshFiles.js";

/** One imported mesh file, as kept in IndexedDB: its bytes (parsed again on load) and name. */
interface StoredMeshFile {
  name: string;
  bytes: ArrayBuffer;
  vertices: number;
  triangles: number;
}

/** A mesh file the lab can deform now: its content hash and the welded mesh. */
export interface ResolvedMeshFile {
  hash: string;
  mesh: TriangleMesh;
}

/**
 * The studio's mesh files (FFD lab): imported files are kept in this browser's IndexedDB
 * (idb-keyval, database "animlab-meshes") so a scene naming one (`mesh: {type: "file", path}`)
 * survives a reload. Files are stored by content hash (SHA-256 of the bytes: the same file is
 * stored once); the scene's path, the file's name, maps to the hash of the last file imported
 * under that name, as a folder beside a scene file would hold it for the CLI.
 *
 * The view needs meshes synchronously: `resolved(path)` answers from memory, `load(path)`
 * brings a stored file into memory (parsed again by the same loaders).
 */
export class MeshStore {
  private readonly byHash = new Map<string, TriangleMesh>();
  private readonly hashOfPath = new Map<string, string>();
  private readonly loading = new Map<string, Promise<ResolvedMeshFile | null>>();
  private idb: UseStore | null = null;

  private get db(): UseStore {
    this.idb ??= createStore("animlab-meshes", "files");
    return this.idb;
  }

  /** The mesh named `path` if it is in memory. */
  resolved(path: string): ResolvedMeshFile | null {
    const hash = this.hashOfPath.get(path);
    const mesh = hash === undefined ? undefined : this.byHash.get(hash);
    return hash !== undefined && mesh ? { hash, mesh } : null;
  }

  /**
   * Keeps a parsed, valid mesh file: stores its bytes in IndexedDB under its hash and its name
   * there and in memory. Throws (and keeps nothing in memory) when IndexedDB refuses it.
   */
  async add(name: string, bytes: ArrayBuffer, mesh: TriangleMesh): Promise<ResolvedMeshFile> {
    const hash = await contentHash(bytes);
    const stored: StoredMeshFile = {
      name,
      bytes,
      vertices: mesh.positions.length / 3,
      triangles: mesh.indices.length / 3,
    };
    if ((await get(`hash:${hash}`, this.db)) === undefined) await set(`hash:${hash}`, stored, this.db);
    await set(`path:${name}`, hash, this.db);
    this.byHash.set(hash, mesh);
    this.hashOfPath.set(name, hash);
    this.loading.delete(name);
    return { hash, mesh };
  }

  /**
   * Brings the file named `path` from IndexedDB into memory; null when this browser has no file
   * of that name. A stored file that no longer parses rejects with the loader's MeshFileError.
   */
  load(path: string): Promise<ResolvedMeshFile | null> {
    const inMemory = this.resolved(path);
    if (inMemory) return Promise.resolve(inMemory);
    let pending = this.loading.get(path);
    if (!pending) {
      pending = this.read(path);
      this.loading.set(path, pending);
      pending.catch(() => this.loading.delete(path));
    }
    return pending;
  }

  private async read(path: string): Promise<ResolvedMeshFile | null> {
    const hash = await get<string>(`path:${path}`, this.db);
    if (hash === undefined) return null;
    const stored = await get<StoredMeshFile>(`hash:${hash}`, this.db);
    if (!stored) return null;
    const mesh = this.byHash.get(hash) ?? (await parseMeshFile(path, stored.bytes));
    this.byHash.set(hash, mesh);
    this.hashOfPath.set(path, hash);
    return { hash, mesh };
  }
}

/** SHA-256 of the bytes, hex (Web Crypto). */
export async function contentHash(bytes: ArrayBuffer): Promise<string> {
  const digest = new Uint8Array(await crypto.subtle.digest("SHA-256", bytes));
  return Array.from(digest, (b) => b.toString(16).padStart(2, "0")).join("");
}

/** The studio's one mesh store. */
export const meshStore = new MeshStore();
