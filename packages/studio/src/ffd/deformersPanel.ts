import { deformerAmountAt, EASE_NAMES, type FfdScene } from "@animlab/core";
import { el } from "../ui/dom.js";
import { NumberField, SegmentedControl, SelectField } from "../ui/fields.js";
import { fieldText } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import type { DeformerAxis, DeformerType, KeyEase } from "./ffdSceneEdits.js";
import { KEYFRAME_STRINGS } from "./keyframesPanel.js";

type Deformer = FfdScene["animation"]["deformers"][number];

/** What the Deformers panel asks of the lab (every edit goes through ffdSceneEdits). */
export interface DeformerActions {
  addDeformer(type: DeformerType): void;
  removeDeformer(index: number): void;
  /** Swap with the one above (-1) or below (+1): the order the deformers apply in. */
  moveDeformer(index: number, step: -1 | 1): void;
  setDeformerType(index: number, type: DeformerType): void;
  setDeformerAxis(index: number, axis: DeformerAxis): void;
  /** `from` or `to` typed (live; one undo step per entry, closed by `endDeformerEdit`). */
  setDeformerEnd(index: number, end: "from" | "to", amount: number): boolean;
  /** Key the amount at the playhead (with the amount shown there). */
  addDeformerKey(index: number): void;
  /** A key's time, amount or ease (time and amount live, closed by `endDeformerEdit`). */
  setDeformerKey(
    index: number,
    key: number,
    change: { time?: number; amount?: number; ease?: KeyEase },
  ): boolean;
  deleteDeformerKey(index: number, key: number): void;
  endDeformerEdit(): void;
}

/** The panel's strings (English for now; one place, to move to a catalog later). */
export const DEFORMER_STRINGS = {
  title: "Deformers",
  add: "Add",
  none: "No deformers. Add a twist, taper, squash or bend of the lattice (Barr 1984); they apply in order.",
  types: { twist: "Twist", taper: "Taper", squash: "Squash", bend: "Bend" } satisfies Record<
    DeformerType,
    string
  >,
  type: "Type",
  axis: "Axis",
  axisLabel: (axis: string) => `Along ${axis.toUpperCase()}`,
  unit: (type: DeformerType) => (type === "twist" || type === "bend" ? "rad" : "factor"),
  from: (unit: string) => `from (${unit})`,
  to: (unit: string) => `to (${unit})`,
  endsHint: "Eased from `from` at 0 to `to` at the end (sine ease), unless keyed.",
  keyAdd: "Key amount at playhead",
  keyTime: "t (s)",
  keyAmount: (unit: string) => `amount (${unit})`,
  now: (amount: number, unit: string, time: number) =>
    `At t = ${time.toFixed(2)} s: ${fieldText(amount)} ${unit}`,
  up: "↑",
  down: "↓",
  remove: "×",
  upLabel: (i: number) => `Move deformer ${i + 1} up (applied earlier)`,
  downLabel: (i: number) => `Move deformer ${i + 1} down (applied later)`,
  removeLabel: (i: number) => `Remove deformer ${i + 1}`,
  keyRemoveLabel: (i: number, k: number) => `Delete key ${k + 1} of deformer ${i + 1}`,
};

const TYPES: readonly DeformerType[] = ["twist", "taper", "squash", "bend"];
const EASE_OPTIONS = EASE_NAMES.map((value) => ({ value, label: KEYFRAME_STRINGS.easeLabels[value] }));

function button(testId: string, text: string, label: string, onClick: () => void): HTMLButtonElement {
  const node = el("button", {
    className: "button",
    text,
    testId,
    attrs: { type: "button", title: label, "aria-label": label },
  });
  node.addEventListener("click", onClick);
  return node;
}

/** The controls of one amount key of deformer `index`. */
class AmountKeyRow {
  readonly element: HTMLElement;
  readonly time: NumberField;
  readonly amount: NumberField;
  readonly ease: SelectField<KeyEase>;

  constructor(index: number, key: number, unit: string, actions: DeformerActions) {
    const s = DEFORMER_STRINGS;
    const id = `${index}-${key}`;
    this.time = new NumberField({
      testId: `ffd-deformer-key-time-${id}`,
      label: s.keyTime,
      step: 0.05,
      onInput: (time) => actions.setDeformerKey(index, key, { time }),
      onEnd: () => actions.endDeformerEdit(),
    });
    this.amount = new NumberField({
      testId: `ffd-deformer-key-amount-${id}`,
      label: s.keyAmount(unit),
      step: 0.05,
      onInput: (amount) => actions.setDeformerKey(index, key, { amount }),
      onEnd: () => actions.endDeformerEdit(),
    });
    this.ease = new SelectField<KeyEase>({
      testId: `ffd-deformer-key-ease-${id}`,
      label: KEYFRAME_STRINGS.ease,
      options: EASE_OPTIONS,
      onChange: (ease) => actions.setDeformerKey(index, key, { ease }),
    });
    this.element = el("div", { className: "ffd-key-row ffd-amount-row", testId: `ffd-deformer-key-${id}` }, [
      this.time.element,
      this.amount.element,
      this.ease.element,
      button(`ffd-deformer-key-delete-${id}`, s.remove, s.keyRemoveLabel(index, key), () =>
        actions.deleteDeformerKey(index, key),
      ),
    ]);
  }
}

/** One deformer's card: type, axis, its amount (from/to or keys) and its place in the order. */
class DeformerCard {
  readonly element: HTMLElement;
  private readonly type: SelectField<DeformerType>;
  private readonly axis: SegmentedControl<DeformerAxis>;
  private readonly from: NumberField | null = null;
  private readonly to: NumberField | null = null;
  private readonly keys: AmountKeyRow[] = [];
  private readonly now = el("p", { className: "hint" });

