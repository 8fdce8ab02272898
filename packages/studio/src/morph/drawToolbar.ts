import type { MorphScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SegmentedControl } from "../ui/fields.js";
import type { DrawActions, DrawTool } from "./drawActions.js";
import { FREEHAND_BUDGET_RANGE } from "./drawFreehand.js";

const TOOLS: readonly DrawTool[] = ["edit", "pen", "freehand", "features"];

function button(testId: string, text: string, title: string, onClick: () => void): HTMLButtonElement {
  const node = el("button", {
    testId,
    className: "button small",
    text,
    attrs: { type: "button", title, "aria-label": title },
  });
  node.addEventListener("click", onClick);
  return node;
}

/**
 * The Morph lab's drawing bar over the timeline: New (a blank canvas), the tools (Edit, Pen,
 * Freehand with its point budget, Feature points), the edited keyframe's commands (new blank
 * keyframe, duplicate, delete, move earlier or later, its time) and a line saying what the tool
 * or the drawing in progress expects next.
 */
export class DrawToolbar {
  readonly element: HTMLElement;
  private readonly tools: SegmentedControl<DrawTool>;
  private readonly budget: NumberField;
  private readonly time: NumberField;
  private readonly keyLabel = el("span", { className: "morph-draw-key", testId: "morph-draw-key" });
  private readonly earlier: HTMLButtonElement;
  private readonly later: HTMLButtonElement;
  private readonly remove: HTMLButtonElement;
  private readonly duplicate: HTMLButtonElement;
  private readonly hint = el("p", { className: "hint morph-draw-hint", testId: "morph-draw-hint" });

  constructor(private readonly draw: DrawActions) {
    this.tools = new SegmentedControl<DrawTool>({
      label: t("morphDraw:bar.tools"),
      options: TOOLS.map((tool) => ({
        value: tool,
        label: t(`morphDraw:tools.${tool}`),
        testId: `morph-tool-${tool}`,
        ariaLabel: t(`morphDraw:toolTitles.${tool}`),
      })),
      onSelect: (tool) => draw.setTool(tool),
    });
    this.budget = new NumberField({
      testId: "morph-freehand-budget",
      label: t("morphDraw:bar.budget"),
      step: 1,
      onInput: (value) => draw.setBudget(value),
      onEnd: () => this.budget.setValue(draw.budget),
    });
    this.budget.input.min = String(FREEHAND_BUDGET_RANGE.min);
    this.budget.input.max = String(FREEHAND_BUDGET_RANGE.max);
    this.budget.element.classList.add("morph-budget-field");
    this.time = new NumberField({
      testId: "morph-key-time",
      label: t("morphDraw:bar.time"),
      step: 0.1,
      onInput: (value) => draw.setKeyframeTime(value),
      onEnd: () => draw.endRetime(),
    });
    this.time.element.classList.add("morph-key-time-field");
    this.earlier = button("morph-key-earlier", "◀", t("morphDraw:bar.earlierTitle"), () =>
      draw.moveKeyframe(-1),
    );
    this.later = button("morph-key-later", "▶", t("morphDraw:bar.laterTitle"), () => draw.moveKeyframe(1));
    this.remove = button("morph-key-delete", t("morphDraw:bar.delete"), t("morphDraw:bar.deleteTitle"), () =>
      draw.deleteKeyframe(),
    );
    this.duplicate = button(
      "morph-key-duplicate",
      t("morphDraw:bar.duplicate"),
      t("morphDraw:bar.duplicateTitle"),
      () => draw.duplicateKeyframe(),
    );
    this.element = el("div", { className: "morph-draw-bar", testId: "morph-draw-bar" }, [
      el("div", { className: "morph-draw-row" }, [
        button("morph-new", t("morphDraw:bar.new"), t("morphDraw:bar.newTitle"), () => draw.newScene()),
        this.tools.element,
        this.budget.element,
      ]),
      el(
        "div",
        {
          className: "morph-draw-row morph-key-row",
          attrs: { role: "group", "aria-label": t("morphDraw:bar.keyframe") },
        },
        [
          this.keyLabel,
          button("morph-key-new", t("morphDraw:bar.newKey"), t("morphDraw:bar.newKeyTitle"), () =>
            draw.newKeyframe(),
          ),
          this.duplicate,
          this.remove,
          this.earlier,
          this.later,
          this.time.element,
        ],
      ),
      this.hint,
    ]);
  }

  update(scene: MorphScene): void {
    const { draw } = this;
    const key = draw.morph.activeKey;
    const count = scene.keyframes.length;
    this.tools.setValue(draw.tool);
    this.budget.element.hidden = draw.tool !== "freehand";
    this.budget.setValue(draw.budget);
    const draft = draw.draft;
    this.keyLabel.textContent =
      draft?.kind === "scene"
        ? t("morphDraw:bar.draftSceneLabel", { key: draft.shapes.length + 1 })
        : draft?.kind === "keyframe"
          ? t("morphDraw:bar.draftKeyLabel", { time: draft.time })
          : t("morphDraw:bar.keyLabel", { key: key + 1, count });
    this.time.setValue(scene.keyframes[key]!.time);
    const drafting = draft !== null;
    this.time.setDisabled(drafting);
    this.duplicate.disabled = drafting;
    this.earlier.disabled = drafting || key === 0;
    this.later.disabled = drafting || key === count - 1;
    this.remove.disabled = drafting || count <= 2;
    this.hint.textContent = this.hintText();
    this.element.dataset.tool = draw.tool;
    this.element.dataset.draft = draw.draft?.kind ?? "none";
  }

  /** What the tool, or the drawing in progress, expects next. */
  private hintText(): string {
    const { draw } = this;
    const draft = draw.draft;
    const options = { minimum: draw.minimumPoints, budget: draw.budget, key: draw.morph.activeKey + 1 };
    // While a draft is drawn the outline makes a new keyframe; else it replaces the edited one's.
    const how =
      draft && (draw.tool === "pen" || draw.tool === "freehand")
        ? t(draw.tool === "pen" ? "morphDraw:hints.penDraft" : "morphDraw:hints.freehandDraft", options)
        : t(`morphDraw:hints.${draw.tool}`, options);
    if (draft?.kind === "scene")
      return t("morphDraw:hints.drawingScene", { key: draft.shapes.length + 1, how });
    if (draft?.kind === "keyframe") return t("morphDraw:hints.drawingKey", { time: draft.time, how });
    return how;
  }
}
