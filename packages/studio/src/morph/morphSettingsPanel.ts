import { MAX_MORPH_STEPS, type MorphMethodName, type MorphScene } from "@animlab/core";
import { el } from "../ui/dom.js";
import { CheckboxField, SelectField, SliderField } from "../ui/fields.js";
import { hiddenFileInput } from "../ui/fileInput.js";
import { panelSection } from "../ui/panelSection.js";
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

  constructor(
    private readonly actions: MorphActions,
    onCompare: (method: CompareMethod) => void,
  ) {
    this.keyframe = new SelectField<string>({
      testId: "morph-keyframe",
      label: "Edit keyframe",
      options: [],
      onChange: (key) => actions.setActiveKey(Number(key)),
    });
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
      className: "button small",
      text: "Import SVG shape…",
      attrs: {
        type: "button",
        title:
          "Replace the edited keyframe's outline by a path, polygon or basic shape of an SVG file (the largest one), fitted into the keyframe's box; you can also drop an .svg file on the view",
      },
    });
    importButton.addEventListener("click", () => svgInput.click());
    this.importChoice = new SelectField<string>({
      testId: "morph-import-choice",
      label: "Imported shape",
      options: [],
      onChange: (index) => actions.chooseImportedShape(Number(index)),
    });
    this.placeHint = el("button", {
      testId: "morph-place-hint",
      className: "button small morph-place-hint",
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
      label: "Steps M",
      min: 1,
      max: 30,
      step: 1,
      numberMax: MAX_MORPH_STEPS,
      hint: "The course's M: in-betweens at t = j/M, j = 1 … M − 1 (M − 1 shapes between two keyframes, the onion skin)",
      onInput: (steps) =>
        actions.edit("Steps M", (s) => withMorph(s, { steps }), { mergeKey: "morph-inbetweens" }),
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
      label: "Timing (three or more keyframes)",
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
    this.element = el("div", { className: "parameter-panel morph-settings", testId: "morph-settings" }, [
      el("h2", { text: "Parameters" }),
      panelSection({ id: "morph.keyframes", title: "Keyframes" }, [
        this.keyframe.element,
        el("p", {
          className: "hint",
          text: "Drag a point to move it. Click near the outline to insert a point into that edge (away from an open outline: add one at its end); Shift+click inserts into the nearest edge; Delete removes the selected point. With index correspondence every keyframe gets or loses the point at the same index.",
        }),
        el("div", { className: "morph-button-row" }, [importButton, svgInput]),
        this.importChoice.element,
      ]),
      panelSection({ id: "morph.method", title: "Method" }, [
        this.method.element,
        this.inbetweens.element,
        this.anchor.element,
        this.turn.element,
        this.timing.element,
      ]),
      panelSection({ id: "morph.correspondence", title: "Correspondence" }, [
        this.correspondence.element,
        el("p", {
          className: "hint",
          text: "Hints pin a point of one keyframe to a point of the next (like shape hints).",
        }),
        el("div", { className: "morph-button-row" }, [this.placeHint]),
        this.hintList,
      ]),
      panelSection({ id: "morph.display", title: "Show" }, [
        this.showPoints.element,
        this.showCorrespondence.element,
        this.showVertexPaths.element,
        el("p", {
          className: "hint morph-legend",
          testId: "morph-legend",
          text: "Colours: start keyframe pink, middle keyframes violet, end keyframe blue, in-betweens grey.",
        }),
      ]),
      panelSection({ id: "morph.compare", title: "Compare" }, [
        this.compare.element,
        el("p", {
          className: "hint",
          text: "A second pane draws the same keyframes with another method; the Explain panel gives both methods' quality figures side by side.",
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
        label: `Keyframe ${i + 1} (t = ${k.time}${k.shape.name ? `, ${k.shape.name}` : ""})`,
      })),
    );
    this.keyframe.setValue(String(key));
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
          label: `${c.label} (${c.outline.points.length} points)`,
        })),
      );
      this.importChoice.setValue(String(imported.index));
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
            className: "button small morph-hint-remove",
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
