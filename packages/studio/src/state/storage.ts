import { type IndexedDbStorage, openIndexedDbStorage } from "./indexedDbStorage.js";

/**
 * The browser's localStorage, or null when it is unavailable (blocked by privacy settings, or
 * throwing on access in some embedded contexts).
 */
export function localStorageIfAllowed(): Storage | null {
  try {
    const storage = window.localStorage;
    const probe = "animlab.probe";
    storage.setItem(probe, "1");
    storage.removeItem(probe);
    return storage;
  } catch {
    return null;
  }
}

// Loaded before any module that imports this one runs (top-level await), so every lab starts on
// its autosaved scene: a default scene is never shown, or autosaved, over a saved one first.
const local = typeof window === "undefined" ? null : localStorageIfAllowed();
const persistent: IndexedDbStorage | null =
  typeof window === "undefined" ? null : await openIndexedDbStorage(local);

/**
 * Where the studio keeps its autosaves: IndexedDB (with a localStorage mirror, see
 * IndexedDbStorage) when the browser allows it, else localStorage alone, else null (the studio
 * then works without autosave).
 */
export function browserStorage(): Storage | null {
  return persistent ?? local;
}

/** Which store autosaves go to: "indexeddb", "localstorage" or "none". */
export function storageBackend(): "indexeddb" | "localstorage" | "none" {
  return persistent ? "indexeddb" : local ? "localstorage" : "none";
}
