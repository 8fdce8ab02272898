/**
 * Which versions of a lab the studio keeps (the policy; versionHistory.ts stores them). A
 * version is one distinct autosaved state of a lab's scene.
 *
 * Kept: the newest RECENT_VERSIONS versions; for every hour of the last KEEP_HOURLY_MS, the
 * newest version saved in that hour; every pinned version (a copy the user kept, the work a
 * file was opened over) of the last KEEP_HOURLY_MS. Then, while the kept versions take more
 * than the budget, the oldest go first. So the history never exceeds its budget, however many
 * edits are made.
 */
export const RECENT_VERSIONS = 50;
export const HOUR_MS = 3_600_000;
export const KEEP_HOURLY_MS = 7 * 24 * HOUR_MS;
/** Storage budget of one lab's versions: 4 MiB (the studio's four labs: 16 MiB at most). */
export const VERSION_BUDGET_BYTES = 4 * 1024 * 1024;
/** What an index entry costs besides its texts (id, time, digest, label), in bytes. */
export const ENTRY_OVERHEAD_BYTES = 256;

export interface VersionEntry {
  readonly id: string;
  /** Milliseconds since the epoch. */
  readonly savedAt: number;
  /** What the version takes in storage (versionBytes). */
  readonly bytes: number;
  /** textDigest of the scene text (tells distinct states apart). */
  readonly digest: string;
  /** Why it was kept, when not by autosave ("Before opening rod.json", "Your copy …"). */
  readonly label?: string;
  /** Kept for a week whatever the number of later edits (still within the budget). */
  readonly pinned?: boolean;
}

/**
 * Bytes a version takes: its scene and view texts at 2 bytes per UTF-16 code unit (the most a
 * browser stores a string in) plus ENTRY_OVERHEAD_BYTES.
 */
export function versionBytes(scene: string, view: string | null): number {
  return 2 * (scene.length + (view?.length ?? 0)) + ENTRY_OVERHEAD_BYTES;
}

/**
 * The versions to keep of `entries` (oldest first, as stored) at time `now`, oldest first.
 * Pure: the same entries and time give the same answer.
 */
export function retainedVersions(
  entries: readonly VersionEntry[],
  now: number,
  budgetBytes = VERSION_BUDGET_BYTES,
): VersionEntry[] {
  const keep = new Set<VersionEntry>();
  for (let i = Math.max(0, entries.length - RECENT_VERSIONS); i < entries.length; i++) keep.add(entries[i]!);
  const newestOfHour = new Map<number, VersionEntry>();
  for (const entry of entries) {
    if (now - entry.savedAt > KEEP_HOURLY_MS) continue;
    if (entry.pinned) keep.add(entry);
    const hour = Math.floor(entry.savedAt / HOUR_MS);
    const held = newestOfHour.get(hour);
    if (!held || entry.savedAt >= held.savedAt) newestOfHour.set(hour, entry);
  }
  for (const entry of newestOfHour.values()) keep.add(entry);
  const kept = entries.filter((entry) => keep.has(entry));
  let total = 0;
  for (const entry of kept) total += entry.bytes;
  let first = 0;
  while (total > budgetBytes && first < kept.length) total -= kept[first++]!.bytes;
  return kept.slice(first);
}
