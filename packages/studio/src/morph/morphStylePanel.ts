import {
  DEFAULT_KEY_STROKE_WIDTH,
  MAX_MORPH_STROKE_WIDTH,
  type MorphScene,
  mixColorsOklab,
} from "@animlab/core";
import { t } from "../i18n/index.js";
import { el, uniqueId } from "../ui/dom.js";
import { CheckboxField, SliderField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import type { MorphActions } from "./morphActions.js";
import "./morphStyle.css";
import { type KeyStylePatch, withKeyStyle } from "./morphStyleEdits.js";

/** The keyframe outline's width when the file sets none. */
const DEFAULT_WIDTH = DEFAULT_KEY_STROKE_WIDTH;
/** The widest pen the slider offers; the number box goes to the schema's widest. */
const SLIDER_MAX_WIDTH = 16;
const NUMBER_MAX_WIDTH = MAX_MORPH_STROKE_WIDTH;

/** A labelled `<input type="color">`: "input" while the picker moves, "change" when it closes. */
class ColorField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;

  constructor(options: {
    testId: string;
    label: string;
    title: string;
    onInput: (color: string) => void;
    onEnd: () => void;
    extra?: HTMLElement;
  }) {
    const id = uniqueId(options.testId);
    this.input = el("input", {
      testId: options.testId,
      className: "morph-style-color",
      attrs: { type: "color", id, title: options.title },
    });
    this.input.addEventListener("input", () => options.onInput(this.input.value));
    this.input.addEventListener("change", () => {
      options.onInput(this.input.value);
      options.onEnd();
    });
    this.element = el("div", { className: "field morph-style-color-field" }, [
      el("label", { text: options.label, attrs: { for: id } }),
      el("div", { className: "morph-style-row" }, [this.input, options.extra ?? null]),
    ]);
  }

  setValue(color: string): void {
    if (this.input.value.toLowerCase() !== color.toLowerCase()) this.input.value = color;
  }
}

/**
 * The Morph lab's pen and brush (the course's 画笔 and 画刷) for the keyframe being edited: its
 * stroke colour (or its role colour), stroke width and fill colour or none. Each gesture is one
 * undo step (a colour picked while the picker moves, a slider dragged: merged until it ends);
 * every edit is a scene core validates, autosaved and written to the file as the keyframe's
 * `stroke`, `strokeWidth` and `fill`. The drawing is core's: in-betweens blend these in OKLab.
 */
export class MorphStylePanel {
  readonly element: HTMLElement;
  private readonly heading: HTMLElement;
  private readonly stroke: ColorField;
  private readonly strokeDefault: HTMLButtonElement;
  private readonly width: SliderField;
  private readonly fillOn: CheckboxField;
  private readonly fill: ColorField;
  private readonly openNote: HTMLElement;

  constructor(private readonly actions: MorphActions) {
    this.strokeDefault = el("button", {
      testId: "morph-style-stroke-default",
      className: "button small",
      text: t("morphStyle:strokeDefault"),
      attrs: { type: "button", title: t("morphStyle:strokeDefaultTitle") },
    });
    this.strokeDefault.addEventListener("click", () => {
      this.edit("strokeDefault", { stroke: undefined });
    });
    this.stroke = new ColorField({
      testId: "morph-style-stroke",
      label: t("morphStyle:stroke"),
      title: t("morphStyle:strokeTitle"),
      onInput: (stroke) => this.edit("stroke", { stroke }, "stroke"),
      onEnd: () => this.actions.store.closeGroup(),
      extra: this.strokeDefault,
    });
    this.width = new SliderField({
      testId: "morph-style-width",
      label: t("morphStyle:width"),
      min: 0,
      max: SLIDER_MAX_WIDTH,
      step: 0.5,
      numberMax: NUMBER_MAX_WIDTH,
      onInput: (strokeWidth) => this.edit("width", { strokeWidth }, "width"),
      onEnd: () => this.actions.store.closeGroup(),
    });
    this.fillOn = new CheckboxField({
      testId: "morph-style-fill-on",
      label: t("morphStyle:fill"),
      onChange: (on) => {
        this.edit(on ? "fillOn" : "fillOff", { fill: on ? this.fill.input.value : "none" });
      },
    });
    this.fill = new ColorField({
      testId: "morph-style-fill",
      label: t("morphStyle:fillColour"),
      title: t("morphStyle:fillColourTitle"),
      onInput: (fill) => this.edit("fillColour", { fill }, "fill"),
      onEnd: () => this.actions.store.closeGroup(),
    });
    this.heading = el("p", { className: "hint morph-style-key", testId: "morph-style-key" });
    this.openNote = el("p", { className: "hint", text: t("morphStyle:openNoFill") });
    this.element = panelSection({ id: "morph.style", title: t("morphStyle:title"), testId: "morph-style" }, [
      this.heading,
      this.stroke.element,
      this.width.element,
      this.fillOn.element,
      this.fill.element,
      this.openNote,
      el("p", { className: "hint", text: t("morphStyle:hint") }),
    ]);
  }

  /**
   * One edit of the edited keyframe's pen or brush, named for the undo list; with `merge`, edits
   * of the same field and keyframe merge into one undo step until the gesture ends (closeGroup).
   */
  private edit(what: keyof typeof EDIT_KEYS, patch: KeyStylePatch, merge?: string): boolean {
    const key = this.actions.activeKey;
    const ok = this.actions.edit(
      t(EDIT_KEYS[what], { number: key + 1 }),
      (scene) => withKeyStyle(scene, key, patch),
      merge ? { mergeKey: `morph-style-${merge}-${key}` } : {},
    );
    if (!ok) this.update(this.actions.store.scene);
    return ok;
  }

  /** Shows the edited keyframe's pen and brush (its role colour and 2.5 px where it sets none). */
  update(scene: MorphScene): void {
    const key = this.actions.activeKey;
    const frame = scene.keyframes[key]!;
    const last = scene.keyframes.length - 1;
    const { display } = scene;
    const role = key === 0 ? display.startColor : key === last ? display.endColor : display.middleColor;
    this.heading.textContent = t("morphStyle:forKeyframe", {
      number: key + 1,
      time: formatNumber(frame.time),
    });
    this.stroke.setValue(frame.stroke ?? role);
    this.strokeDefault.disabled = frame.stroke === undefined;
    this.width.setValue(frame.strokeWidth ?? DEFAULT_WIDTH);
    const filled = frame.fill !== undefined && frame.fill !== "none";
    this.fillOn.setChecked(filled);
    // No fill yet: offer a light tint of the keyframe's pen (70 % of the way to white in OKLab).
    this.fill.setValue(filled ? frame.fill! : mixColorsOklab(frame.stroke ?? role, "#ffffff", 0.7));
    this.fill.input.disabled = !filled || !scene.closed;
    this.fillOn.input.disabled = !scene.closed;
    this.openNote.hidden = scene.closed;
  }
}

/** The undo-list names of the panel's edits (morphStyle catalog). */
const EDIT_KEYS = {
  stroke: "morphStyle:edits.stroke",
  strokeDefault: "morphStyle:edits.strokeDefault",
  width: "morphStyle:edits.width",
  fillOn: "morphStyle:edits.fillOn",
  fillOff: "morphStyle:edits.fillOff",
  fillColour: "morphStyle:edits.fillColour",
} as const;
