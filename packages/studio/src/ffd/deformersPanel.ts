import { deformerAmountAt, type FfdScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SegmentedControl, SelectField } from "../ui/fields.js";
import { formatFixed, formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import type { DeformerAxis, DeformerType, KeyEase } from "./ffdSceneEdits.js";
import { easeOptions } from "./keyframesPanel.js";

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

/** The unit of a deformer's amount: an angle (twist, bend) or a factor (taper, squash). */
function unitOf(type: DeformerType): string {
  return t(type === "twist" || type === "bend" ? "ffd:deformers.units.angle" : "ffd:deformers.units.factor");
}

const TYPES: readonly DeformerType[] = ["twist", "taper", "squash", "bend"];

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
    const id = `${index}-${key}`;
    this.time = new NumberField({
      testId: `ffd-deformer-key-time-${id}`,
      label: t("ffd:deformers.keyTime"),
      step: 0.05,
      onInput: (time) => actions.setDeformerKey(index, key, { time }),
      onEnd: () => actions.endDeformerEdit(),
    });
    this.amount = new NumberField({
      testId: `ffd-deformer-key-amount-${id}`,
      label: t("ffd:deformers.keyAmount", { unit }),
      step: 0.05,
      onInput: (amount) => actions.setDeformerKey(index, key, { amount }),
      onEnd: () => actions.endDeformerEdit(),
    });
    this.ease = new SelectField<KeyEase>({
      testId: `ffd-deformer-key-ease-${id}`,
      label: t("ffd:keyframes.ease"),
      options: easeOptions(),
      onChange: (ease) => actions.setDeformerKey(index, key, { ease }),
    });
    this.element = el("div", { className: "ffd-key-row ffd-amount-row", testId: `ffd-deformer-key-${id}` }, [
      this.time.element,
      this.amount.element,
      this.ease.element,
      button(
        `ffd-deformer-key-delete-${id}`,
        "×",
        t("ffd:deformers.keyRemoveLabel", { key: key + 1, deformer: index + 1 }),
        () => actions.deleteDeformerKey(index, key),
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
    const unit = unitOf(deformer.type);
    const deformerNumber = { deformer: index + 1 };
    this.type = new SelectField<DeformerType>({
      testId: `ffd-deformer-type-${index}`,
      label: t("ffd:deformers.type"),
      options: TYPES.map((value) => ({ value, label: t(`ffd:deformers.types.${value}`) })),
      onChange: (v) => actions.setDeformerType(index, v),
    });
    this.axis = new SegmentedControl<DeformerAxis>({
      label: t("ffd:deformers.axis"),
      options: (["s", "t", "u"] as const).map((value) => ({
        value,
        label: value.toUpperCase(),
        testId: `ffd-deformer-axis-${index}-${value}`,
        ariaLabel: t("ffd:deformers.axisLabel", { axis: value.toUpperCase() }),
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
          label: t(which === "from" ? "ffd:deformers.from" : "ffd:deformers.to", { unit }),
          step: 0.05,
          onInput: (v) => actions.setDeformerEnd(index, which, v),
          onEnd: () => actions.endDeformerEdit(),
        });
      this.from = end("from");
      this.to = end("to");
      amount.push(
        el("div", { className: "ffd-ends" }, [this.from.element, this.to.element]),
        el("p", { className: "hint", text: t("ffd:deformers.endsHint") }),
      );
    }
    this.element = el("div", { className: "ffd-deformer", testId: `ffd-deformer-${index}` }, [
      el("div", { className: "ffd-deformer-head" }, [
        el("strong", {
          text: t("ffd:deformers.card", {
            number: index + 1,
            type: t(`ffd:deformers.types.${deformer.type}`),
          }),
        }),
        button(`ffd-deformer-up-${index}`, "↑", t("ffd:deformers.upLabel", deformerNumber), () =>
          actions.moveDeformer(index, -1),
        ),
        button(`ffd-deformer-down-${index}`, "↓", t("ffd:deformers.downLabel", deformerNumber), () =>
          actions.moveDeformer(index, 1),
        ),
        button(`ffd-deformer-remove-${index}`, "×", t("ffd:deformers.removeLabel", deformerNumber), () =>
          actions.removeDeformer(index),
        ),
      ]),
      this.type.element,
      el("div", { className: "field" }, [el("label", { text: t("ffd:deformers.axis") }), this.axis.element]),
      ...amount,
      el("div", { className: "button-row" }, [
        button(`ffd-deformer-key-add-${index}`, t("ffd:deformers.keyAdd"), t("ffd:deformers.keyAdd"), () =>
          actions.addDeformerKey(index),
        ),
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
      row.ease.select.title = k === deformer.keys!.length - 1 ? t("ffd:keyframes.lastEase") : "";
      row.element.classList.toggle("ffd-current", Math.abs(key.time - time) < 1e-6);
    });
    this.now.textContent = t("ffd:deformers.now", {
      time: formatFixed(time, 2),
      amount: formatNumber(deformerAmountAt(deformer, duration, time), 3),
      unit: unitOf(deformer.type),
    });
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
  private readonly empty = el("p", { className: "hint", text: t("ffd:deformers.none") });
  private cards: DeformerCard[] = [];
  private signature = "";

  constructor(private readonly actions: DeformerActions) {
    this.element = panelSection(
      { id: "ffd.deformers", title: t("ffd:deformers.title"), testId: "ffd-deformers" },
      [
        el("div", { className: "field" }, [
          el("label", { text: t("ffd:deformers.add") }),
          el(
            "div",
            { className: "button-row" },
            TYPES.map((type) =>
              button(
                `ffd-deformer-add-${type}`,
                t(`ffd:deformers.types.${type}`),
                t("ffd:deformers.addType", { type: t(`ffd:deformers.typeNames.${type}`) }),
                () => actions.addDeformer(type),
              ),
            ),
          ),
        ]),
        this.empty,
        this.list,
      ],
    );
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
