/**
 * The browser's localStorage, or null when it is unavailable (blocked by privacy settings, or
 * throwing on access in some embedded contexts): the studio then works without autosave.
 */
export function browserStorage(): Storage | null {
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
