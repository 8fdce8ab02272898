import type { PathDrawing, ViewTransform } from "@animlab/core";
import { t } from "../i18n/index.js";
import type { EditableScene } from "../state/editableScene.js";
import type { InteractionState } from "../state/interaction.js";
import {
  minimumPointCount,
  withPointDeleted,
  withPointInserted,
  withPointMoved,
} from "../state/sceneEdits.js";
import type { SceneStore } from "../state/sceneStore.js";
import type { StatusBar } from "../ui/statusBar.js";
import { DrawnSceneActions } from "./sceneActions.js";

/**
 * The picture of a lab's scene for export: core's drawing in `view`, or fitted when `view` is
 * undefined (a 3D path, drawn in the scene's orthographic view).
 */
export type ScenePicture<S extends EditableScene> = (
  scene: S,
  view: ViewTransform | undefined,
) => PathDrawing;

/**
 * The path-editing actions of the labs whose scenes have a path (Path lab, Motion lab): add,
 * insert, move, delete control points and set the curve's parameters, in one place — toolbar,
 * panels, views and keyboard shortcuts call these. Each edit builds a candidate scene, which the store validates
 * with core; a refusal is shown in the status area and leaves the scene as it was. Every lab
 * whose scenes have a path (Path lab, Motion lab) has one, over its own store; the commands all
 * labs share (edit, load, undo, save, export) are DrawnSceneActions' (app/sceneActions.ts).
 */
export class PathActions<S extends EditableScene> extends DrawnSceneActions<S> {
  protected readonly pointName: string = t("edits.pointName");

  constructor(
    store: SceneStore<S>,
    interaction: InteractionState,
    status: StatusBar,
    private readonly picture: ScenePicture<S>,
  ) {
    super(store, interaction, status);
  }

  appendPoint(point: number[]): void {
    const index = this.store.scene.path.points.length;
    if (this.edit(t("edits.addPoint"), (scene) => withPointInserted(scene, index, point)))
      this.interaction.select(index);
  }

  /** Inserts a point into `segment`, between P(segment) and P(segment + 1). */
  insertPoint(segment: number, point: number[]): void {
    const index = segment + 1;
    if (this.edit(t("edits.insertPoint"), (scene) => withPointInserted(scene, index, point)))
      this.interaction.select(index);
  }

  movePoint(index: number, point: number[], mergeKey?: string): void {
    this.edit(
      t("edits.movePoint", { index }),
      (scene) => withPointMoved(scene, index, point),
      mergeKey ? { mergeKey } : {},
    );
  }

  deletePoint(index: number): void {
    const { path } = this.store.scene;
    const minimum = minimumPointCount(path);
    if (path.points.length <= minimum) {
      const key = path.closed ? "edits.tooFewPointsClosed" : "edits.tooFewPoints";
      this.status.warning(t(key, { index, minimum }));
      return;
    }
    if (this.edit(t("edits.deletePoint", { index }), (scene) => withPointDeleted(scene, index)))
      this.interaction.select(null);
  }

  /**
   * The picture to export: the on-screen drawing without selection or hover highlight. A 3D
   * path is exported in the scene's orthographic view (display.view), fitted to the picture.
   */
  exportDrawing(): PathDrawing {
    const { scene, view } = this.store;
    return this.picture(scene, scene.path.dimension === 2 ? view : undefined);
  }
}
