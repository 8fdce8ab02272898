import { EASE_NAMES, type EaseName } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SelectField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import {
  type TimingKey,
  withTimingKeyAtDistance,
  withTimingKeyAtPoint,
  withTimingKeyChanged,
} from "./timingKeyEdits.js";
import type { TimingKeysPanel } from "./timingKeysPanel.js";

/** The place menu's value: a control point's index, or "distance". */
type Place = `${number}` | "distance";

/** The ease menu's options, labelled from the motionKeys catalog. */
function easeOptions(): { value: EaseName; label: string }[] {
  return EASE_NAMES.map((ease) => ({ value: ease, label: t(`motionKeys:eases.${ease}`) }));
}

/** One key's row: its time, place (control point or distance), ease and Delete. */
export class TimingKeyRow {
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
