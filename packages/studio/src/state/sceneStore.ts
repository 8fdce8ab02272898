import { type PathScene, parseSceneOfKind, pathSceneDrawing, type ViewTransform } from "@animlab/core";
import { Emitter } from "./emitter.js";
import { type CommitOptions, History } from "./history.js";

/** What undo/redo restores: the scene and the 2D view transform it was edited in. */
export interface Snapshot {
  readonly scene: PathScene;
  /** Held fixed while editing (so points stay under the pointer); refitted on load / Fit view. */
  readonly view: ViewTransform;
}

export type ProposeResult = { ok: true; scene: PathScene } | { ok: false; error: Error };

export interface ProposeOptions extends CommitOptions {
  /** Fit the view to the new scene (loading a scene) instead of keeping the current one. */
  refit?: boolean;
}

/** The view that fits the whole scene into its picture (core's fit, legend space included). */
export function fittedView(scene: PathScene): ViewTransform {
  return pathSceneDrawing(scene).view;
}

/**
 * The studio's single source of truth: the current scene (core's scene format v1) with
 * undo/redo. Every change is a new scene object that has passed core's `parseScene`; a
 * candidate that fails validation is refused and the current scene is kept.
 */
export class SceneStore {
  private readonly history: History<Snapshot>;
  /** Fires after every change of the present snapshot (edit, undo, redo, view). */
  readonly changed = new Emitter<Snapshot>();

  constructor(initial: Snapshot) {
    this.history = new History(initial);
  }

  get snapshot(): Snapshot {
    return this.history.present;
  }

  get scene(): PathScene {
    return this.history.present.scene;
  }

  get view(): ViewTransform {
    return this.history.present.view;
  }

  get canUndo(): boolean {
    return this.history.canUndo;
  }

  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** Validates `candidate` with core and, if valid, makes it the current scene. */
  propose(candidate: unknown, options: ProposeOptions = {}): ProposeResult {
    let scene: PathScene;
    try {
      scene = parseSceneOfKind(candidate, "path");
    } catch (error) {
      return { ok: false, error: error instanceof Error ? error : new Error(String(error)) };
    }
    const view = options.refit ? fittedView(scene) : this.view;
    this.history.commit({ scene, view }, options);
    this.changed.emit(this.snapshot);
    return { ok: true, scene };
  }

  /** Ends the current merge group: the next commit is a new undo step. */
  closeGroup(): void {
    this.history.closeGroup();
  }

  fitView(): void {
    this.history.replacePresent({ scene: this.scene, view: fittedView(this.scene) });
    this.changed.emit(this.snapshot);
  }

  undo(): boolean {
    const done = this.history.undo();
    if (done) this.changed.emit(this.snapshot);
    return done;
  }

  redo(): boolean {
    const done = this.history.redo();
    if (done) this.changed.emit(this.snapshot);
    return done;
  }
}