  constructor(index: number, deformer: Deformer, actions: DeformerActions) {
    const s = DEFORMER_STRINGS;
    const unit = s.unit(deformer.type);
    this.type = new SelectField<DeformerType>({
      testId: `ffd-deformer-type-${index}`,
      label: s.type,
      options: TYPES.map((value) => ({ value, label: s.types[value] })),
      onChange: (v) => actions.setDeformerType(index, v),
    });
    this.axis = new SegmentedControl<DeformerAxis>({
      label: s.axis,
      options: (["s", "t", "u"] as const).map((value) => ({
        value,
        label: value.toUpperCase(),
        testId: `ffd-deformer-axis-${index}-${value}`,
        ariaLabel: s.axisLabel(value),
      })),
      onSelect: (v) => actions.setDeformerAxis(index, v),
    });
    const amount: HTMLElement[] = [];
    if (deformer.keys) {
      this.keys = deformer.keys.map((_, k) => new AmountKeyRow(index, k, unit, actions));
      amount.push(...this.keys.map((row) => row.element));
    } else {
      const end = (which: "from" | "to") =>
        new NumberField({
          testId: `ffd-deformer-${which}-${index}`,
          label: which === "from" ? s.from(unit) : s.to(unit),
          step: 0.05,
          onInput: (v) => actions.setDeformerEnd(index, which, v),
          onEnd: () => actions.endDeformerEdit(),
        });
      this.from = end("from");
      this.to = end("to");
      amount.push(
        el("div", { className: "ffd-ends" }, [this.from.element, this.to.element]),
        el("p", { className: "hint", text: s.endsHint }),
      );
    }
    this.element = el("div", { className: "ffd-deformer", testId: `ffd-deformer-${index}` }, [
      el("div", { className: "ffd-deformer-head" }, [
        el("strong", { text: `${index + 1}. ${s.types[deformer.type]}` }),
        button(`ffd-deformer-up-${index}`, s.up, s.upLabel(index), () => actions.moveDeformer(index, -1)),
        button(`ffd-deformer-down-${index}`, s.down, s.downLabel(index), () =>
          actions.moveDeformer(index, 1),
        ),
        button(`ffd-deformer-remove-${index}`, s.remove, s.removeLabel(index), () =>
          actions.removeDeformer(index),
        ),
      ]),
      this.type.element,
      el("div", { className: "field" }, [el("label", { text: s.axis }), this.axis.element]),
      ...amount,
      el("div", { className: "button-row" }, [
        button(`ffd-deformer-key-add-${index}`, s.keyAdd, s.keyAdd, () => actions.addDeformerKey(index)),
      ]),
      this.now,
    ]);
  }

  update(deformer: Deformer, duration: number, time: number): void {
    this.type.setValue(deformer.type);
    this.axis.setValue(deformer.axis);
    this.from?.setValue(deformer.from);
    if (deformer.to !== undefined) this.to?.setValue(deformer.to);
    deformer.keys?.forEach((key, k) => {
      const row = this.keys[k];
      if (!row) return;
      row.time.setValue(key.time);
      row.amount.setValue(key.amount);
      row.ease.setValue(key.ease ?? "smooth");
      row.ease.select.title = k === deformer.keys!.length - 1 ? KEYFRAME_STRINGS.lastEase : "";
      row.element.classList.toggle("ffd-current", Math.abs(key.time - time) < 1e-6);
    });
    const unit = DEFORMER_STRINGS.unit(deformer.type);
    this.now.textContent = DEFORMER_STRINGS.now(deformerAmountAt(deformer, duration, time), unit, time);
  }
}

/**
 * The FFD lab's Deformers panel: add a twist, taper, squash or bend; per deformer its type,
 * axis (S, T, U), amount (from/to, or keys with a time, amount and ease each), order and removal.
 * Core's schema and deformerAmountAt give the meaning; the panel only edits the scene.
 */
export class DeformersPanel {
  readonly element: HTMLElement;
  private readonly list = el("div", { className: "ffd-deformer-list", testId: "ffd-deformer-list" });
  private readonly empty = el("p", { className: "hint", text: DEFORMER_STRINGS.none });
  private cards: DeformerCard[] = [];
  private signature = "";

  constructor(private readonly actions: DeformerActions) {
    const s = DEFORMER_STRINGS;
    this.element = panelSection({ id: "ffd.deformers", title: s.title, testId: "ffd-deformers" }, [
      el("div", { className: "field" }, [
        el("label", { text: s.add }),
        el(
          "div",
          { className: "button-row" },
          TYPES.map((type) =>
            button(`ffd-deformer-add-${type}`, s.types[type], `${s.add} ${s.types[type]}`, () =>
              actions.addDeformer(type),
            ),
          ),
        ),
      ]),
      this.empty,
      this.list,
    ]);
  }

  update(scene: FfdScene, time: number): void {
    const { deformers, duration } = scene.animation;
    // The cards are rebuilt when their controls change (types, from/to or keys, key counts).
    const signature = deformers.map((d) => `${d.type}:${d.keys ? d.keys.length : "ends"}`).join(",");
    if (signature !== this.signature) {
      this.signature = signature;
      this.cards = deformers.map((d, i) => new DeformerCard(i, d, this.actions));
      this.list.replaceChildren(...this.cards.map((c) => c.element));
    }
    this.empty.hidden = deformers.length > 0;
    deformers.forEach((d, i) => {
      this.cards[i]!.update(d, duration, time);
    });
  }
}
