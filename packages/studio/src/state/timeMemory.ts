import type { LabKind } from "./editableScene.js";

/** Storage key of a lab's playback time, so a reload shows the same instant. */
export function timeStorageKey(kind: LabKind): string {
  return `animlab.studio.time.v1.${kind}`;
}

/** The saved time in seconds, if any (not validated against the scene: the clock clamps it). */
export function readSavedTime(storage: Storage, kind: LabKind): number | null {
  try {
    const text = storage.getItem(timeStorageKey(kind));
    const value = text === null ? Number.NaN : Number(text);
    return Number.isFinite(value) && value >= 0 ? value : null;
  } catch {
    return null;
  }
}

/** Saves the time (a failure is ignored: the time is a convenience, the scene is autosaved). */
export function writeSavedTime(storage: Storage, kind: LabKind, time: number): void {
  try {
    storage.setItem(timeStorageKey(kind), String(time));
  } catch {
    // ignored
  }
}
