import { type PathScene, parseSceneOfKind, type ViewTransform } from "@animlab/core";
import type { SceneStore, Snapshot } from "./sceneStore.js";

/** localStorage key of the autosaved scene (core's scene format v1, as JSON). */
export const SCENE_STORAGE_KEY = "animlab.scene.v1";
/** The 2D view transform the scene was being edited in, so a reload looks the same. */
export const VIEW_STORAGE_KEY = "animlab.studio.view.v1";

export type Restored =
  | { kind: "none" }
  | { kind: "restored"; scene: PathScene; view: ViewTransform | undefined }
  | { kind: "invalid"; error: Error };

/** The autosaved scene, if there is one and core accepts it. */
export function restoreAutosave(storage: Storage): Restored {
  let text: string | null;
  try {
    text = storage.getItem(SCENE_STORAGE_KEY);
  } catch (error) {
    return { kind: "invalid", error: asError(error) };
  }
  if (text === null) return { kind: "none" };
  try {
    const scene = parseSceneOfKind(JSON.parse(text), "path", "autosaved scene");
    return { kind: "restored", scene, view: readView(storage.getItem(VIEW_STORAGE_KEY)) };
  } catch (error) {
    return { kind: "invalid", error: asError(error) };
  }
}

function readView(text: string | null): ViewTransform | undefined {
  if (text === null) return undefined;
  try {
    const value: unknown = JSON.parse(text);
    if (typeof value !== "object" || value === null) return undefined;
    const { scale, offsetX, offsetY } = value as Record<string, unknown>;
    if (typeof scale !== "number" || !(scale > 0) || !Number.isFinite(scale)) return undefined;
    if (typeof offsetX !== "number" || !Number.isFinite(offsetX)) return undefined;
    if (typeof offsetY !== "number" || !Number.isFinite(offsetY)) return undefined;
    return { scale, offsetX, offsetY };
  } catch {
    return undefined; // an unreadable view is simply refitted
  }
}

/**
 * Writes the scene to localStorage after every change, debounced, and at once when the page
 * is hidden or unloaded (so a reload never loses the last edit).
 */
export class Autosave {
  private timer: number | undefined;
  private pending: Snapshot | undefined;

  constructor(
    store: SceneStore,
    private readonly storage: Storage,
    private readonly onError: (error: Error) => void,
    private readonly delayMs = 250,
  ) {
    store.changed.on((snapshot) => this.schedule(snapshot));
    const flush = () => this.flush();
    window.addEventListener("pagehide", flush);
    window.addEventListener("beforeunload", flush);
    document.addEventListener("visibilitychange", () => {
      if (document.visibilityState === "hidden") flush();
    });
  }

  private schedule(snapshot: Snapshot): void {
    this.pending = snapshot;
    if (this.timer !== undefined) return;
    this.timer = window.setTimeout(() => this.flush(), this.delayMs);
  }

  flush(): void {
    if (this.timer !== undefined) window.clearTimeout(this.timer);
    this.timer = undefined;
    const snapshot = this.pending;
    this.pending = undefined;
    if (!snapshot) return;
    try {
      this.storage.setItem(SCENE_STORAGE_KEY, JSON.stringify(snapshot.scene));
      this.storage.setItem(VIEW_STORAGE_KEY, JSON.stringify(snapshot.view));
    } catch (error) {
      this.onError(new Error(`Autosave failed: ${asError(error).message}`));
    }
  }

  /** Whether the latest change has not been written yet. */
  get dirty(): boolean {
    return this.pending !== undefined;
  }
}

function asError(error: unknown): Error {
  return error instanceof Error ? error : new Error(String(error));
}
