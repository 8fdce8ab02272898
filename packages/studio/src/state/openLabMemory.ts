import type { LabKind } from "./editableScene.js";

/** Storage key of the lab that was open, so a reload reopens it. */
export const OPEN_LAB_STORAGE_KEY = "animlab.studio.lab.v1";

/** The lab that was open last, if it is one of `known`. */
export function readOpenLab(storage: Storage, known: readonly LabKind[]): LabKind | null {
  try {
    const value = storage.getItem(OPEN_LAB_STORAGE_KEY);
    return known.find((kind) => kind === value) ?? null;
  } catch {
    return null;
  }
}

/** Remembers the open lab (written at once: switching labs is rare). Returns false on failure. */
export function writeOpenLab(storage: Storage, kind: LabKind): boolean {
  try {
    storage.setItem(OPEN_LAB_STORAGE_KEY, kind);
    return true;
  } catch {
    return false;
  }
}
