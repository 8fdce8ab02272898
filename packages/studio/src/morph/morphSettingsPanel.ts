import type { MorphMethodName, MorphScene } from "@animlab/core";
import { el, uniqueId } from "../ui/dom.js";
import { CheckboxField, SelectField, SliderField } from "../ui/fields.js";
import { hiddenFileInput } from "../ui/fileInput.js";
import type { MorphActions } from "./morphActions.js";
import { hintLetter, withDisplay, withMorph } from "./morphEdits.js";

export const MORPH_METHODS: readonly { value: MorphMethodName; label: string }[] = [
  { value: "linear", label: "Linear (points on chords)" },
  { value: "vector", label: "Vector (edge lengths and angles)" },
  { value: "intrinsic", label: "Intrinsic (closed by least squares)" },
  { value: "feature-spline", label: "Feature points + spline" },
];

export type CompareMethod = MorphMethodName | "none";

/**
 * The Morph lab's parameters: the keyframe being edited, the method and its options, M, the
 * display toggles and the method to compare with. Each control is one edit (validated by core);
 * the M slider is one undo step per gesture.
 */
export class MorphSettingsPanel {
  readonly element: HTMLElement;
  private readonly keyframe: HTMLSelectElement;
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
  private readonly importChoice: HTMLSelectElement;
  private readonly importChoiceField: HTMLElement;
  private readonly hintList: HTMLElement;

