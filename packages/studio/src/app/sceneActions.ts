import { type Drawing, drawingToSvg, type Scene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { downloadBlob } from "../io/download.js";
import { fileStem } from "../io/fileName.js";
import type { LabCommands } from "../labs/lab.js";
import { translatedDrawing } from "../render/coreTexts.js";
import type { InteractionState } from "../state/interaction.js";
import type { ProposeOptions, SceneStore } from "../state/sceneStore.js";
import { errorMessage, type StatusBar } from "../ui/statusBar.js";

/**
 * Applies an edit to `store`'s scene: `make` builds a candidate scene, which the store validates
 * with core. On refusal shows "`what`: <core's message>" in the status area, leaves the scene as
 * it was and returns false. Every lab's edits go through here.
 */
export function editScene<S extends Scene>(
  store: SceneStore<S>,
  status: StatusBar,
  what: string,
  make: (scene: S) => S,
  options: ProposeOptions = {},
): boolean {
  let candidate: S;
  try {
    candidate = make(store.scene);
  } catch (error) {
    status.error(`${what}: ${errorMessage(error)}`);
    return false;
  }
  const result = store.propose(candidate, options);
  if (!result.ok) {
    status.error(t("status.refused", { what, message: result.error.message }));
    return false;
  }
  status.clear("error");
  return true;
}

/**
 * Replaces `store`'s scene by `scene` (an example, an opened file): one undo step, view
 * refitted; then `reset` resets the lab's own state and the status says "Loaded `from`". A
 * refusal shows "`from`: <core's message>", leaves the scene as it was and returns false.
 */
export function loadScene<S extends Scene>(
  store: SceneStore<S>,
  status: StatusBar,
  scene: S,
  from: string,
  reset: () => void,
): boolean {
  const result = store.propose(scene, { refit: true });
  if (!result.ok) {
    status.error(t("status.fromError", { from, message: result.error.message }));
    return false;
  }
  reset();
  status.info(t("status.loaded", { from }));
  return true;
}

/** Downloads `scene` as "<title>.json" (Save). */
export function saveSceneFile(scene: Scene, status: StatusBar): void {
  // A relative "$schema" (as in the repository's examples) would not resolve next to the
  // saved file, so it is left out; the format is identified by "version" and "kind".
  const { $schema: _relativeSchema, ...saved } = scene;
  const name = `${fileStem(saved.title)}.json`;
  downloadBlob(new Blob([`${JSON.stringify(saved, null, 2)}\n`], { type: "application/json" }), name);
  status.info(t("status.saved", { name }));
}

/**
 * The commands every lab shares over its own store (Path, Motion, Morph and FFD): edit, load,
 * undo/redo and save. What differs by lab — the export of its picture, Fit view and Delete —
 * each lab's actions say (the 2D labs' through DrawnSceneActions below; the FFD lab's in
 * ffd/ffdActions.ts).
 */
export abstract class SceneActions<S extends Scene> implements LabCommands {
  constructor(
    readonly store: SceneStore<S>,
    readonly interaction: InteractionState,
    readonly status: StatusBar,
  ) {}

  /** Applies an edit; on refusal shows "`what`: <core's message>" and returns false. */
  edit(what: string, make: (scene: S) => S, options: ProposeOptions = {}): boolean {
    return editScene(this.store, this.status, what, make, options);
  }

  /**
   * Replaces the scene (an example, an opened file): one undo step, view refitted, selection and
   * hover cleared. Opening a file is the studio's (app/studioCommands.ts), which picks the lab by
   * the scene's kind.
   */
  load(scene: S, from: string): boolean {
    return loadScene(this.store, this.status, scene, from, () => {
      this.loaded();
      this.interaction.select(null);
      this.interaction.setHover(null);
    });
  }

  /** A scene was loaded: the lab resets its own state (called before the selection is cleared). */
  protected loaded(): void {}

  undo(): void {
    if (!this.store.undo()) this.status.info(t("status.nothingToUndo"));
  }

  redo(): void {
    if (!this.store.redo()) this.status.info(t("status.nothingToRedo"));
  }

  save(): void {
    saveSceneFile(this.store.scene, this.status);
  }

  abstract exportSvg(): void;
  abstract exportPng(): Promise<void>;
  abstract fitView(): void;
  abstract deleteSelected(): void;
}

/**
 * The actions of a lab drawn in 2D by core (Path, Motion, Morph): SceneActions plus Fit view on
 * the store's view, Delete of the selected point, and SVG/PNG export of the lab's picture
 * (`exportDrawing`).
 */
export abstract class DrawnSceneActions<S extends Scene> extends SceneActions<S> {
  /** The picture to export: the on-screen drawing without selection or hover highlight. */
  abstract exportDrawing(): Drawing;

  abstract deletePoint(index: number): void;

  /** What the lab calls the points the user selects and deletes ("control point", "point"). */
  protected abstract readonly pointName: string;

  deleteSelected(): void {
    const index = this.interaction.selected;
    if (index === null) {
      this.status.info(t("status.selectFirst", { point: this.pointName }));
      return;
    }
    this.deletePoint(index);
  }

  fitView(): void {
    this.store.fitView();
  }

  exportSvg(): void {
    const { scene } = this.store;
    const svg = drawingToSvg(translatedDrawing(this.exportDrawing()), scene.title);
    const name = `${fileStem(scene.title)}.svg`;
    downloadBlob(new Blob([svg], { type: "image/svg+xml" }), name);
    this.status.info(t("status.exported", { name }));
  }

  async exportPng(): Promise<void> {
    const { scene } = this.store;
    const drawing = translatedDrawing(this.exportDrawing());
    const name = `${fileStem(scene.title)}.png`;
    try {
      // The rasterizer is fetched on the first Export PNG, not with the lab (the 150 kB budget).
      const { svgToPng } = await import("../io/rasterize.js");
      const png = await svgToPng(drawingToSvg(drawing, scene.title), drawing.width, drawing.height);
      downloadBlob(png, name);
      this.status.info(t("status.exportedPng", { name, width: drawing.width, height: drawing.height }));
    } catch (error) {
      this.status.error(t("status.pngFailed", { message: errorMessage(error) }));
    }
  }
}
