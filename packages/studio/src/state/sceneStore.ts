import type { Scene, ViewTransform } from "@animlab/core";
import { Emitter } from "./emitter.js";
import { type CommitOptions, History } from "./history.js";
import type { SceneModel } from "./sceneModel.js";

/** What undo/redo restores: the scene and the 2D view transform it was edited in. */
export interface Snapshot<S extends Scene> {
  readonly scene: S;
  /** Held fixed while editing (so points stay under the pointer); refitted on load / Fit view. */
  readonly view: ViewTransform;
}

export type ProposeResult<S extends Scene> = { ok: true; scene: S } | { ok: false; error: Error };

export interface ProposeOptions extends CommitOptions {
  /** Fit the view to the new scene (loading a scene) instead of keeping the current one. */
  refit?: boolean;
}

/**
 * A lab's single source of truth: its current scene (core's scene format v1) with undo/redo.
 * Every change is a new scene object that has passed the lab's core validation
 * (`SceneModel.parse`); a candidate that fails is refused and the current scene is kept. Each
 * lab has its own store, so undo and redo never cross from one lab into another.
 */
export class SceneStore<S extends Scene> {
  private readonly history: History<Snapshot<S>>;
  /** Fires after every change of the present snapshot (edit, undo, redo, view). */
  readonly changed = new Emitter<Snapshot<S>>();
  /**
   * Fires when an edit is complete: a change without a merge key (one click, one typed value),
   * the end of a gesture (closeGroup after merged changes: a drag, a scrubbed number), an undo
   * or a redo. Autosave writes at once then, and only debounces the changes inside a gesture.
   */
  readonly settled = new Emitter<Snapshot<S>>();

  constructor(
    initial: Snapshot<S>,
    readonly model: SceneModel<S>,
  ) {
    this.history = new History(initial);
  }

  get snapshot(): Snapshot<S> {
    return this.history.present;
  }

  get scene(): S {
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
  propose(candidate: unknown, options: ProposeOptions = {}): ProposeResult<S> {
    let scene: S;
    try {
      scene = this.model.parse(candidate);
    } catch (error) {
      return { ok: false, error: error instanceof Error ? error : new Error(String(error)) };
    }
    const view = options.refit ? this.model.fittedView(scene) : this.view;
    this.history.commit({ scene, view }, options);
    this.changed.emit(this.snapshot);
    if (options.mergeKey === undefined) this.settled.emit(this.snapshot);
    return { ok: true, scene };
  }

  /** Ends the current merge group: the next commit is a new undo step. */
  closeGroup(): void {
    const open = this.history.groupOpen;
    this.history.closeGroup();
    if (open) this.settled.emit(this.snapshot);
  }

  fitView(): void {
    this.history.replacePresent({ scene: this.scene, view: this.model.fittedView(this.scene) });
    this.changed.emit(this.snapshot);
  }

  /** Shows the scene in `view` (a pinch or pan of the 2D view): a view change, never an undo step. */
  setView(view: ViewTransform): void {
    this.history.replacePresent({ scene: this.scene, view });
    this.changed.emit(this.snapshot);
  }

  undo(): boolean {
    const done = this.history.undo();
    if (done) {
      this.changed.emit(this.snapshot);
      this.settled.emit(this.snapshot);
    }
    return done;
  }

  redo(): boolean {
    const done = this.history.redo();
    if (done) {
      this.changed.emit(this.snapshot);
      this.settled.emit(this.snapshot);
    }
    return done;
  }
}
