import { EASE_NAMES, type FfdScene } from "@animlab/core";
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

/** The panel's strings (English for now; one place, to move to a catalog later). */
export const KEYFRAME_STRINGS = {
  title: "Keyframes",
  add: "Add key at playhead",
  none: "No lattice keys: Add key stores the lattice at the playhead (a drag stores one too).",
  timing: "Between keys",
  timingLinear: "Linear",
  timingSmooth: "Smooth (C1 spline)",
  time: "t (s)",
  ease: "Ease to next",
  lastEase: "The last key starts no interval: its ease is used once a key follows it",
  copy: "Copy",
  copyTitle: "Duplicate this key at the playhead (or halfway to the next key)",
  remove: "×",
  removeLabel: (key: number) => `Delete key ${key + 1}`,
  hint: "Each key's ease shapes the interval that starts at it. Drag a key's mark on the timeline to retime it.",
  easeLabels: {
    linear: "linear",
    smooth: "smooth (sine)",
    ease: "ease",
    "ease-in": "ease-in",
    "ease-out": "ease-out",
    "ease-in-out": "ease-in-out",
  } satisfies Record<KeyEase, string>,
};

const EASE_OPTIONS = EASE_NAMES.map((value) => ({ value, label: KEYFRAME_STRINGS.easeLabels[value] }));

/** One key's row: its time, its ease, duplicate and delete. */
class KeyRow {
  readonly element: HTMLElement;
  readonly time: NumberField;
  readonly ease: SelectField<KeyEase>;

  constructor(index: number, actions: KeyframeActions) {
    const s = KEYFRAME_STRINGS;
    this.time = new NumberField({
      testId: `ffd-key-time-${index}`,
      label: s.time,
      step: 0.05,
      onInput: (v) => actions.setKeyTime(index, v),
      onEnd: () => actions.endKeyTime(),
    });
    this.time.input.min = "0";
    this.ease = new SelectField<KeyEase>({
      testId: `ffd-key-ease-${index}`,
      label: s.ease,
      options: EASE_OPTIONS,
      onChange: (v) => actions.setKeyEase(index, v),
    });
    const copy = el("button", {
      className: "button",
      text: s.copy,
      testId: `ffd-key-duplicate-${index}`,
      attrs: { type: "button", title: s.copyTitle },
    });
    copy.addEventListener("click", () => actions.duplicateKey(index));
    const remove = el("button", {
      className: "button",
      text: s.remove,
      testId: `ffd-key-delete-${index}`,
      attrs: { type: "button", "aria-label": s.removeLabel(index), title: s.removeLabel(index) },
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
  private readonly empty = el("p", { className: "hint", text: KEYFRAME_STRINGS.none });
  private rows: KeyRow[] = [];

  constructor(private readonly actions: KeyframeActions) {
    const s = KEYFRAME_STRINGS;
    this.timing = new SegmentedControl<Timing>({
      label: s.timing,
      options: [
        { value: "linear", label: s.timingLinear, testId: "ffd-timing-linear" },
        { value: "smooth", label: s.timingSmooth, testId: "ffd-timing-smooth" },
      ],
      onSelect: (v) => actions.setTiming(v),
    });
    const add = el("button", {
      className: "button",
      text: s.add,
      testId: "ffd-key-add",
      attrs: { type: "button" },
    });
    add.addEventListener("click", () => actions.addKey());
    this.element = panelSection({ id: "ffd.keyframes", title: s.title, testId: "ffd-keyframes" }, [
      el("div", { className: "field" }, [el("label", { text: s.timing }), this.timing.element]),
      add,
      this.empty,
      this.list,
      el("p", { className: "hint", text: s.hint }),
    ]);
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
      row.ease.select.title = last ? KEYFRAME_STRINGS.lastEase : "";
      row.element.classList.toggle("ffd-current", Math.abs(key.time - time) < 1e-6);
    });
  }
}
