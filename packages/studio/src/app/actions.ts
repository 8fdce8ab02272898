import { drawingToSvg, type PathDrawing, type ViewTransform } from "@animlab/core";
import { downloadBlob } from "../io/download.js";
import { fileStem } from "../io/fileName.js";
import { svgToPng } from "../io/rasterize.js";
import type { EditableScene } from "../state/editableScene.js";
import type { InteractionState } from "../state/interaction.js";
import {
  minimumPointCount,
  withPointDeleted,
  withPointInserted,
  withPointMoved,
} from "../state/sceneEdits.js";
import type { ProposeOptions, SceneStore } from "../state/sceneStore.js";
import { errorMessage, type StatusBar } from "../ui/statusBar.js";

/**
 * The picture of a lab's scene for export: core's drawing in `view`, or fitted when `view` is
 * undefined (a 3D path, drawn in the scene's orthographic view).
 */
export type ScenePicture<S extends EditableScene> = (
  scene: S,
  view: ViewTransform | undefined,
) => PathDrawing;

/**
 * Everything the user can do to a lab's scene, in one place: toolbar, panels, views and
 * keyboard shortcuts call these. Each edit builds a candidate scene, which the store validates
 * with core; a refusal is shown in the status area and leaves the scene as it was. Every lab
 * whose scenes have a path (Path lab, Motion lab) has one, over its own store.
 */
export class StudioActions<S extends EditableScene> {
  constructor(
    readonly store: SceneStore<S>,
    readonly interaction: InteractionState,
    readonly status: StatusBar,
    private readonly picture: ScenePicture<S>,
  ) {}

  /** Applies an edit; on refusal shows "`what`: <core's message>" and returns false. */
  edit(what: string, make: (scene: S) => S, options: ProposeOptions = {}): boolean {
    let candidate: S;
    try {
      candidate = make(this.store.scene);
    } catch (error) {
      this.status.error(`${what}: ${errorMessage(error)}`);
      return false;
    }
    const result = this.store.propose(candidate, options);
    if (!result.ok) {
      this.status.error(`${what} refused: ${result.error.message}`);
      return false;
    }
    this.status.clear("error");
    return true;
  }

  /**
   * Replaces the scene (an example, an opened file): one undo step, view refitted. Opening a
   * file is the studio's (app/studioCommands.ts), which picks the lab by the scene's kind.
   */
  load(scene: S, from: string): boolean {
    const result = this.store.propose(scene, { refit: true });
    if (!result.ok) {
      this.status.error(`${from}: ${result.error.message}`);
      return false;
    }
    this.interaction.select(null);
    this.interaction.setHover(null);
    this.status.info(`Loaded ${from}`);
    return true;
  }

  appendPoint(point: number[]): void {
    const index = this.store.scene.path.points.length;
    if (this.edit("Add point", (scene) => withPointInserted(scene, index, point)))
      this.interaction.select(index);
  }

  /** Inserts a point into `segment`, between P(segment) and P(segment + 1). */
  insertPoint(segment: number, point: number[]): void {
    const index = segment + 1;
    if (this.edit("Insert point", (scene) => withPointInserted(scene, index, point)))
      this.interaction.select(index);
  }

  movePoint(index: number, point: number[], mergeKey?: string): void {
    this.edit(`Move P${index}`, (scene) => withPointMoved(scene, index, point), mergeKey ? { mergeKey } : {});
  }

  deletePoint(index: number): void {
    const { path } = this.store.scene;
    const minimum = minimumPointCount(path);
    if (path.points.length <= minimum) {
      const kind = path.closed ? "A closed path" : "A path";
      this.status.warning(`Cannot delete P${index}: ${kind} needs at least ${minimum} control points.`);
      return;
    }
    if (this.edit(`Delete P${index}`, (scene) => withPointDeleted(scene, index)))
      this.interaction.select(null);
  }

  deleteSelected(): void {
    const index = this.interaction.selected;
    if (index === null) {
      this.status.info("Select a control point first (click it), then delete it.");
      return;
    }
    this.deletePoint(index);
  }

  undo(): void {
    if (!this.store.undo()) this.status.info("Nothing to undo.");
  }

  redo(): void {
    if (!this.store.redo()) this.status.info("Nothing to redo.");
  }

  fitView(): void {
    this.store.fitView();
  }

  save(): void {
    // A relative "$schema" (as in the repository's examples) would not resolve next to the
    // saved file, so it is left out; the format is identified by "version" and "kind".
    const { $schema: _relativeSchema, ...scene } = this.store.scene;
    const name = `${fileStem(scene.title)}.json`;
    downloadBlob(new Blob([`${JSON.stringify(scene, null, 2)}\n`], { type: "application/json" }), name);
    this.status.info(`Saved ${name}`);
  }

  /**
   * The picture to export: the on-screen drawing without selection or hover highlight. A 3D
   * path is exported in the scene's orthographic view (display.view), fitted to the picture.
   */
  exportDrawing(): PathDrawing {
    const { scene, view } = this.store;
    return this.picture(scene, scene.path.dimension === 2 ? view : undefined);
  }

  exportSvg(): void {
    const { scene } = this.store;
    const svg = drawingToSvg(this.exportDrawing(), scene.title);
    const name = `${fileStem(scene.title)}.svg`;
    downloadBlob(new Blob([svg], { type: "image/svg+xml" }), name);
    this.status.info(`Exported ${name}`);
  }

  async exportPng(): Promise<void> {
    const { scene } = this.store;
    const drawing = this.exportDrawing();
    const name = `${fileStem(scene.title)}.png`;
    try {
      const png = await svgToPng(drawingToSvg(drawing, scene.title), drawing.width, drawing.height);
      downloadBlob(png, name);
      this.status.info(`Exported ${name} (${drawing.width} × ${drawing.height} px)`);
    } catch (error) {
      this.status.error(`PNG export failed: ${errorMessage(error)}`);
    }
  }
}
