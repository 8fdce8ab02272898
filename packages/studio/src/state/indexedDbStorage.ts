import { createStore, delMany, entries, setMany, type UseStore } from "idb-keyval";
import { t } from "../i18n/index.js";
import { formatCount } from "../ui/format.js";
import {
  type AutosaveRevision,
  chooseStartupCopy,
  parseRevision,
  revisionKey,
  type StoredCopy,
} from "./autosaveRecord.js";
import { Emitter } from "./emitter.js";

/** The studio's IndexedDB database and object store (idb-keyval): one record per key. */
export const STUDIO_DB_NAME = "animlab";
export const STUDIO_DB_STORE = "studio";
/** Set in IndexedDB once the localStorage autosaves of an earlier studio were copied over. */
export const MIGRATED_MARKER = "animlab.migrated-from-localStorage.v1";
/** Keys the studio persists (scenes, views, open lab, playback times) all start with this. */
const STUDIO_PREFIX = "animlab.";
/** How long start-up waits for IndexedDB before it falls back to localStorage. */
const OPEN_TIMEOUT_MS = 3000;

/** What a guarded (compare-and-set) write found. */
export type GuardedOutcome =
  | { readonly kind: "written" }
  /** Another tab saved first: its scene text and revision (nothing of ours was written). */
  | { readonly kind: "conflict"; readonly scene: string; readonly revision: AutosaveRevision | undefined }
  | { readonly kind: "failed"; readonly error: Error };

/** The condition of a guarded write: the revision stored under `key` is still `expectedRev`. */
export interface WriteGuard {
  readonly key: string;
  readonly expectedRev: number;
  /** The key whose stored text a conflict reports (the scene of that revision). */
  readonly sceneKey: string;
}

/** A copy that lost at start-up to the other store's (see chooseStartupCopy), kept as a version. */
export interface DisplacedCopy extends StoredCopy {
  readonly key: string;
}

/**
 * A synchronous Storage whose store of record is IndexedDB.
 *
 * The labs keep their synchronous Storage API (autosave, views, open lab, time): reads come
 * from a map loaded from IndexedDB before any lab is created, writes update the map at once and
 * are written to IndexedDB in the order they were made (idb-keyval, one transaction each).
 *
 * localStorage, when the browser allows it, keeps a mirror of every value that fits: it is
 * written synchronously, so a reload straight after an edit (whose IndexedDB transaction the
 * unload may abort) loses nothing. A mirror write that fails (quota) removes the mirror's copy,
 * so the mirror is never older than IndexedDB; at start-up a mirrored value wins, else the
 * IndexedDB one. A scene too large for localStorage is kept by IndexedDB alone.
 */
export class IndexedDbStorage implements Storage {
  /** An IndexedDB write failed (the studio reports it; the value stays in memory). */
  readonly failed = new Emitter<Error>();
  private queue: Promise<void> = Promise.resolve();
  private pendingWrites = 0;

  constructor(
    private readonly store: UseStore,
    private readonly items: Map<string, string>,
    private readonly mirror: Storage | null,
    /** Copies that lost at start-up (the caller keeps them as versions). */
    readonly displaced: readonly DisplacedCopy[] = [],
  ) {}

  get length(): number {
    return this.items.size;
  }

  key(index: number): string | null {
    return [...this.items.keys()][index] ?? null;
  }

  getItem(key: string): string | null {
    return this.items.get(key) ?? null;
  }

  setItem(key: string, value: string): void {
    const text = String(value);
    this.items.set(key, text);
    this.writeMirror(key, text);
    this.enqueue(() => setMany([[key, text]], this.store));
  }

  removeItem(key: string): void {
    this.items.delete(key);
    this.writeMirror(key, null);
    this.enqueue(() => delMany([key], this.store));
  }

  clear(): void {
    const keys = [...this.items.keys()];
    for (const key of keys) this.removeItem(key);
  }

