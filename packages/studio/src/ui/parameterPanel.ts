import { type CurveSpec, MAX_GRAIN, type PathDisplay, sampleCount, segmentCountFor } from "@animlab/core";
import type { StudioActions } from "../app/actions.js";
import { CURVE_TYPES, type CurveType, convertCurve } from "../state/curveConversion.js";
import type { EditableScene } from "../state/editableScene.js";
import {
  withCompareTensions,
  withCurve,
  withDisplay,
  withPath,
  withPointMoved,
  withTitle,
} from "../state/sceneEdits.js";
import type { GridPreference } from "../view2d/gridPreference.js";
import { el } from "./dom.js";
import {
  CheckboxField,
  NumberField,
  SegmentedControl,
  SelectField,
  SliderField,
  TextField,
} from "./fields.js";
import { formatNumber } from "./format.js";
import { panelSection } from "./panelSection.js";

/** The tau values "Compare tensions" overlays (the course's tension sweep). */
export const COMPARE_TAUS: readonly number[] = [0, 0.25, 0.5, 0.75, 1];

type DisplayToggle =
  | "showControlPoints"
  | "showSamples"
  | "showControlPolygon"
  | "showTangents"
  | "showLabels";

const DISPLAY_TOGGLES: readonly { key: DisplayToggle; testId: string; label: string }[] = [
  { key: "showControlPoints", testId: "show-control-points", label: "Control points" },
  { key: "showSamples", testId: "show-samples", label: "Grain points" },
  { key: "showControlPolygon", testId: "show-control-polygon", label: "Control polygon" },
  { key: "showTangents", testId: "show-tangents", label: "Tangents" },
  { key: "showLabels", testId: "show-labels", label: "Labels" },
];

/**
 * The parameter panel of a scene's path: every control edits the scene through the actions
 * (validated by core) live on `input` events; a slider gesture or a typed entry is one undo
 * step. The Path lab and the Motion lab (for a motion's path) each have one.
 */
export class ParameterPanel<S extends EditableScene> {
  readonly element: HTMLElement;
  private readonly title: TextField;
  private readonly curveType: SelectField<CurveType>;
  private readonly tau: SliderField;
  private readonly alpha: SliderField;
  private readonly alphaPresets: SegmentedControl<number>;
  private readonly kb: { tension: SliderField; continuity: SliderField; bias: SliderField };
  private readonly kbKeysNote: HTMLElement;
  private readonly grain: SliderField;
  private readonly grainNote: HTMLElement;
  private readonly closed: CheckboxField;
  private readonly endpoints: SelectField<"duplicate" | "reflect">;
  private readonly toggles: Map<DisplayToggle, CheckboxField>;
  private readonly compare: CheckboxField;
  private readonly groups: Record<CurveType, HTMLElement>;
  private readonly pointSummary: HTMLElement;
  private readonly coordinates: NumberField[];
  private readonly deleteButton: HTMLButtonElement;
  private readonly gridShown: CheckboxField | null = null;
  private readonly gridStep: NumberField | null = null;

