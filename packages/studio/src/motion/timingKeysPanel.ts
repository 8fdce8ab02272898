import { controlPointLength, type MotionScene, type SceneMotion } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatNumber } from "../ui/format.js";
import { errorMessage } from "../ui/statusBar.js";
import {
  nearestControlPoint,
  roundTime,
  timingKeysOf,
  withTimingKeyAdded,
  withTimingKeyDeleted,
} from "./timingKeyEdits.js";
import type { TimingKeyRow } from "./timingKeyRow.js";

/**
 * The Motion lab's timing keys (issue 15): keys tied to the path, "at time t be at control
 * point i (or at a distance)", each with the ease of the interval it starts. Add puts a key at
 * the current time at the control point nearest to the object; each row edits its key's time,
 * place and ease, or deletes it. Every edit is one undo step (a typed number is one step per
 * field until it is left), validated by core like any edit; a refusal is shown here.
 */
export class TimingKeysPanel {
  readonly element: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly add: HTMLButtonElement;
  private readonly list: HTMLOListElement;
  private readonly error: HTMLElement;
  private rows: TimingKeyRow[] = [];
  /**
   * The rows' module (timingKeyRow.ts), fetched with the first timing key rather than with the
   * lab (a scene without timing keys shows only the hint and Add).
   */
  private rowModule: typeof import("./timingKeyRow.js") | null = null;
  private rowModuleLoading = false;
  private scene: MotionScene | null = null;
  private built: SceneMotion | null = null;
  private time = 0;

  constructor(
    private readonly actions: PathActions<MotionScene>,
    private readonly clockTime: () => number,
  ) {
    this.hint = el("p", { className: "hint", testId: "timing-keys-hint" });
    this.add = el("button", {
      className: "button small",
      testId: "timing-key-add",
      attrs: { type: "button", title: t("motionKeys:addTitle") },
    });
    this.add.addEventListener("click", () => this.addKey());
    this.list = el("ol", { className: "timing-key-list", testId: "timing-key-list" });
    this.error = el("p", {
      className: "note error-note",
      testId: "timing-keys-error",
      attrs: { role: "alert" },
    });
    this.error.hidden = true;
    this.element = el("div", { className: "timing-keys-panel", testId: "timing-keys" }, [
      this.hint,
      this.add,
      this.list,
      this.error,
    ]);
  }

  /** An edit of this panel (one undo step per `mergeKey` run); a refusal is shown under the keys. */
  edit(what: string, make: (scene: MotionScene) => MotionScene, mergeKey?: string): boolean {
    const ok = this.actions.edit(what, make, mergeKey ? { mergeKey } : {});
    this.error.hidden = ok;
    if (!ok) this.error.textContent = this.actions.status.text;
    return ok;
  }

  endGesture(): void {
    this.actions.store.closeGroup();
  }

  /** Key `index`'s place as a distance in the scene's unit (a point's arc length, converted). */
  distanceOf(index: number): number {
    const scene = this.actions.store.scene;
    const key = timingKeysOf(scene)?.[index];
    const built = this.built;
    if (!key || !built) return 0;
    if (key.distance !== undefined) return key.distance;
    const length = controlPointLength(built.arc, key.point ?? 0);
    const L = built.arc.totalLength;
    const value = scene.motion.distance.unit === "absolute" ? length : L > 0 ? length / L : 0;
    return Math.round(value * 1e6) / 1e6;
  }

  deleteKey(index: number): void {
    const keys = timingKeysOf(this.actions.store.scene) ?? [];
    if (keys.length <= 1) {
      this.actions.status.warning(t("motionKeys:lastKey"));
      return;
    }
    this.edit(t("motionKeys:deleteEdit", { index }), (scene) => withTimingKeyDeleted(scene, index));
  }

  /** A key at the current time at the control point nearest to the object. */
  private addKey(): void {
    const built = this.built;
    if (!built) return;
    const scene = this.actions.store.scene;
    const time = roundTime(this.clockTime());
    const position = built.motion.sampleAt(time).position;
    const point = nearestControlPoint(scene.path.points, position);
    this.edit(
      t("motionKeys:addEdit", { time: formatNumber(time, 2), point }),
      (current) => withTimingKeyAdded(current, built, time, point).scene,
    );
  }

  /** Shows the scene's keys (after every change of the scene). */
  update(scene: MotionScene, built: SceneMotion): void {
    const sceneChanged = scene !== this.scene;
    this.scene = scene;
    this.built = built;
    if (sceneChanged) this.error.hidden = true;
    const keys = timingKeysOf(scene) ?? [];
    this.hint.textContent =
      keys.length === 0 ? t("motionKeys:hintNone") : t("motionKeys:hintKeys", { count: keys.length });
    const rows = this.rowModule;
    if (!rows && keys.length > 0) {
      if (!this.rowModuleLoading) {
        this.rowModuleLoading = true;
        import("./timingKeyRow.js")
          .then((module) => {
            this.rowModule = module;
            if (this.scene && this.built) this.update(this.scene, this.built);
          })
          .catch((error) => {
            this.rowModuleLoading = false;
            this.actions.status.error(errorMessage(error));
          });
      }
    } else if (rows && this.rows.length !== keys.length) {
      this.rows = keys.map((_, i) => new rows.TimingKeyRow(this, i));
      this.list.replaceChildren(...this.rows.map((row) => row.element));
    } else if (keys.length === 0 && this.rows.length > 0) {
      this.rows = [];
      this.list.replaceChildren();
    }
    this.list.hidden = keys.length === 0;
    this.render();
  }

  /** Follows the clock: the Add button's time, and the key the object is at now. */
  setTime(time: number): void {
    if (time === this.time && this.add.textContent) return;
    this.time = time;
    this.add.textContent = t("motionKeys:add", { time: formatNumber(roundTime(time), 2) });
    this.render();
  }

  private render(): void {
    const scene = this.scene;
    if (!scene) return;
    const keys = timingKeysOf(scene) ?? [];
    const fraction = scene.motion.distance.unit === "fraction";
    const now = roundTime(this.time);
    keys.forEach((key, i) => {
      this.rows[i]?.update(key, scene.path.points.length, fraction, i === keys.length - 1, key.time === now);
    });
  }
}
