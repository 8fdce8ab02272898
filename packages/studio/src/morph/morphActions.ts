import type { Drawing, MorphScene } from "@animlab/core";
import { DrawnSceneActions } from "../app/sceneActions.js";
import { t } from "../i18n/index.js";
import { Emitter } from "../state/emitter.js";
import type { InteractionState } from "../state/interaction.js";
import type { SceneStore } from "../state/sceneStore.js";
import { errorMessage, type StatusBar } from "../ui/statusBar.js";
import {
  hintLetter,
  minimumMorphPoints,
  withHintAdded,
  withHintRemoved,
  withKeyPointDeleted,
  withKeyPointInserted,
  withKeyPointMoved,
  withKeyShapeImported,
} from "./morphEdits.js";
import { type Box, boundingBox, type ChosenShape, fitIntoBox, type ShapeCandidate } from "./svgShape.js";
import { svgShapeFromFile } from "./svgShapeImport.js";

type Point = [number, number];

/**
 * Everything the user can do to the Morph lab's scene: the toolbar, panels and the view call
 * these. Each edit is a candidate scene that core validates (the store's parseSceneOfKind); a
 * refusal shows core's message and keeps the scene. The keyframe being edited is lab state (not
 * in the scene, not undoable); the selected point is a point of that keyframe.
 */
export class MorphActions extends DrawnSceneActions<MorphScene> {
  protected readonly pointName = "point";
  private key = 0;
  /** "Place hint" mode, and the point of the first keyframe already clicked. */
  private hint: { pending: number | null } | null = null;
  /** The last SVG file imported: its shapes, which one is in the keyframe, and where it was fitted. */
  private lastImport: {
    fileName: string;
    key: number;
    box: Box;
    candidates: ShapeCandidate[];
    index: number;
  } | null = null;
  /** Fires when the edited keyframe changes. */
  readonly keyChanged = new Emitter<void>();
  /** Fires when a scene is loaded (an example, a file): the lab's drawing tools drop what they had. */
  readonly sceneLoaded = new Emitter<void>();

  constructor(
    store: SceneStore<MorphScene>,
    interaction: InteractionState,
    status: StatusBar,
    /** The onion skin to export (no edit handles). */
    private readonly picture: () => Drawing,
  ) {
    super(store, interaction, status);
  }

  /** The keyframe being edited (clamped to the scene's keyframes). */
  get activeKey(): number {
    return Math.min(this.key, this.store.scene.keyframes.length - 1);
  }

  setActiveKey(key: number): void {
    if (key === this.key) return;
    this.key = key;
    if (this.hint) this.hint.pending = null;
    this.interaction.select(null);
    this.keyChanged.emit();
  }

  get hintMode(): boolean {
    return this.hint !== null;
  }

  /** In hint mode, the point of the hint pair's first keyframe clicked so far. */
  get pendingHint(): number | null {
    return this.hint?.pending ?? null;
  }

  /** The pair of keyframes hints are placed between: the edited one and the next (the last two when the last is edited). */
  get hintKeys(): [number, number] {
    const a = Math.min(this.activeKey, this.store.scene.keyframes.length - 2);
    return [a, a + 1];
  }

  setHintMode(on: boolean): void {
    if (on === this.hintMode) return;
    this.hint = on ? { pending: null } : null;
    this.interaction.select(null);
    if (on) {
      const [a, b] = this.hintKeys;
      this.status.info(t("morph:actions.placeHint", { a: a + 1, b: b + 1 }));
    } else this.status.clear("info");
    this.keyChanged.emit();
  }

  /** A click on point `index` of keyframe `key` in hint mode: the first or the second point of a hint. */
  pickHintPoint(key: number, index: number): void {
    if (!this.hint) return;
    const [a, b] = this.hintKeys;
    const pending = this.hint.pending;
    if (key === a) {
      this.hint.pending = index;
      this.status.info(t("morph:actions.hintFirst", { index, a: a + 1, b: b + 1 }));
      this.keyChanged.emit();
      return;
    }
    if (key !== b || pending === null) {
      this.status.info(t("morph:actions.clickFirst", { a: a + 1 }));
      return;
    }
    this.hint.pending = null;
    const letter = hintLetter(this.store.scene.morph.correspondence.hints.length);
    const what = t("morph:actions.hint", { letter, pending, index, a: a + 1, b: b + 1 });
    if (this.edit(what, (scene) => withHintAdded(scene, [pending, index])))
      this.status.info(t("morph:actions.placed", { what }));
    this.keyChanged.emit();
  }

  /** Escape in hint mode: forgets the first point clicked, or leaves the mode. */
  cancelHint(): void {
    if (!this.hint) return;
    if (this.hint.pending !== null) {
      this.hint.pending = null;
      this.status.info(t("morph:actions.cancelled"));
      this.keyChanged.emit();
    } else this.setHintMode(false);
  }

  removeHint(h: number): void {
    const hint = this.store.scene.morph.correspondence.hints[h];
    if (!hint) return;
    const what = t("morph:actions.removeHint", { letter: hintLetter(h), i: hint[0], j: hint[1] });
    if (this.edit(what, (scene) => withHintRemoved(scene, h)))
      this.status.info(t("morph:actions.done", { what }));
  }