  /**
   * Writes `values` (e.g. a scene, its revision and its view) in ONE IndexedDB transaction, and
   * only if the revision stored under `guard.key` is still `guard.expectedRev` when the
   * transaction runs: IndexedDB runs the read-write transactions of every tab on one store one
   * after another, so two tabs can never both write over the same revision. The map and the
   * localStorage mirror are updated at once (a reload straight after keeps the save); on a
   * conflict the caller puts the winner back with {@link adopt}.
   */
  writeGuarded(values: readonly (readonly [string, string])[], guard: WriteGuard): Promise<GuardedOutcome> {
    for (const [key, value] of values) {
      this.items.set(key, value);
      this.writeMirror(key, value);
    }
    let outcome: GuardedOutcome = { kind: "written" };
    this.pendingWrites++;
    const run = this.queue.then(() =>
      this.store(
        "readwrite",
        (objects) =>
          new Promise<GuardedOutcome>((resolve) => {
            const tx = objects.transaction;
            let result: GuardedOutcome = { kind: "written" };
            let refused: unknown;
            const stored = objects.get(guard.key);
            stored.onsuccess = () => {
              const revision = parseRevision(asText(stored.result));
              const storedRev = revision?.rev ?? 0;
              if (storedRev !== guard.expectedRev) {
                const scene = objects.get(guard.sceneKey);
                scene.onsuccess = () => {
                  result = { kind: "conflict", scene: asText(scene.result) ?? "", revision };
                };
                return;
              }
              try {
                for (const [key, value] of values) objects.put(value, key);
              } catch (error) {
                refused = error; // e.g. QuotaExceededError thrown by put: nothing of the save is kept
                tx.abort();
              }
            };
            tx.oncomplete = () => resolve(result);
            tx.onabort = tx.onerror = () =>
              resolve({
                kind: "failed",
                error: new Error(
                  t("studio:storage.indexedDbFailed", { message: describeError(refused ?? tx.error) }),
                ),
              });
          }),
      ).catch(
        (error: unknown): GuardedOutcome => ({
          kind: "failed",
          error: new Error(t("studio:storage.indexedDbFailed", { message: describeError(error) })),
        }),
      ),
    );
    this.queue = run
      .then(
        (result) => {
          outcome = result;
        },
        () => undefined,
      )
      .finally(() => {
        this.pendingWrites--;
      });
    return this.queue.then(() => outcome);
  }

  /**
   * Takes values another tab has written (its broadcast, or a conflict's winner) into the map
   * and the localStorage mirror, without writing them to IndexedDB again.
   */
  adopt(values: readonly (readonly [string, string])[]): void {
    for (const [key, value] of values) {
      this.items.set(key, value);
      this.writeMirror(key, value);
    }
  }

  /** Resolves when every write made so far is committed to IndexedDB. */
  committed(): Promise<void> {
    return this.queue;
  }

  /** Writes not yet committed to IndexedDB. */
  get pending(): number {
    return this.pendingWrites;
  }

  private enqueue(write: () => Promise<void>): void {
    this.pendingWrites++;
    this.queue = this.queue
      .then(write)
      .catch((error: unknown) => {
        this.failed.emit(new Error(t("studio:storage.indexedDbFailed", { message: asError(error).message })));
      })
      .finally(() => {
        this.pendingWrites--;
      });
  }

  private writeMirror(key: string, value: string | null): void {
    if (!this.mirror) return;
    try {
      if (value === null) this.mirror.removeItem(key);
      else this.mirror.setItem(key, value);
    } catch {
      try {
        this.mirror.removeItem(key); // never leave an older copy that would win at start-up
      } catch {
        // the mirror is unusable: IndexedDB still has the value
      }
    }
  }
}

function asError(error: unknown): Error {
  return error instanceof Error ? error : new Error(String(error));
}

/** "QuotaExceededError: …" for a DOMException, else the message. */
function describeError(error: unknown): string {
  if (error instanceof DOMException) return `${error.name}: ${error.message}`;
  return asError(error).message;
}