  /**
   * `sectionPrefix`: the first part of the sections' ids ("path" gives "path.curve", …), under
   * which their open state is remembered (panelSection). `grid`: the 2D view's grid preference,
   * shown as "Grid" and "Grid step" under Display (a view setting, not part of the scene).
   */
  constructor(
    actions: StudioActions<S>,
    sectionPrefix = "path",
    private readonly grid?: GridPreference,
  ) {
    const section = (name: string, title: string, children: (Node | null)[]) =>
      panelSection({ id: `${sectionPrefix}.${name}`, title, testId: `section-${name}` }, children);
    const end = () => actions.store.closeGroup();
    const edit = (what: string, key: string, make: (scene: S) => S) =>
      actions.edit(what, make, { mergeKey: key });
    const curveEdit = (what: string, key: string, change: (curve: CurveSpec) => CurveSpec) =>
      edit(what, key, (scene) => withCurve(scene, change(scene.path.curve)));

    this.title = new TextField({
      testId: "title",
      label: "Title",
      maxLength: 200,
      onInput: (value) => edit("Title", "title", (scene) => withTitle(scene, value)),
      onEnd: end,
    });

    this.curveType = new SelectField<CurveType>({
      testId: "curve-type",
      label: "Curve type",
      options: CURVE_TYPES.map(({ type, label }) => ({ value: type, label })),
      onChange: (type) => {
        actions.edit("Curve type", (scene) => withCurve(scene, convertCurve(scene.path.curve, type)));
      },
    });

    this.tau = new SliderField({
      testId: "tau",
      label: "Tension τ",
      min: 0,
      max: 1,
      step: 0.01,
      hint: "0: straight segments · 0.5: Catmull-Rom · 1: roundest",
      onInput: (value) =>
        curveEdit(`Tension τ = ${formatNumber(value)}`, "tau", (curve) =>
          curve.type === "cardinal" ? { ...curve, tension: value } : curve,
        ),
      onEnd: end,
    });

    this.alpha = new SliderField({
      testId: "alpha",
      label: "Knot exponent α",
      min: 0,
      max: 1,
      step: 0.01,
      onInput: (value) =>
        curveEdit(`Alpha α = ${formatNumber(value)}`, "alpha", (curve) =>
          curve.type === "catmull-rom" ? { ...curve, alpha: value } : curve,
        ),
      onEnd: end,
    });
    this.alphaPresets = new SegmentedControl({
      label: "Alpha presets",
      options: [
        { value: 0, label: "uniform", testId: "alpha-uniform", ariaLabel: "Alpha 0 (uniform)" },
        {
          value: 0.5,
          label: "centripetal",
          testId: "alpha-centripetal",
          ariaLabel: "Alpha 0.5 (centripetal)",
        },
        { value: 1, label: "chordal", testId: "alpha-chordal", ariaLabel: "Alpha 1 (chordal)" },
      ],
      onSelect: (value) => {
        actions.edit(`Alpha α = ${value}`, (scene) =>
          withCurve(scene, { type: "catmull-rom", alpha: value }),
        );
      },
    });

    const kbField = (key: "tension" | "continuity" | "bias", label: string) =>
      new SliderField({
        testId: `kb-${key}`,
        label,
        min: -1,
        max: 1,
        step: 0.01,
        onInput: (value) =>
          curveEdit(`${label} = ${formatNumber(value)}`, `kb-${key}`, (curve) =>
            curve.type === "kochanek-bartels" ? { ...curve, [key]: value } : curve,
          ),
        onEnd: end,
      });
    this.kb = {
      tension: kbField("tension", "Tension T"),
      continuity: kbField("continuity", "Continuity C"),
      bias: kbField("bias", "Bias B"),
    };
    const clearKeys = el("button", {
      className: "chip",
      text: "Use these T, C, B for every key",
      testId: "kb-clear-keys",
      attrs: { type: "button" },
    });
    clearKeys.addEventListener("click", () => {
      actions.edit("Kochanek-Bartels keys", (scene) => {
        const curve = scene.path.curve;
        if (curve.type !== "kochanek-bartels") return scene;
        const { keys: _dropped, ...rest } = curve;
        return withCurve(scene, rest);
      });
    });
    this.kbKeysNote = el("div", { className: "note" }, [
      el("p", {
        text: "This scene sets T, C, B per control point (curve.keys); the sliders apply once the per-key values are dropped.",
      }),
      clearKeys,
    ]);

    this.groups = {
      cardinal: el("div", { className: "curve-group", testId: "cardinal-params" }, [this.tau.element]),
      "catmull-rom": el("div", { className: "curve-group", testId: "catmull-rom-params" }, [
        this.alpha.element,
        this.alphaPresets.element,
      ]),
      "kochanek-bartels": el("div", { className: "curve-group", testId: "kb-params" }, [
        this.kbKeysNote,
        this.kb.tension.element,
        this.kb.continuity.element,
        this.kb.bias.element,
      ]),
    };

    this.grain = new SliderField({
      testId: "grain",
      label: "Grain (points per segment)",
      min: 1,
      max: 100,
      step: 1,
      numberMax: MAX_GRAIN,
      onInput: (value) => edit(`Grain = ${value}`, "grain", (scene) => withPath(scene, { grain: value })),
      onEnd: end,
    });
    this.grainNote = el("p", { className: "hint", testId: "grain-note" });

    this.closed = new CheckboxField({
      testId: "closed",
      label: "Closed path",
      onChange: (closed) => {
        if (!actions.edit(closed ? "Close path" : "Open path", (scene) => withPath(scene, { closed })))
          this.closed.setChecked(actions.store.scene.path.closed);
      },
    });
    this.endpoints = new SelectField<"duplicate" | "reflect">({
      testId: "endpoints",
      label: "End points (open path)",
      options: [
        { value: "duplicate", label: "duplicate: P(−1) = P0 (course)" },
        { value: "reflect", label: "reflect: P(−1) = 2P0 − P1" },
      ],
      onChange: (endpoints) => {
        actions.edit("End points", (scene) => withPath(scene, { endpoints }));
      },
    });

    this.toggles = new Map(
      DISPLAY_TOGGLES.map(({ key, testId, label }) => [
        key,
        new CheckboxField({
          testId,
          label,
          onChange: (checked) => {
            const change: Partial<PathDisplay> = { [key]: checked };
            actions.edit(label, (scene) => withDisplay(scene, change));
          },
        }),
      ]),
    );
    this.compare = new CheckboxField({
      testId: "compare-tensions",
      label: `Compare tensions (τ = ${COMPARE_TAUS.join(", ")})`,
      onChange: (checked) => {
        actions.edit("Compare tensions", (scene) =>
          withCompareTensions(scene, checked ? [...COMPARE_TAUS] : null),
        );
      },
    });

    if (grid) {
      this.gridShown = new CheckboxField({
        testId: "show-grid",
        label: "Grid and axes (points snap to it)",
        onChange: (checked) => grid.setEnabled(checked),
      });
      this.gridStep = new NumberField({
        testId: "grid-step",
        label: "Grid step",
        step: 1,
        onInput: (value) => grid.setStep(value),
        onEnd: () => {},
      });
    }

    const axisField = (axis: number, name: string) =>
      new NumberField({
        testId: `point-${name}`,
        label: name,
        step: 1,
        onInput: (value) => {
          const index = actions.interaction.selected;
          if (index === null) return true;
          const point = [...actions.store.scene.path.points[index]!];
          point[axis] = value;
          return edit(`P${index}.${name} = ${formatNumber(value)}`, `point-${index}-${name}`, (scene) =>
            withPointMoved(scene, index, point),
          );
        },
        onEnd: end,
      });
    this.coordinates = [axisField(0, "x"), axisField(1, "y"), axisField(2, "z")];
    this.pointSummary = el("p", { className: "hint", testId: "point-summary" });
    this.deleteButton = el("button", {
      className: "button danger",
      text: "Delete point",
      testId: "delete-point",
      attrs: { type: "button", title: "Delete the selected control point (Delete / Backspace)" },
    });
    this.deleteButton.addEventListener("click", () => actions.deleteSelected());

    this.element = el("div", { className: "parameter-panel", testId: "parameters" }, [
      el("h2", { text: "Parameters" }),
      section("curve", "Curve", [
        this.curveType.element,
        this.groups.cardinal,
        this.groups["catmull-rom"],
        this.groups["kochanek-bartels"],
      ]),
      section("sampling", "Sampling", [this.grain.element, this.grainNote]),
      section("path", "Path", [this.closed.element, this.endpoints.element]),
      section("display", "Display", [
        ...[...this.toggles.values()].map((t) => t.element),
        this.compare.element,
        this.gridShown?.element ?? null,
        this.gridStep?.element ?? null,
      ]),
      section("point", "Control point", [
        this.pointSummary,
        el(
          "div",
          { className: "coordinates" },
          this.coordinates.map((field) => field.element),
        ),
        this.deleteButton,
      ]),
      section("scene", "Scene", [this.title.element]),
    ]);
  }