  /** A loaded scene is edited from its first keyframe, with no import or half-placed hint kept. */
  protected override loaded(): void {
    this.key = 0;
    this.lastImport = null;
    if (this.hint) this.hint.pending = null;
    this.sceneLoaded.emit();
    this.keyChanged.emit();
  }

  private get pointCount(): number {
    return this.store.scene.keyframes[this.activeKey]!.shape.points.length;
  }

  private get everyKeyNote(): string {
    return this.store.scene.morph.correspondence.mode === "index" ? t("morph:actions.everyKey") : "";
  }

  movePoint(index: number, point: Point, mergeKey?: string): void {
    const key = this.activeKey;
    this.edit(
      t("morph:actions.movePoint", { index, key }),
      (scene) => withKeyPointMoved(scene, key, index, point),
      mergeKey ? { mergeKey } : {},
    );
  }

  /** Inserts `point` at `index` of the edited keyframe (index = count appends). */
  insertPoint(index: number, point: Point): void {
    const key = this.activeKey;
    const appended = index >= this.pointCount;
    const what = t(appended ? "morph:actions.addPoint" : "morph:actions.insertPoint", {
      index,
      every: this.everyKeyNote,
    });
    if (this.edit(what, (scene) => withKeyPointInserted(scene, key, index, point))) {
      this.interaction.select(index);
      this.status.info(t("morph:actions.done", { what }));
    }
  }

  appendPoint(point: Point): void {
    this.insertPoint(this.pointCount, point);
  }

  deletePoint(index: number): void {
    const scene = this.store.scene;
    const key = this.activeKey;
    const minimum = minimumMorphPoints(scene);
    const counts =
      scene.morph.correspondence.mode === "index"
        ? scene.keyframes.map((k) => k.shape.points.length)
        : [this.pointCount];
    if (Math.min(...counts) <= minimum) {
      const key = scene.closed ? "morph:actions.tooFewClosed" : "morph:actions.tooFewOpen";
      this.status.warning(t(key, { index, minimum }));
      return;
    }
    if (
      this.edit(t("morph:actions.deletePoint", { index, every: this.everyKeyNote }), (s) =>
        withKeyPointDeleted(s, key, index),
      )
    )
      this.interaction.select(null);
  }

  /**
   * Replaces the edited keyframe's outline by the shape of an SVG file (svgShapeImport.ts),
   * fitted into the keyframe's current bounding box with y mirrored (SVG's y points down). One
   * undo step; a refusal names the file and the reason and leaves the scene as it was.
   */
  async importSvgShape(file: File): Promise<boolean> {
    const key = this.activeKey;
    let chosen: ChosenShape;
    try {
      chosen = await svgShapeFromFile(file);
    } catch (error) {
      this.status.error(t("morph:actions.fileError", { name: file.name, message: errorMessage(error) }));
      return false;
    }
    const box = boundingBox(this.store.scene.keyframes[key]!.shape.points);
    const which =
      chosen.of > 1
        ? t("morph:actions.largestOf", { count: chosen.of })
        : chosen.subpaths > 1
          ? t("morph:actions.largestSubpath", { count: chosen.subpaths })
          : "";
    if (!this.applyImported(file.name, key, box, chosen, which)) return false;
    this.lastImport = { fileName: file.name, key, box, candidates: chosen.candidates, index: chosen.index };
    this.keyChanged.emit();
    return true;
  }

  /** The shapes of the last imported file (the user may pick another one of them), or null. */
  get importedShapes(): Readonly<NonNullable<MorphActions["lastImport"]>> | null {
    return this.lastImport;
  }

  /** Imports shape `index` of the last imported file instead, into the same keyframe and box (one more undo step). */
  chooseImportedShape(index: number): void {
    const last = this.lastImport;
    const candidate = last?.candidates[index];
    if (!last || !candidate || index === last.index) return;
    const which = t("morph:actions.shapeOf", { number: index + 1, count: last.candidates.length });
    if (this.applyImported(last.fileName, last.key, last.box, candidate, which)) last.index = index;
    this.keyChanged.emit();
  }

  private applyImported(
    fileName: string,
    key: number,
    box: Box,
    shape: ShapeCandidate,
    which: string,
  ): boolean {
    const scene = this.store.scene;
    const points = fitIntoBox(shape.outline.points, box);
    const notes: string[] = [];
    if (shape.outline.closed && !scene.closed) notes.push(t("morph:actions.closedOpened"));
    if (!shape.outline.closed && scene.closed) notes.push(t("morph:actions.openClosed"));
    const name = `${fileName} ${shape.label}`.slice(0, 100);
    const ok = this.edit(t("morph:actions.importEdit", { label: shape.label, file: fileName }), (s) => {
      const result = withKeyShapeImported(s, key, points, shape.outline.corners, name);
      notes.push(...result.notes);
      return result.scene;
    });
    if (!ok) return false;
    this.interaction.select(null);
    this.status.info(
      t("morph:actions.imported", {
        label: shape.label,
        which,
        file: fileName,
        key: key + 1,
        count: points.length,
        notes: notes.length > 0 ? `; ${notes.join("; ")}` : "",
      }),
    );
    return true;
  }

  exportDrawing(): Drawing {
    return this.picture();
  }
}