  constructor(
    private readonly actions: MorphActions,
    onCompare: (method: CompareMethod) => void,
  ) {
    const keyId = uniqueId("morph-keyframe");
    this.keyframe = el("select", { testId: "morph-keyframe", className: "control", attrs: { id: keyId } });
    this.keyframe.addEventListener("change", () => actions.setActiveKey(Number(this.keyframe.value)));
    const svgInput = hiddenFileInput(
      "morph-import-svg-input",
      ".svg,image/svg+xml",
      "SVG file to import",
      (file) => {
        void actions.importSvgShape(file);
      },
    );
    const importButton = el("button", {
      testId: "morph-import-svg",
      text: "Import SVG shape…",
      attrs: {
        type: "button",
        title:
          "Replace the edited keyframe's outline by a path, polygon or basic shape of an SVG file (the largest one), fitted into the keyframe's box; you can also drop an .svg file on the view",
      },
    });
    importButton.addEventListener("click", () => svgInput.click());
    const choiceId = uniqueId("morph-import-choice");
    this.importChoice = el("select", {
      testId: "morph-import-choice",
      className: "control",
      attrs: { id: choiceId },
    });
    this.importChoice.addEventListener("change", () =>
      actions.chooseImportedShape(Number(this.importChoice.value)),
    );
    this.importChoiceField = el("div", { className: "field select-field" }, [
      el("label", { text: "Imported shape", attrs: { for: choiceId } }),
      this.importChoice,
    ]);
    this.placeHint = el("button", {
      testId: "morph-place-hint",
      text: "Place hint",
      attrs: {
        type: "button",
        "aria-pressed": "false",
        title:
          "Correspondence hints (like shape hints): click a point of the edited keyframe, then the point of the next keyframe it must match",
      },
    });
    this.placeHint.addEventListener("click", () => actions.setHintMode(!actions.hintMode));
    this.hintList = el("ul", { className: "morph-hints", testId: "morph-hints" });
    this.method = new SelectField({
      testId: "morph-method",
      label: "Method",
      options: MORPH_METHODS,
      onChange: (method) => this.apply("Method", (s) => withMorph(s, { method })),
    });
    this.inbetweens = new SliderField({
      testId: "morph-inbetweens",
      label: "In-betweens M",
      min: 0,
      max: 30,
      step: 1,
      numberMax: 200,
      onInput: (inbetweens) =>
        actions.edit("In-betweens", (s) => withMorph(s, { inbetweens }), { mergeKey: "morph-inbetweens" }),
      onEnd: () => actions.store.closeGroup(),
    });
    this.anchor = new SelectField({
      testId: "morph-anchor",
      label: "Anchor",
      options: [
        { value: "first", label: "First point" },
        { value: "centroid", label: "Centroid" },
      ],
      onChange: (anchor) => this.apply("Anchor", (s) => withMorph(s, { anchor })),
    });
    this.turn = new SelectField({
      testId: "morph-turn",
      label: "Turn",
      options: [
        { value: "auto", label: "Auto (shortest)" },
        { value: "flip", label: "Flip (the other way round)" },
      ],
      onChange: (turn) => this.apply("Turn", (s) => withMorph(s, { turn })),
    });
    this.correspondence = new SelectField({
      testId: "morph-correspondence",
      label: "Correspondence",
      options: [
        { value: "index", label: "Index (point i ↔ point i)" },
        { value: "auto", label: "Automatic (resampled)" },
      ],
      onChange: (mode) =>
        this.apply("Correspondence", (s) =>
          withMorph(s, { correspondence: { ...s.morph.correspondence, mode } }),
        ),
    });
    this.timing = new SelectField({
      testId: "morph-timing",
      label: "Timing",
      options: [
        { value: "linear", label: "Linear" },
        { value: "smooth", label: "Smooth (C1 through the keys)" },
      ],
      onChange: (timing) => this.apply("Timing", (s) => withMorph(s, { timing })),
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
    this.showPoints = toggle("morph-show-points", "Points", "showPoints");
    this.showCorrespondence = toggle(
      "morph-show-correspondence",
      "Correspondence lines",
      "showCorrespondence",
    );
    this.showVertexPaths = toggle("morph-show-vertex-paths", "Vertex paths", "showVertexPaths");
    this.compare = new SelectField<CompareMethod>({
      testId: "morph-compare",
      label: "Compare with",
      options: [{ value: "none", label: "— none —" }, ...MORPH_METHODS],
      onChange: onCompare,
    });
    this.element = el("section", { className: "panel morph-settings", testId: "morph-settings" }, [
      el("h2", { text: "Morph" }),
      el("div", { className: "field select-field" }, [
        el("label", { text: "Edit keyframe", attrs: { for: keyId } }),
        this.keyframe,
      ]),
      el("div", { className: "field morph-import-field" }, [importButton, svgInput]),
      this.importChoiceField,
      el("p", {
        className: "hint",
        text: "Drag a point of the edited keyframe; click to add a point, Shift+click to insert one into the nearest edge, Delete removes the selected point. With index correspondence a point is added or removed at the same index in every keyframe.",
      }),
      el("p", {
        className: "hint morph-legend",
        testId: "morph-legend",
        text: "Colours: start keyframe pink, middle keyframes violet, end keyframe blue, in-betweens grey.",
      }),
      this.method.element,
      this.inbetweens.element,
      this.anchor.element,
      this.turn.element,
      this.correspondence.element,
      this.timing.element,
      el("h3", { text: "Hints" }),
      el("div", { className: "field morph-hint-field" }, [this.placeHint]),
      this.hintList,
      el("h3", { text: "Show" }),
      this.showPoints.element,
      this.showCorrespondence.element,
      this.showVertexPaths.element,
      this.compare.element,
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
    const labels = scene.keyframes.map(
      (k, i) => `Keyframe ${i + 1} (t = ${k.time}${k.shape.name ? `, ${k.shape.name}` : ""})`,
    );
    const current = [...this.keyframe.options].map((o) => o.textContent);
    if (current.join("\n") !== labels.join("\n")) {
      this.keyframe.replaceChildren(
        ...labels.map((text, i) => el("option", { text, attrs: { value: String(i) } })),
      );
    }
    this.keyframe.value = String(key);
    const { morph, display } = scene;
    this.method.setValue(morph.method);
    this.inbetweens.setValue(morph.inbetweens);
    this.anchor.setValue(typeof morph.anchor === "number" ? "first" : morph.anchor);
    this.turn.setValue(morph.turn);
    this.correspondence.setValue(morph.correspondence.mode);
    this.timing.setValue(morph.timing);
    this.timing.setDisabled(scene.keyframes.length < 3);
    const imported = this.actions.importedShapes;
    this.importChoiceField.hidden = !imported || imported.candidates.length < 2;
    if (imported) {
      const labels = imported.candidates.map((c) => `${c.label} (${c.outline.points.length} points)`);
      const current = [...this.importChoice.options].map((o) => o.textContent);
      if (current.join("\n") !== labels.join("\n"))
        this.importChoice.replaceChildren(
          ...labels.map((text, i) => el("option", { text, attrs: { value: String(i) } })),
        );
      this.importChoice.value = String(imported.index);
    }
    this.placeHint.setAttribute("aria-pressed", String(this.actions.hintMode));
    this.placeHint.textContent = this.actions.hintMode ? "Placing hints (click to stop)" : "Place hint";
    const [a, b] = this.actions.hintKeys;
    const items = morph.correspondence.hints.map(([i, j], h) => `${hintLetter(h)}: ${i} ↔ ${j}`);
    const shown = [...this.hintList.children].map((li) => li.firstChild?.textContent ?? "");
    if (shown.join("\n") !== items.join("\n")) {
      this.hintList.replaceChildren(
        ...items.map((text, h) => {
          const remove = el("button", {
            testId: `morph-hint-remove-${h}`,
            className: "morph-hint-remove",
            text: "×",
            attrs: {
              type: "button",
              "aria-label": `Remove hint ${hintLetter(h)}`,
              title: "Remove this hint",
            },
          });
          remove.addEventListener("click", () => this.actions.removeHint(h));
          return el("li", { testId: `morph-hint-${h}` }, [el("span", { text }), remove]);
        }),
      );
    }
    this.hintList.title = `Point of keyframe ${a + 1} ↔ point of keyframe ${b + 1} (the same pair of indices for every pair of consecutive keyframes)`;
    this.showPoints.setChecked(display.showPoints);
    this.showCorrespondence.setChecked(display.showCorrespondence);
    this.showVertexPaths.setChecked(display.showVertexPaths);
  }
}
