/**
 * The revision that goes with every autosaved scene: which save it is (`rev`, counted per lab
 * across every tab of the browser), which tab made it, when, and a digest of the exact scene
 * text it belongs to. It is stored next to the scene (key `<scene key>.rev`), in the same
 * IndexedDB transaction, so a reader can tell a scene from its revision's and a crash between
 * two localStorage writes from a complete save (see docs/reliability.md).
 */
export interface AutosaveRevision {
  /** 1, 2, 3, … for the lab's successive saves; 0 for a scene saved before revisions existed. */
  readonly rev: number;
  /** The tab that made this save (random per page load, see tabSync.ts). */
  readonly tab: string;
  /** Milliseconds since the epoch. */
  readonly savedAt: number;
  /** textDigest of the scene text saved with this revision. */
  readonly digest: string;
}

/** Storage key of the revision of the scene stored under `sceneKey`. */
export function revisionKey(sceneKey: string): string {
  return `${sceneKey}.rev`;
}

/**
 * FNV-1a (32-bit) over the UTF-16 code units of `text`, with the length: "<length>:<hash hex>".
 * Not cryptographic; it only tells two scene texts apart (a random collision is 1 in 2^32 for
 * texts of the same length). Source: Fowler, Noll, Vo, "FNV hash", IETF draft-eastlake-fnv.
 */
export function textDigest(text: string): string {
  let hash = 0x811c9dc5; // FNV offset basis
  for (let i = 0; i < text.length; i++) {
    hash ^= text.charCodeAt(i);
    hash = Math.imul(hash, 0x01000193) >>> 0; // FNV prime 16777619
  }
  return `${text.length}:${hash.toString(16).padStart(8, "0")}`;
}

/** A revision record read from storage, or undefined when absent or not one. */
export function parseRevision(text: string | null | undefined): AutosaveRevision | undefined {
  if (typeof text !== "string") return undefined;
  try {
    const value: unknown = JSON.parse(text);
    if (typeof value !== "object" || value === null) return undefined;
    const { rev, tab, savedAt, digest } = value as Record<string, unknown>;
    if (typeof rev !== "number" || !Number.isInteger(rev) || rev < 0) return undefined;
    if (typeof tab !== "string" || typeof digest !== "string") return undefined;
    if (typeof savedAt !== "number" || !Number.isFinite(savedAt)) return undefined;
    return { rev, tab, savedAt, digest };
  } catch {
    return undefined;
  }
}

/** One stored copy of a lab's autosave: the scene text and the revision stored with it. */
export interface StoredCopy {
  readonly scene: string;
  readonly revision: AutosaveRevision | undefined;
}

/**
 * How far a stored copy can be trusted: its revision when the revision's digest is the scene's
 * (a complete save); one less when it is not (the revision of the next save was written, the
 * scene of that save was not: the scene is the previous save's); -1 with no revision (a
 * scene from before revisions).
 */
export function copyStanding(copy: StoredCopy): number {
  if (!copy.revision) return -1;
  return copy.revision.digest === textDigest(copy.scene) ? copy.revision.rev : copy.revision.rev - 1;
}

/**
 * Which of the two stored copies of a lab's autosave a new page starts from: IndexedDB's (the
 * store of record, whose saves are compare-and-set transactions across tabs) or the
 * localStorage mirror's (written synchronously, so it has the last save when an unload
 * aborted IndexedDB's transaction). The copy of higher standing wins; at equal standing
 * IndexedDB's, except that with no revisions on either side the mirror wins (the studio
 * before revisions did the same). The other copy, when its scene differs, is returned as
 * `displaced` so that the caller keeps it as a version: nothing is dropped unseen.
 */
export function chooseStartupCopy(
  indexedDb: StoredCopy | undefined,
  mirror: StoredCopy | undefined,
): { chosen: "indexeddb" | "mirror"; displaced: StoredCopy | undefined } {
  if (!mirror) return { chosen: "indexeddb", displaced: undefined };
  if (!indexedDb) return { chosen: "mirror", displaced: undefined };
  const fromIdb = copyStanding(indexedDb);
  const fromMirror = copyStanding(mirror);
  const mirrorWins = fromMirror > fromIdb || (fromMirror === -1 && fromIdb === -1);
  const loser = mirrorWins ? indexedDb : mirror;
  const winner = mirrorWins ? mirror : indexedDb;
  return {
    chosen: mirrorWins ? "mirror" : "indexeddb",
    displaced: loser.scene === winner.scene ? undefined : loser,
  };
}
