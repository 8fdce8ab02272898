import type { Scene, ViewTransform } from "@animlab/core";
import { IndexedDbStorage } from "./indexedDbStorage.js";
import type { SceneModel } from "./sceneModel.js";
import type { SceneStore, Snapshot } from "./sceneStore.js";

/**
 * Storage key of a lab's autosaved scene (core's scene format v1, as JSON). The Path lab
 * keeps the key the studio had before it had labs, so earlier autosaves still restore.
 */
export function sceneStorageKey(kind: Scene["kind"]): string {
  return kind === "path" ? "animlab.scene.v1" : `animlab.scene.v1.${kind}`;
}

/** The 2D view transform a lab's scene was being edited in, so a reload looks the same. */
export function viewStorageKey(kind: Scene["kind"]): string {
  return kind === "path" ? "animlab.studio.view.v1" : `animlab.studio.view.v1.${kind}`;
}

export type Restored<S extends Scene> =
  | { kind: "none" }
  | { kind: "restored"; scene: S; view: ViewTransform | undefined }
  | { kind: "invalid"; error: Error };

/** A lab's autosaved scene, if there is one and core accepts it. */
export function restoreAutosave<S extends Scene>(storage: Storage, model: SceneModel<S>): Restored<S> {
  let text: string | null;
  try {
    text = storage.getItem(sceneStorageKey(model.kind));
  } catch (error) {
    return { kind: "invalid", error: asError(error) };
  }
  if (text === null) return { kind: "none" };
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    return {
      kind: "invalid",
      error: new Error(`the autosaved scene is not valid JSON: ${asError(error).message}`),
    };
  }
  try {
    const scene = model.parse(json, "autosaved scene");
    return { kind: "restored", scene, view: readView(storage.getItem(viewStorageKey(model.kind))) };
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
 * Writes a lab's scene to the studio's storage (IndexedDB with a localStorage mirror, see
 * state/indexedDbStorage.ts) after every change, debounced by 250 ms, and at once when the page
 * is hidden or unloaded: a reload loses nothing, a crash at most the last 250 ms.
 */
export class Autosave<S extends Scene> {
  private timer: number | undefined;
  private pending: Snapshot<S> | undefined;
  private readonly sceneKey: string;
  private readonly viewKey: string;

  constructor(
    store: SceneStore<S>,
    private readonly storage: Storage,
    private readonly onError: (error: Error) => void,
    private readonly delayMs = 250,
  ) {
    this.sceneKey = sceneStorageKey(store.model.kind);
    this.viewKey = viewStorageKey(store.model.kind);
    store.changed.on((snapshot) => this.schedule(snapshot));
    if (storage instanceof IndexedDbStorage)
      storage.failed.on((error) => this.onError(new Error(`Autosave failed: ${error.message}`)));
    const flush = () => this.flush();
    window.addEventListener("pagehide", flush);
    window.addEventListener("beforeunload", flush);
    document.addEventListener("visibilitychange", () => {
      if (document.visibilityState === "hidden") flush();
    });
  }

  private schedule(snapshot: Snapshot<S>): void {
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
      this.storage.setItem(this.sceneKey, JSON.stringify(snapshot.scene));
      this.storage.setItem(this.viewKey, JSON.stringify(snapshot.view));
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
