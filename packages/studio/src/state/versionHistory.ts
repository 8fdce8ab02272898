import { createStore, type UseStore } from "idb-keyval";
import { t } from "../i18n/index.js";
import { textDigest } from "./autosaveRecord.js";
import { Emitter } from "./emitter.js";
import {
  retainedVersions,
  VERSION_BUDGET_BYTES,
  type VersionEntry,
  versionBytes,
} from "./versionRetention.js";

/** A version's content: the scene text (core's format v1) and the 2D view it was edited in. */
export interface VersionRecord {
  readonly scene: string;
  readonly view: string | null;
}

/** One step of a lab's history store: the new index, the record to add, the records to drop. */
export interface VersionChange {
  readonly index: readonly VersionEntry[];
  readonly put?: { readonly id: string; readonly record: VersionRecord };
  readonly remove: readonly string[];
}

/**
 * Where versions are stored. `update` reads a lab's index, applies `change` and writes the new
 * index with the added and removed records in one atomic step (an IndexedDB transaction: a
 * crash keeps either the old index and records or the new ones, and two tabs' updates run one
 * after the other).
 */
export interface VersionBackend {
  update(lab: string, change: (index: readonly VersionEntry[]) => VersionChange | undefined): Promise<void>;
  list(lab: string): Promise<readonly VersionEntry[]>;
  read(lab: string, id: string): Promise<VersionRecord | undefined>;
}

/** What to keep. `pinned` versions (a copy, the work a file was opened over) stay a week. */
export interface NewVersion extends VersionRecord {
  readonly label?: string;
  readonly pinned?: boolean;
}

/**
 * A bounded history of every lab's distinct states (retention: versionRetention.ts). Autosave
 * adds each state it saves; a state equal to the newest version is not added again (unless
 * pinned with a label); a state larger than the whole budget is not kept (reported by the
 * returned value). Adds are made one after another, each one atomic.
 */
export class VersionHistory {
  /** A write failed (storage full or refused): the history is incomplete, editing goes on. */
  readonly failed = new Emitter<Error>();
  /** A lab's versions changed (the Versions panel refreshes). */
  readonly changed = new Emitter<string>();
  private queue: Promise<unknown> = Promise.resolve();

  constructor(
    private readonly backend: VersionBackend,
    private readonly now: () => number = Date.now,
    readonly budgetBytes = VERSION_BUDGET_BYTES,
  ) {}

  /** Adds `version` to `lab`'s history; resolves to its id, or null when not added. */
  add(lab: string, version: NewVersion): Promise<string | null> {
    const run = this.queue.then(() => this.addNow(lab, version));
    this.queue = run.catch(() => undefined);
    return run.then(
      (id) => {
        if (id !== null) this.changed.emit(lab);
        return id;
      },
      (error: unknown) => {
        this.failed.emit(new Error(t("studio:storage.versionFailed", { message: describe(error) })));
        return null;
      },
    );
  }

  /** `lab`'s versions, newest first. */
  async list(lab: string): Promise<VersionEntry[]> {
    await this.queue;
    return [...(await this.backend.list(lab))].reverse();
  }

  read(lab: string, id: string): Promise<VersionRecord | undefined> {
    return this.backend.read(lab, id);
  }

  /** Resolves when every add made so far is stored. */
  settled(): Promise<void> {
    return this.queue.then(() => undefined);
  }

  private async addNow(lab: string, version: NewVersion): Promise<string | null> {
    const bytes = versionBytes(version.scene, version.view);
    if (bytes > this.budgetBytes) return null;
    const digest = textDigest(version.scene);
    const savedAt = this.now();
    let added: string | null = null;
    await this.backend.update(lab, (index) => {
      const newest = index[index.length - 1];
      if (!version.pinned && newest && newest.digest === digest) return undefined;
      const id = `${savedAt.toString(36)}-${Math.random().toString(36).slice(2, 8)}`;
      const entry: VersionEntry = {
        id,
        savedAt,
        bytes,
        digest,
        ...(version.label ? { label: version.label } : {}),
        ...(version.pinned ? { pinned: true } : {}),
      };
      const kept = retainedVersions([...index, entry], savedAt, this.budgetBytes);
      const keptIds = new Set(kept.map((e) => e.id));
      added = keptIds.has(id) ? id : null;
      return {
        index: kept,
        ...(added ? { put: { id, record: { scene: version.scene, view: version.view } } } : {}),
        remove: index.filter((e) => !keptIds.has(e.id)).map((e) => e.id),
      };
    });
    return added;
  }
}