  /** Shows the scene's values (called after every change). */
  update(scene: S, selected: number | null): void {
    const { path, display } = scene;
    const curve = path.curve;
    this.title.setValue(scene.title);
    this.curveType.setValue(curve.type);
    for (const [type, group] of Object.entries(this.groups)) group.hidden = type !== curve.type;
    if (curve.type === "cardinal") this.tau.setValue(curve.tension);
    if (curve.type === "catmull-rom") {
      this.alpha.setValue(curve.alpha);
      this.alphaPresets.setValue([0, 0.5, 1].includes(curve.alpha) ? curve.alpha : null);
    }
    if (curve.type === "kochanek-bartels") {
      this.kb.tension.setValue(curve.tension);
      this.kb.continuity.setValue(curve.continuity);
      this.kb.bias.setValue(curve.bias);
      const perKey = curve.keys !== undefined;
      this.kbKeysNote.hidden = !perKey;
      for (const field of Object.values(this.kb)) field.setDisabled(perKey);
    }
    this.grain.setValue(path.grain);
    const segments = segmentCountFor(path.points.length, path.closed);
    const samples = sampleCount(segments, path.grain, path.closed);
    this.grainNote.textContent = `${segments} segments × ${path.grain} + ${path.closed ? 0 : 1} = ${samples} grain points`;
    this.closed.setChecked(path.closed);
    this.endpoints.setValue(path.endpoints);
    this.endpoints.setDisabled(path.closed);
    for (const [key, field] of this.toggles) field.setChecked(display[key]);
    this.compare.setChecked((display.compareTensions?.length ?? 0) > 0);
    if (this.grid) {
      const { enabled, step } = this.grid.setting;
      this.gridShown?.setChecked(enabled);
      this.gridStep?.setValue(step);
      this.gridStep?.setDisabled(!enabled || path.dimension !== 2);
    }

    const point = selected === null ? undefined : path.points[selected];
    this.coordinates.forEach((field, axis) => {
      field.element.hidden = axis >= path.dimension;
      field.setDisabled(point === undefined);
      field.setValue(point?.[axis] ?? Number.NaN);
    });
    this.deleteButton.disabled = point === undefined;
    this.pointSummary.textContent =
      point === undefined
        ? `${path.points.length} control points. Click one in the view to select it.`
        : `P${selected} selected (of ${path.points.length} control points).`;
  }
}