function asText(value: unknown): string | undefined {
  if (value === undefined || value === null) return undefined;
  return typeof value === "string" ? value : String(value);
}

function timeout(ms: number): Promise<never> {
  return new Promise((_, reject) =>
    setTimeout(() => reject(new Error(t("studio:storage.indexedDbTimeout", { ms: formatCount(ms) }))), ms),
  );
}

/** The studio keys of a localStorage (or none when it cannot be read). */
function studioEntries(storage: Storage | null): [string, string][] {
  if (!storage) return [];
  const out: [string, string][] = [];
  try {
    for (let i = 0; i < storage.length; i++) {
      const key = storage.key(i);
      if (key === null || !key.startsWith(STUDIO_PREFIX)) continue;
      const value = storage.getItem(key);
      if (value !== null) out.push([key, value]);
    }
  } catch {
    return [];
  }
  return out;
}

/**
 * Opens the studio's IndexedDB store and loads it, or resolves null when IndexedDB is missing,
 * fails or does not answer in time (the studio then uses localStorage alone). The first time,
 * the autosaves an earlier studio kept in localStorage are copied to IndexedDB (the migration);
 * on every start a localStorage mirror value newer than IndexedDB's is written back to it.
 */
export async function openIndexedDbStorage(
  mirror: Storage | null,
  idb: IDBFactory | undefined = globalThis.indexedDB,
): Promise<IndexedDbStorage | null> {
  if (!idb) return null;
  try {
    const store = createStore(STUDIO_DB_NAME, STUDIO_DB_STORE);
    const stored = await Promise.race([entries<IDBValidKey, unknown>(store), timeout(OPEN_TIMEOUT_MS)]);
    const items = new Map<string, string>();
    let migrated = false;
    for (const [key, value] of stored) {
      if (key === MIGRATED_MARKER) migrated = true;
      else if (typeof key === "string")
        // A value that is not text (written by something else) is kept as text, so that the
        // lab's restore reports it as an unreadable scene instead of the studio failing here.
        items.set(key, typeof value === "string" ? value : String(value));
    }
    const newer: [IDBValidKey, string][] = [];
    const mirrored = new Map(studioEntries(mirror));
    const displaced: DisplacedCopy[] = [];
    const revisioned = new Set<string>();
    for (const key of new Set([...items.keys(), ...mirrored.keys()])) {
      const rev = revisionKey(key);
      if (!items.has(rev) && !mirrored.has(rev)) continue;
      // A scene with revisions: the copy of higher standing wins (autosaveRecord.ts).
      revisioned.add(key).add(rev);
      const copy = (from: Map<string, string>): StoredCopy | undefined => {
        const scene = from.get(key);
        return scene === undefined ? undefined : { scene, revision: parseRevision(from.get(rev)) };
      };
      const { chosen, displaced: loser } = chooseStartupCopy(copy(items), copy(mirrored));
      if (loser) displaced.push({ key, ...loser });
      if (chosen !== "mirror") continue;
      for (const k of [key, rev]) {
        const value = mirrored.get(k);
        if (value === undefined || items.get(k) === value) continue;
        items.set(k, value);
        newer.push([k, value]);
      }
    }
    for (const [key, value] of mirrored) {
      if (revisioned.has(key)) continue;
      if (items.get(key) !== value) {
        items.set(key, value);
        newer.push([key, value]);
      }
    }
    if (!migrated) newer.push([MIGRATED_MARKER, new Date().toISOString()]);
    if (newer.length > 0) await setMany(newer, store);
    // The mirror follows the chosen copies (a displaced mirror copy is never chosen later).
    const result = new IndexedDbStorage(store, items, mirror, displaced);
    for (const key of revisioned) {
      const value = items.get(key);
      if (value !== undefined && mirrored.get(key) !== value) result.adopt([[key, value]]);
    }
    return result;
  } catch {
    return null;
  }
}