/** Versions in memory (a page without IndexedDB keeps them for its lifetime; unit tests). */
export class MemoryVersionBackend implements VersionBackend {
  private readonly indexes = new Map<string, readonly VersionEntry[]>();
  private readonly records = new Map<string, VersionRecord>();

  async update(
    lab: string,
    change: (index: readonly VersionEntry[]) => VersionChange | undefined,
  ): Promise<void> {
    const result = change(this.indexes.get(lab) ?? []);
    if (!result) return;
    if (result.put) this.records.set(`${lab}/${result.put.id}`, result.put.record);
    for (const id of result.remove) this.records.delete(`${lab}/${id}`);
    this.indexes.set(lab, result.index);
  }

  async list(lab: string): Promise<readonly VersionEntry[]> {
    return this.indexes.get(lab) ?? [];
  }

  async read(lab: string, id: string): Promise<VersionRecord | undefined> {
    return this.records.get(`${lab}/${id}`);
  }

  /** Every stored record's bytes (versionBytes), for the budget check. */
  storedBytes(lab: string): number {
    let total = 0;
    for (const [key, record] of this.records)
      if (key.startsWith(`${lab}/`)) total += versionBytes(record.scene, record.view);
    return total;
  }

  recordCount(lab: string): number {
    let count = 0;
    for (const key of this.records.keys()) if (key.startsWith(`${lab}/`)) count++;
    return count;
  }
}

/** IndexedDB database of the versions (its own database: idb-keyval keeps one store per database). */
export const VERSIONS_DB_NAME = "animlab-versions";
export const VERSIONS_DB_STORE = "versions";

/** Versions in IndexedDB: key "index.<lab>" holds the entries, "record.<lab>.<id>" each version. */
export class IndexedDbVersionBackend implements VersionBackend {
  private readonly store: UseStore;

  constructor() {
    this.store = createStore(VERSIONS_DB_NAME, VERSIONS_DB_STORE);
  }

  update(lab: string, change: (index: readonly VersionEntry[]) => VersionChange | undefined): Promise<void> {
    return this.store(
      "readwrite",
      (objects) =>
        new Promise<void>((resolve, reject) => {
          const tx = objects.transaction;
          let refused: unknown;
          const read = objects.get(`index.${lab}`);
          read.onsuccess = () => {
            try {
              const result = change(Array.isArray(read.result) ? (read.result as VersionEntry[]) : []);
              if (!result) return;
              if (result.put) objects.put(result.put.record, `record.${lab}.${result.put.id}`);
              for (const id of result.remove) objects.delete(`record.${lab}.${id}`);
              objects.put(result.index, `index.${lab}`);
            } catch (error) {
              refused = error; // e.g. QuotaExceededError: the old index and records stay
              tx.abort();
            }
          };
          tx.oncomplete = () => resolve();
          tx.onabort = tx.onerror = () =>
            reject(refused ?? tx.error ?? new Error(t("studio:storage.transactionAborted")));
        }),
    );
  }

  list(lab: string): Promise<readonly VersionEntry[]> {
    return this.store("readonly", (objects) =>
      requestResult(objects.get(`index.${lab}`)).then((value) => (Array.isArray(value) ? value : [])),
    );
  }

  read(lab: string, id: string): Promise<VersionRecord | undefined> {
    return this.store("readonly", (objects) =>
      requestResult(objects.get(`record.${lab}.${id}`)).then((value) => {
        if (typeof value !== "object" || value === null) return undefined;
        const { scene, view } = value as Record<string, unknown>;
        if (typeof scene !== "string") return undefined;
        return { scene, view: typeof view === "string" ? view : null };
      }),
    );
  }
}

function requestResult(request: IDBRequest): Promise<unknown> {
  return new Promise((resolve, reject) => {
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

function describe(error: unknown): string {
  if (typeof DOMException !== "undefined" && error instanceof DOMException)
    return `${error.name}: ${error.message}`;
  return error instanceof Error ? error.message : String(error);
}
