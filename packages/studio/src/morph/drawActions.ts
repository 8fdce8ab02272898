import type { MorphScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { Emitter } from "../state/emitter.js";
import { DEFAULT_FREEHAND_BUDGET, FREEHAND_BUDGET_RANGE, freehandOutline } from "./drawFreehand.js";
import { withFeatureToggled } from "./featureMarks.js";
import type { MorphActions } from "./morphActions.js";
import { minimumMorphPoints } from "./morphEdits.js";
import {
  type KeyframeEdit,
  type KeyframeNote,
  newKeyframeTime,
  newMorphScene,
  retimeRange,
  withKeyframeDeleted,
  withKeyframeDuplicated,
  withKeyframeInserted,
  withKeyframeMoved,
  withKeyframeRetimed,
  withKeyShapeDrawn,
} from "./morphKeyframeEdits.js";

type Point = [number, number];

/**
 * What a press on the Morph view does: edit points (drag, insert), place pen points, draw
 * freehand, or mark feature points.
 */
export type DrawTool = "edit" | "pen" | "freehand" | "features";

/**
 * An outline being drawn that is not in the scene yet: a new scene's keyframes (a morph needs
 * two, so the scene is made when the second is drawn), or a new keyframe at `time`.
 */
export type Draft = { kind: "scene"; shapes: Point[][] } | { kind: "keyframe"; time: number };

/**
 * The Morph lab's drawing: the tool, the pen's placed points, a freehand stroke, and a draft
 * (New scene, New keyframe) whose outline is being drawn; and the keyframe commands (add,
 * duplicate, delete, move in the order, retime) and feature-point marking. A finished outline,
 * each keyframe command and each mark is one edit through MorphActions (one undo step, core
 * validates, autosaved); a mark drag is one undo step (a merge group closed by endRetime). The
 * tool, the pen's points and the draft are lab state, not in the scene.
 */
export class DrawActions {
  private currentTool: DrawTool = "edit";
  /** The tool to go back to when a draft is finished or cancelled. */
  private toolBeforeDraft: DrawTool = "edit";
  private currentDraft: Draft | null = null;
  private penPoints: Point[] = [];
  private strokeSamples: Point[] | null = null;
  private pointBudget = DEFAULT_FREEHAND_BUDGET;
  /** Fires when the tool, the draft, the pen's points or the stroke change. */
  readonly changed = new Emitter<void>();

  /** `timelineTime`: the timeline's time in scene seconds (where a new keyframe goes). */
  constructor(
    readonly morph: MorphActions,
    private readonly timelineTime: () => number,
  ) {
    morph.sceneLoaded.on(() => this.reset());
    // Placing hints is a mode of the Edit tool: turning it on ends any drawing.
    morph.keyChanged.on(() => {
      if (morph.hintMode && (this.currentTool !== "edit" || this.currentDraft)) {
        this.currentDraft = null;
        this.currentTool = "edit";
        this.penPoints = [];
        this.strokeSamples = null;
        this.changed.emit();
      }
    });
  }

  get tool(): DrawTool {
    return this.currentTool;
  }

  get draft(): Readonly<Draft> | null {
    return this.currentDraft;
  }

  /** The pen's placed points (scene units), first to last. */
  get pen(): readonly Point[] {
    return this.penPoints;
  }

  /** The freehand stroke being drawn (scene units), or null. */
  get stroke(): readonly Point[] | null {
    return this.strokeSamples;
  }

  get budget(): number {
    return this.pointBudget;
  }

  private get scene(): MorphScene {
    return this.morph.store.scene;
  }

  private get status() {
    return this.morph.status;
  }

  /** The fewest points an outline of the scene being drawn needs (a new scene is closed). */
  get minimumPoints(): number {
    return this.currentDraft?.kind === "scene" ? 3 : minimumMorphPoints(this.scene);
  }

  /** Whether the outline being drawn is closed (a new scene's always is). */
  get closedOutline(): boolean {
    return this.currentDraft?.kind === "scene" || this.scene.closed;
  }

  /** The freehand point budget, clamped to FREEHAND_BUDGET_RANGE and whole. */
  setBudget(budget: number): boolean {
    if (!Number.isFinite(budget)) return false;
    const clamped = Math.round(
      Math.min(FREEHAND_BUDGET_RANGE.max, Math.max(FREEHAND_BUDGET_RANGE.min, budget)),
    );
    this.pointBudget = clamped;
    this.changed.emit();
    return clamped === budget;
  }

  setTool(tool: DrawTool): void {
    if (tool === this.currentTool) return;
    if (this.currentDraft && (tool === "edit" || tool === "features")) {
      this.currentDraft = null;
      this.status.info(t("morphDraw:status.draftCancelled"));
    }
    this.currentTool = tool;
    this.penPoints = [];
    this.strokeSamples = null;
    if (tool !== "edit") this.morph.setHintMode(false);
    // What the tool does is the drawing bar's hint line; the status line stays for results.
    this.changed.emit();
  }

  /** Starts drawing a draft with the pen (or freehand, if that is the tool). */
  private startDraft(draft: Draft): void {
    if (!this.currentDraft) this.toolBeforeDraft = this.currentTool;
    this.currentDraft = draft;
    if (this.currentTool !== "pen" && this.currentTool !== "freehand") this.currentTool = "pen";
    this.morph.setHintMode(false);
    this.penPoints = [];
    this.strokeSamples = null;
    this.changed.emit();
  }

  private endDraft(): void {
    this.currentDraft = null;
    this.currentTool = this.toolBeforeDraft;
    this.penPoints = [];
    this.strokeSamples = null;
    this.changed.emit();
  }

  /** New: a blank canvas; the first outline drawn is keyframe 1, the second keyframe 2, and then the scene is made. */
  newScene(): void {
    this.startDraft({ kind: "scene", shapes: [] });
    this.status.info(t("morphDraw:status.newScene"));
  }

  /**
   * New scene again, with `shapes` (fewer than two outlines) already drawn: the draft kept across
   * a reload (draftMemory.ts). The next outline drawn is keyframe `shapes.length + 1`.
   */
  resumeSceneDraft(shapes: readonly (readonly Point[])[]): void {
    this.startDraft({ kind: "scene", shapes: shapes.map((shape) => shape.map(([x, y]): Point => [x, y])) });
    this.status.info(t("morphDraw:status.draftResumed", { count: shapes.length, key: shapes.length + 1 }));
  }

  /** New keyframe: a blank one at the timeline's time (newKeyframeTime), drawn with the pen or freehand. */
  newKeyframe(): void {
    if (this.currentDraft?.kind === "scene") {
      this.status.info(t("morphDraw:status.drawKey", { key: this.currentDraft.shapes.length + 1 }));
      return;
    }
    const time = newKeyframeTime(this.scene, this.timelineTime());
    this.startDraft({ kind: "keyframe", time });
    this.status.info(t("morphDraw:status.newKeyframe", { time }));
  }

  /** Escape: drops the pen's points, else the draft. */
  cancel(): boolean {
    if (this.penPoints.length > 0 || this.strokeSamples) {
      this.penPoints = [];
      this.strokeSamples = null;
      this.status.info(t("morphDraw:status.penCancelled"));
      this.changed.emit();
      return true;
    }
    if (this.currentDraft) {
      this.endDraft();
      this.status.info(t("morphDraw:status.draftCancelled"));
      return true;
    }
    return false;
  }

  placePenPoint(point: Point): void {
    this.penPoints.push(point);
    this.changed.emit();
  }

  /** Backspace: the last placed point taken back. */
  removeLastPenPoint(): boolean {
    if (this.penPoints.length === 0) return false;
    this.penPoints.pop();
    this.changed.emit();
    return true;
  }

  /** Enter, or a click on the first point: the pen's outline is finished. */
  closePen(): boolean {
    if (this.penPoints.length === 0) return false;
    const points = this.penPoints;
    if (points.length < this.minimumPoints) {
      this.status.warning(
        t("morphDraw:status.tooFewPen", { count: points.length, minimum: this.minimumPoints }),
      );
      return false;
    }
    this.penPoints = [];
    this.finishOutline(points);
    return true;
  }

  beginStroke(point: Point): void {
    this.strokeSamples = [point];
    this.changed.emit();
  }

  extendStroke(point: Point): void {
    if (!this.strokeSamples) return;
    this.strokeSamples.push(point);
    this.changed.emit();
  }

  /**
   * The freehand stroke ends: simplified to the point budget (freehandOutline, core's
   * simplifyPolyline), points within `tolerance` (scene units) of the simplified line dropped.
   */
  endStroke(tolerance: number): void {
    const samples = this.strokeSamples;
    this.strokeSamples = null;
    if (!samples) return;
    const outline = freehandOutline(samples, {
      budget: this.pointBudget,
      closed: this.closedOutline,
      tolerance,
    });
    if (!outline) {
      this.status.warning(t("morphDraw:status.tooShortStroke", { minimum: this.minimumPoints }));
      this.changed.emit();
      return;
    }
    this.finishOutline(outline, samples.length);
  }

  /** A finished outline goes into the draft, or is the edited keyframe's new outline. */
  private finishOutline(points: Point[], fromSamples?: number): void {
    const drawn = fromSamples
      ? t("morphDraw:status.simplified", {
          count: points.length,
          samples: fromSamples,
          budget: this.pointBudget,
        })
      : t("morphDraw:status.placed", { count: points.length });
    const draft = this.currentDraft;
    if (draft?.kind === "scene") {
      draft.shapes.push(points);
      if (draft.shapes.length < 2) {
        this.status.info(t("morphDraw:status.firstDrawn", { drawn }));
        this.changed.emit();
        return;
      }
      const what = t("morphDraw:edits.newScene");
      const shapes = draft.shapes;
      if (this.morph.edit(what, (scene) => newMorphScene(shapes, t("morphDraw:newTitle"), scene))) {
        this.endDraft();
        this.morph.setActiveKey(1);
        this.status.info(t("morphDraw:status.sceneMade", { drawn }));
      } else {
        draft.shapes.pop();
        this.changed.emit();
      }
      return;
    }
    if (draft?.kind === "keyframe") {
      const time = draft.time;
      const what = t("morphDraw:edits.addKeyframe", { time });
      if (this.keyframeEdit(what, (scene) => withKeyframeInserted(scene, time, { points }), drawn))
        this.endDraft();
      else this.changed.emit();
      return;
    }
    const key = this.morph.activeKey;
    const what = t("morphDraw:edits.redraw", { key: key + 1 });
    this.keyframeEdit(what, (scene) => withKeyShapeDrawn(scene, key, points), drawn);
    this.changed.emit();
  }

  /** One keyframe edit; on success the edited keyframe becomes the edit's and the status says what else changed. */
  private keyframeEdit(what: string, make: (scene: MorphScene) => KeyframeEdit, detail = ""): boolean {
    let result: KeyframeEdit | null = null;
    const ok = this.morph.edit(what, (scene) => {
      result = make(scene);
      return result.scene;
    });
    if (!ok || !result) return false;
    const { key, notes } = result as KeyframeEdit;
    this.morph.setActiveKey(key);
    const parts = [detail, ...notes.map((note: KeyframeNote) => t(`morphDraw:notes.${note}`))].filter(
      Boolean,
    );
    this.status.info(
      t("morphDraw:status.done", { what, details: parts.length > 0 ? `: ${parts.join("; ")}` : "" }),
    );
    return true;
  }

  /** Duplicate: the edited keyframe's outline as a new keyframe at the timeline's time (newKeyframeTime). */
  duplicateKeyframe(): void {
    const key = this.morph.activeKey;
    const time = newKeyframeTime(this.scene, this.timelineTime());
    this.keyframeEdit(t("morphDraw:edits.duplicate", { key: key + 1, time }), (scene) =>
      withKeyframeDuplicated(scene, key, time),
    );
  }

  /** Delete the edited keyframe (a morph keeps at least two). */
  deleteKeyframe(): void {
    const key = this.morph.activeKey;
    if (this.scene.keyframes.length <= 2) {
      this.status.warning(t("morphDraw:status.keepTwo"));
      return;
    }
    this.keyframeEdit(t("morphDraw:edits.delete", { key: key + 1 }), (scene) =>
      withKeyframeDeleted(scene, key),
    );
  }

  /** Move the edited keyframe's outline one place earlier (−1) or later (+1); the times stay. */
  moveKeyframe(by: -1 | 1): void {
    const key = this.morph.activeKey;
    const other = key + by;
    if (other < 0 || other >= this.scene.keyframes.length) return;
    this.keyframeEdit(t("morphDraw:edits.move", { key: key + 1, to: other + 1 }), (scene) =>
      withKeyframeMoved(scene, key, by),
    );
  }

  /** Live while keyframe `key`'s mark is dragged (clamped between its neighbours; one undo step per drag). */
  retimeKeyframe(key: number, time: number): void {
    // A move that leaves the time as it is (clamped, rounded) is no edit: no empty undo step.
    const retimed = withKeyframeRetimed(this.scene, key, time);
    if (retimed === this.scene) return;
    this.morph.edit(t("morphDraw:edits.retime", { key: key + 1 }), () => retimed, {
      mergeKey: `morph-retime-${key}`,
    });
  }

  endRetime(): void {
    this.morph.store.closeGroup();
  }

  /**
   * The edited keyframe's time typed in: refused (false, with the range in the status line)
   * outside the range its neighbours leave; merged into one undo step until the field is left.
   */
  setKeyframeTime(time: number): boolean {
    const key = this.morph.activeKey;
    const { min, max } = retimeRange(this.scene, key);
    if (!(time >= min && time <= max)) {
      this.status.warning(t("morphDraw:status.timeRange", { key: key + 1, time }));
      return false;
    }
    const retimed = withKeyframeRetimed(this.scene, key, time);
    if (retimed === this.scene) return true;
    return this.morph.edit(t("morphDraw:edits.retime", { key: key + 1 }), () => retimed, {
      mergeKey: "morph-key-time",
    });
  }

  /** A click on point `index` of the edited keyframe with the feature tool: marked, or unmarked. */
  toggleFeature(index: number): void {
    const key = this.morph.activeKey;
    const was = this.scene.keyframes[key]!.shape.features?.includes(index) ?? false;
    const what = t(was ? "morphDraw:edits.unmark" : "morphDraw:edits.mark", { index, key: key + 1 });
    if (this.morph.edit(what, (scene) => withFeatureToggled(scene, key, index))) {
      const count = this.scene.keyframes[key]!.shape.features?.length ?? 0;
      this.status.info(t("morphDraw:status.marked", { what, count, key: key + 1 }));
    }
  }

  /** A loaded scene ends any drawing in progress. */
  private reset(): void {
    if (!this.currentDraft && this.penPoints.length === 0 && !this.strokeSamples) return;
    if (this.currentDraft) this.currentTool = this.toolBeforeDraft;
    this.currentDraft = null;
    this.penPoints = [];
    this.strokeSamples = null;
    this.changed.emit();
  }
}
