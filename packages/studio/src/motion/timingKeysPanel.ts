import {
  controlPointLength,
  EASE_NAMES,
  type EaseName,
  type MotionScene,
  type SceneMotion,
} from "@animlab/core";
import type { StudioActions } from "../app/actions.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SelectField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import {
  nearestControlPoint,
  roundTime,
  type TimingKey,
  timingKeysOf,
  withTimingKeyAdded,
  withTimingKeyAtDistance,
  withTimingKeyAtPoint,
  withTimingKeyChanged,
  withTimingKeyDeleted,
} from "./timingKeyEdits.js";

/** The place menu's value: a control point's index, or "distance". */
type Place = `${number}` | "distance";

/** The ease menu's options, labelled from the motionKeys catalog. */
function easeOptions(): { value: EaseName; label: string }[] {
  return EASE_NAMES.map((ease) => ({ value: ease, label: t(`motionKeys:eases.${ease}`) }));
}

/** One key's row: its time, place (control point or distance), ease and Delete. */
class TimingKeyRow {
  readonly element: HTMLElement;
  private readonly heading: HTMLElement;
  private readonly time: NumberField;
  private readonly place: SelectField<Place>;
  private readonly distance: NumberField;
  private readonly ease: SelectField<EaseName>;
  private readonly remove: HTMLButtonElement;

  constructor(
    panel: TimingKeysPanel,
    readonly index: number,
  ) {
    const i = index;
    this.heading = el("span", { className: "timing-key-title", text: t("motionKeys:key", { index: i }) });
    this.time = new NumberField({
      testId: `timing-key-time-${i}`,
      label: t("motionKeys:time"),
      step: 0.1,
      onInput: (value) =>
        panel.edit(
          t("motionKeys:timeEdit", { index: i, value: formatNumber(value, 3) }),
          (scene) => withTimingKeyChanged(scene, i, { time: value }),
          `timing-key-${i}-time`,
        ),
      onEnd: () => panel.endGesture(),
    });
    this.place = new SelectField<Place>({
      testId: `timing-key-place-${i}`,
      label: t("motionKeys:place"),
      options: [],
      onChange: (place) => {
        if (place === "distance") {
          const distance = panel.distanceOf(i);
          panel.edit(t("motionKeys:distanceEdit", { index: i, value: formatNumber(distance, 3) }), (scene) =>
            withTimingKeyAtDistance(scene, i, distance),
          );
        } else {
          const point = Number(place);
          panel.edit(t("motionKeys:pointEdit", { index: i, point }), (scene) =>
            withTimingKeyAtPoint(scene, i, point),
          );
        }
      },
    });
    this.distance = new NumberField({
      testId: `timing-key-distance-${i}`,
      label: t("motionKeys:distanceValue"),
      step: 0.01,
      onInput: (value) =>
        panel.edit(
          t("motionKeys:distanceEdit", { index: i, value: formatNumber(value, 3) }),
          (scene) => withTimingKeyAtDistance(scene, i, value),
          `timing-key-${i}-distance`,
        ),
      onEnd: () => panel.endGesture(),
    });
    this.ease = new SelectField<EaseName>({
      testId: `timing-key-ease-${i}`,
      label: t("motionKeys:ease"),
      options: easeOptions(),
      onChange: (ease) =>
        panel.edit(t("motionKeys:easeEdit", { index: i, ease: t(`motionKeys:eases.${ease}`) }), (scene) =>
          withTimingKeyChanged(scene, i, { ease }),
        ),
    });
    this.remove = el("button", {
      className: "button danger small",
      text: t("motionKeys:delete"),
      testId: `timing-key-delete-${i}`,
      attrs: { type: "button", title: t("motionKeys:deleteTitle", { index: i }) },
    });
    this.remove.addEventListener("click", () => panel.deleteKey(i));
    this.element = el("li", { className: "timing-key", testId: `timing-key-${i}` }, [
      el("div", { className: "timing-key-head" }, [this.heading, this.remove]),
      el("div", { className: "timing-key-fields" }, [
        this.time.element,
        this.place.element,
        this.distance.element,
        this.ease.element,
      ]),
    ]);
  }

  update(key: TimingKey, pointCount: number, fraction: boolean, isLast: boolean, here: boolean): void {
    this.time.setValue(key.time);
    this.place.setOptions([
      ...Array.from({ length: pointCount }, (_, p) => ({
        value: `${p}` as Place,
        label: t("motionKeys:point", { index: p }),
      })),
      { value: "distance", label: t("motionKeys:distance") },
    ]);
    this.place.setValue(key.point !== undefined ? (`${key.point}` as Place) : "distance");
    this.distance.element.hidden = key.distance === undefined;
    this.distance.element.querySelector("label")!.textContent = fraction
      ? t("motionKeys:distanceFraction")
      : t("motionKeys:distanceValue");
    if (key.distance !== undefined) this.distance.setValue(key.distance);
    this.ease.setValue(key.ease ?? "linear");
    this.ease.select.title = isLast ? t("motionKeys:lastEase") : "";
    this.element.classList.toggle("last", isLast);
    this.element.classList.toggle("here", here);
    this.element.dataset.time = String(key.time);
    this.element.dataset.point = key.point === undefined ? "" : String(key.point);
    this.heading.title = here ? t("motionKeys:current") : "";
  }
}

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
  private scene: MotionScene | null = null;
  private built: SceneMotion | null = null;
  private time = 0;

  constructor(
    private readonly actions: StudioActions<MotionScene>,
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
    if (this.rows.length !== keys.length) {
      this.rows = keys.map((_, i) => new TimingKeyRow(this, i));
      this.list.replaceChildren(...this.rows.map((row) => row.element));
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
