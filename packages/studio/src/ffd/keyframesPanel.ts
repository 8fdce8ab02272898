import { EASE_NAMES, type FfdScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SegmentedControl, SelectField } from "../ui/fields.js";
import { panelSection } from "../ui/panelSection.js";
import type { KeyEase } from "./ffdSceneEdits.js";

type Timing = FfdScene["animation"]["timing"];

/** What the Keyframes panel asks of the lab (every edit goes through ffdEdits / ffdSceneEdits). */
export interface KeyframeActions {
  /** Add key: a lattice key at the playhead holding the lattice shown there. */
  addKey(): void;
  deleteKey(index: number): void;
  duplicateKey(index: number): void;
  setKeyEase(index: number, ease: KeyEase): void;
  /** A key's time typed (live; one undo step per entry, closed by `endKeyTime`). */
  setKeyTime(index: number, time: number): boolean;
  endKeyTime(): void;
  setTiming(timing: Timing): void;
}

/** The ease menus' entries (the Keyframes and the Deformers panel). */
export function easeOptions(): { value: KeyEase; label: string }[] {
  return EASE_NAMES.map((value) => ({ value, label: t(`ffd:keyframes.eases.${value}`) }));
}

/** One key's row: its time, its ease, duplicate and delete. */
class KeyRow {
  readonly element: HTMLElement;
  readonly time: NumberField;
  readonly ease: SelectField<KeyEase>;

  constructor(index: number, actions: KeyframeActions) {
    this.time = new NumberField({
      testId: `ffd-key-time-${index}`,
      label: t("ffd:keyframes.time"),
      step: 0.05,
      onInput: (v) => actions.setKeyTime(index, v),
      onEnd: () => actions.endKeyTime(),
    });
    this.time.input.min = "0";
    this.ease = new SelectField<KeyEase>({
      testId: `ffd-key-ease-${index}`,
      label: t("ffd:keyframes.ease"),
      options: easeOptions(),
      onChange: (v) => actions.setKeyEase(index, v),
    });
    const copy = el("button", {
      className: "button",
      text: t("ffd:keyframes.copy"),
      testId: `ffd-key-duplicate-${index}`,
      attrs: { type: "button", title: t("ffd:keyframes.copyTitle") },
    });
    copy.addEventListener("click", () => actions.duplicateKey(index));
    const removeLabel = t("ffd:keyframes.removeLabel", { key: index + 1 });
    const remove = el("button", {
      className: "button",
      text: "×",
      testId: `ffd-key-delete-${index}`,
      attrs: { type: "button", "aria-label": removeLabel, title: removeLabel },
    });
    remove.addEventListener("click", () => actions.deleteKey(index));
    this.element = el("div", { className: "ffd-key-row", testId: `ffd-key-${index}` }, [
      this.time.element,
      this.ease.element,
      copy,
      remove,
    ]);
  }
}

/**
 * The FFD lab's Keyframes panel: the keyframes' timing (linear or the C1 spline), Add key, and a
 * row per lattice key (time, ease of the interval it starts, duplicate, delete). The key at the
 * playhead is marked. Built from the shared fields (ui/fields.ts) like the lab's other panels.
 */
export class KeyframesPanel {
  readonly element: HTMLElement;
  private readonly timing: SegmentedControl<Timing>;
  private readonly list = el("div", { className: "ffd-key-list", testId: "ffd-key-list" });
  private readonly empty = el("p", { className: "hint", text: t("ffd:keyframes.none") });
  private rows: KeyRow[] = [];

  constructor(private readonly actions: KeyframeActions) {
    this.timing = new SegmentedControl<Timing>({
      label: t("ffd:keyframes.timing"),
      options: [
        { value: "linear", label: t("ffd:keyframes.timingLinear"), testId: "ffd-timing-linear" },
        { value: "smooth", label: t("ffd:keyframes.timingSmooth"), testId: "ffd-timing-smooth" },
      ],
      onSelect: (v) => actions.setTiming(v),
    });
    const add = el("button", {
      className: "button",
      text: t("ffd:keyframes.add"),
      testId: "ffd-key-add",
      attrs: { type: "button" },
    });
    add.addEventListener("click", () => actions.addKey());
    this.element = panelSection(
      { id: "ffd.keyframes", title: t("ffd:keyframes.title"), testId: "ffd-keyframes" },
      [
        el("div", { className: "field" }, [
          el("label", { text: t("ffd:keyframes.timing") }),
          this.timing.element,
        ]),
        add,
        this.empty,
        this.list,
        el("p", { className: "hint", text: t("ffd:keyframes.hint") }),
      ],
    );
  }

  update(scene: FfdScene, time: number): void {
    const { keyframes, timing } = scene.animation;
    this.timing.setValue(timing);
    if (this.rows.length !== keyframes.length) {
      this.rows = keyframes.map((_, i) => new KeyRow(i, this.actions));
      this.list.replaceChildren(...this.rows.map((r) => r.element));
    }
    this.empty.hidden = keyframes.length > 0;
    keyframes.forEach((key, i) => {
      const row = this.rows[i]!;
      row.time.setValue(key.time);
      row.ease.setValue(key.ease ?? "linear");
      const last = i === keyframes.length - 1;
      row.ease.select.title = last ? t("ffd:keyframes.lastEase") : "";
      row.element.classList.toggle("ffd-current", Math.abs(key.time - time) < 1e-6);
    });
  }
}
