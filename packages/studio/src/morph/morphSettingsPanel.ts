import { MAX_MORPH_STEPS, type MorphMethodName, type MorphScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { CheckboxField, SelectField, SliderField } from "../ui/fields.js";
import { hiddenFileInput } from "../ui/fileInput.js";
import { formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import type { MorphActions } from "./morphActions.js";
import { hintLetter, withDisplay, withMorph } from "./morphEdits.js";
import { MorphStylePanel } from "./morphStylePanel.js";

export const MORPH_METHODS: readonly { value: MorphMethodName; label: string }[] = [
  { value: "linear", label: t("morph:methods.linear") },
  { value: "vector", label: t("morph:methods.vector") },
  { value: "intrinsic", label: t("morph:methods.intrinsic") },
  { value: "feature-spline", label: t("morph:methods.feature-spline") },
];

export type CompareMethod = MorphMethodName | "none";

/**
 * The Morph lab's parameters: the keyframe being edited, the method and its options, M, the
 * display toggles and the method to compare with. Each control is one edit (validated by core);
 * the M slider is one undo step per gesture.
 */
export class MorphSettingsPanel {
  readonly element: HTMLElement;
  private readonly keyframe: SelectField<string>;
  private readonly method: SelectField<MorphMethodName>;
  private readonly inbetweens: SliderField;
  private readonly anchor: SelectField<"first" | "centroid">;
  private readonly turn: SelectField<"auto" | "flip">;
  private readonly correspondence: SelectField<"index" | "auto">;
  private readonly timing: SelectField<"linear" | "smooth">;
  private readonly showPoints: CheckboxField;
  private readonly showCorrespondence: CheckboxField;
  private readonly showVertexPaths: CheckboxField;
  readonly compare: SelectField<CompareMethod>;
  private readonly placeHint: HTMLButtonElement;
  private readonly importChoice: SelectField<string>;
  private readonly hintList: HTMLElement;
  /** The edited keyframe's pen and brush. */
  private readonly style: MorphStylePanel;

  constructor(
    private readonly actions: MorphActions,
    onCompare: (method: CompareMethod) => void,
  ) {
    this.keyframe = new SelectField<string>({
      testId: "morph-keyframe",
      label: t("morph:settings.editKeyframe"),
      options: [],
      onChange: (key) => actions.setActiveKey(Number(key)),
    });
    const svgInput = hiddenFileInput(
      "morph-import-svg-input",
      ".svg,image/svg+xml",
      t("morph:settings.svgInput"),
      (file) => {
        void actions.importSvgShape(file);
      },
    );
    const importButton = el("button", {
      testId: "morph-import-svg",
      className: "button small",
      text: t("morph:settings.importSvg"),
      attrs: {
        type: "button",
        title: t("morph:settings.importSvgTitle"),
      },
    });
    importButton.addEventListener("click", () => svgInput.click());
    this.importChoice = new SelectField<string>({
      testId: "morph-import-choice",
      label: t("morph:settings.importedShape"),
      options: [],
      onChange: (index) => actions.chooseImportedShape(Number(index)),
    });
    this.placeHint = el("button", {
      testId: "morph-place-hint",
      className: "button small morph-place-hint",
      text: t("morph:settings.placeHint"),
      attrs: {
        type: "button",
        "aria-pressed": "false",
        title: t("morph:settings.placeHintTitle"),
      },
    });
    this.placeHint.addEventListener("click", () => actions.setHintMode(!actions.hintMode));
    this.hintList = el("ul", { className: "morph-hints", testId: "morph-hints" });
    this.method = new SelectField({
      testId: "morph-method",
      label: t("morph:settings.method"),
      options: MORPH_METHODS,
      onChange: (method) => this.apply(t("morph:settings.method"), (s) => withMorph(s, { method })),
    });
    this.inbetweens = new SliderField({
      testId: "morph-inbetweens",
      label: t("morph:settings.steps"),
      min: 1,
      max: 30,
      step: 1,
      numberMax: MAX_MORPH_STEPS,
      hint: t("morph:settings.stepsHint"),
      onInput: (steps) =>
        actions.edit(t("morph:settings.steps"), (s) => withMorph(s, { steps }), {
          mergeKey: "morph-inbetweens",
        }),
      onEnd: () => actions.store.closeGroup(),
    });
    this.anchor = new SelectField({
      testId: "morph-anchor",
      label: t("morph:settings.anchor"),
      options: [
        { value: "first", label: t("morph:settings.anchorFirst") },
        { value: "centroid", label: t("morph:settings.anchorCentroid") },
      ],
      onChange: (anchor) => this.apply(t("morph:settings.anchor"), (s) => withMorph(s, { anchor })),
    });
    this.turn = new SelectField({
      testId: "morph-turn",
      label: t("morph:settings.turn"),
      options: [
        { value: "auto", label: t("morph:settings.turnAuto") },
        { value: "flip", label: t("morph:settings.turnFlip") },
      ],
      onChange: (turn) => this.apply(t("morph:settings.turn"), (s) => withMorph(s, { turn })),
    });
    this.correspondence = new SelectField({
      testId: "morph-correspondence",
      label: t("morph:settings.correspondence"),
      options: [
        { value: "index", label: t("morph:settings.correspondenceIndex") },
        { value: "auto", label: t("morph:settings.correspondenceAuto") },
      ],
      onChange: (mode) =>
        this.apply(t("morph:settings.correspondence"), (s) =>
          withMorph(s, { correspondence: { ...s.morph.correspondence, mode } }),
        ),
    });
    this.timing = new SelectField({
      testId: "morph-timing",
      label: t("morph:settings.timing"),
      options: [
        { value: "linear", label: t("morph:settings.timingLinear") },
        { value: "smooth", label: t("morph:settings.timingSmooth") },
      ],
      onChange: (timing) => this.apply(t("morph:settings.timing"), (s) => withMorph(s, { timing })),
    });
    const toggle = (
      testId: string,
      label: string,
      field: "showPoints" | "showCorrespondence" | "showVertexPaths",
    ) =>
      new CheckboxField({
        testId,
        label,
        onChange: (checked) => this.apply(label, (s) => withDisplay(s, { [field]: checked })),
      });
    this.showPoints = toggle("morph-show-points", t("morph:settings.showPoints"), "showPoints");
    this.showCorrespondence = toggle(
      "morph-show-correspondence",
      t("morph:settings.showCorrespondence"),
      "showCorrespondence",
    );
    this.showVertexPaths = toggle(
      "morph-show-vertex-paths",
      t("morph:settings.showVertexPaths"),
      "showVertexPaths",
    );
    this.compare = new SelectField<CompareMethod>({
      testId: "morph-compare",
      label: t("morph:settings.compareWith"),
      options: [{ value: "none", label: t("morph:settings.compareNone") }, ...MORPH_METHODS],
      onChange: onCompare,
    });
    this.style = new MorphStylePanel(actions);
    this.element = el("div", { className: "parameter-panel morph-settings", testId: "morph-settings" }, [
      el("h2", { text: t("morph:settings.heading") }),
      panelSection({ id: "morph.keyframes", title: t("morph:settings.sections.keyframes") }, [
        this.keyframe.element,
        el("p", {
          className: "hint",
          text: t("morph:settings.keyframesHint"),
        }),
        el("div", { className: "morph-button-row" }, [importButton, svgInput]),
        this.importChoice.element,
      ]),
      this.style.element,
      panelSection({ id: "morph.method", title: t("morph:settings.sections.method") }, [
        this.method.element,
        this.inbetweens.element,
        this.anchor.element,
        this.turn.element,
        this.timing.element,
      ]),
      panelSection({ id: "morph.correspondence", title: t("morph:settings.sections.correspondence") }, [
        this.correspondence.element,
        el("p", {
          className: "hint",
          text: t("morph:settings.hintsHint"),
        }),
        el("div", { className: "morph-button-row" }, [this.placeHint]),
        this.hintList,
      ]),
      panelSection({ id: "morph.display", title: t("morph:settings.sections.display") }, [
        this.showPoints.element,
        this.showCorrespondence.element,
        this.showVertexPaths.element,
        el("p", {
          className: "hint morph-legend",
          testId: "morph-legend",
          text: t("morph:settings.legend"),
        }),
      ]),
      panelSection({ id: "morph.compare", title: t("morph:settings.sections.compare") }, [
        this.compare.element,
        el("p", {
          className: "hint",
          text: t("morph:settings.compareHint"),
        }),
      ]),
    ]);
  }

  /** One edit; a refused one shows the scene's values again (the control reverts). */
  private apply(what: string, make: (scene: MorphScene) => MorphScene): boolean {
    const ok = this.actions.edit(what, make);
    if (!ok) this.update(this.actions.store.scene);
    return ok;
  }

  update(scene: MorphScene): void {
    const key = this.actions.activeKey;
    this.keyframe.setOptions(
      scene.keyframes.map((k, i) => ({
        value: String(i),
        label: k.shape.name
          ? t("morph:settings.keyframeOptionNamed", {
              number: i + 1,
              time: formatNumber(k.time),
              name: k.shape.name,
            })
          : t("morph:settings.keyframeOption", { number: i + 1, time: formatNumber(k.time) }),
      })),
    );
    this.keyframe.setValue(String(key));
    this.style.update(scene);
    const { morph, display } = scene;
    this.method.setValue(morph.method);
    this.inbetweens.setValue(morph.steps);
    this.anchor.setValue(typeof morph.anchor === "number" ? "first" : morph.anchor);
    this.turn.setValue(morph.turn);
    this.correspondence.setValue(morph.correspondence.mode);
    this.timing.setValue(morph.timing);
    this.timing.setDisabled(scene.keyframes.length < 3);
    const imported = this.actions.importedShapes;
    this.importChoice.element.hidden = !imported || imported.candidates.length < 2;
    if (imported) {
      this.importChoice.setOptions(
        imported.candidates.map((c, i) => ({
          value: String(i),
          label: t("morph:settings.importedOption", { label: c.label, count: c.outline.points.length }),
        })),
      );
      this.importChoice.setValue(String(imported.index));
    }
    this.placeHint.setAttribute("aria-pressed", String(this.actions.hintMode));
    this.placeHint.textContent = this.actions.hintMode
      ? t("morph:settings.placingHints")
      : t("morph:settings.placeHint");
    const [a, b] = this.actions.hintKeys;
    const items = morph.correspondence.hints.map(([i, j], h) => `${hintLetter(h)}: ${i} ↔ ${j}`);
    const shown = [...this.hintList.children].map((li) => li.firstChild?.textContent ?? "");
    if (shown.join("\n") !== items.join("\n")) {
      this.hintList.replaceChildren(
        ...items.map((text, h) => {
          const remove = el("button", {
            testId: `morph-hint-remove-${h}`,
            className: "button small morph-hint-remove",
            text: "×",
            attrs: {
              type: "button",
              "aria-label": t("morph:settings.removeHintLabel", { letter: hintLetter(h) }),
              title: t("morph:settings.removeHintTitle"),
            },
          });
          remove.addEventListener("click", () => this.actions.removeHint(h));
          return el("li", { testId: `morph-hint-${h}` }, [el("span", { text }), remove]);
        }),
      );
    }
    this.hintList.title = t("morph:settings.hintListTitle", { a: a + 1, b: b + 1 });
    this.showPoints.setChecked(display.showPoints);
    this.showCorrespondence.setChecked(display.showCorrespondence);
    this.showVertexPaths.setChecked(display.showVertexPaths);
  }
}
