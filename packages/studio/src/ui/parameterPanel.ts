import { type CurveSpec, MAX_GRAIN, type PathDisplay, sampleCount, segmentCountFor } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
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
  {
    key: "showControlPoints",
    testId: "show-control-points",
    label: t("path:parameters.toggles.showControlPoints"),
  },
  { key: "showSamples", testId: "show-samples", label: t("path:parameters.toggles.showSamples") },
  {
    key: "showControlPolygon",
    testId: "show-control-polygon",
    label: t("path:parameters.toggles.showControlPolygon"),
  },
  { key: "showTangents", testId: "show-tangents", label: t("path:parameters.toggles.showTangents") },
  { key: "showLabels", testId: "show-labels", label: t("path:parameters.toggles.showLabels") },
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
    actions: PathActions<S>,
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
      label: t("path:parameters.title"),
      maxLength: 200,
      onInput: (value) => edit(t("path:parameters.title"), "title", (scene) => withTitle(scene, value)),
      onEnd: end,
    });

    this.curveType = new SelectField<CurveType>({
      testId: "curve-type",
      label: t("path:parameters.curveType"),
      options: CURVE_TYPES.map(({ type }) => ({
        value: type,
        label: t(`path:parameters.curveTypes.${type}`),
      })),
      onChange: (type) => {
        actions.edit(t("path:parameters.curveType"), (scene) =>
          withCurve(scene, convertCurve(scene.path.curve, type)),
        );
      },
    });

    this.tau = new SliderField({
      testId: "tau",
      label: t("path:parameters.tau"),
      min: 0,
      max: 1,
      step: 0.01,
      hint: t("path:parameters.tauHint"),
      onInput: (value) =>
        curveEdit(t("path:parameters.tauEdit", { value: formatNumber(value) }), "tau", (curve) =>
          curve.type === "cardinal" ? { ...curve, tension: value } : curve,
        ),
      onEnd: end,
    });

    this.alpha = new SliderField({
      testId: "alpha",
      label: t("path:parameters.alpha"),
      min: 0,
      max: 1,
      step: 0.01,
      onInput: (value) =>
        curveEdit(t("path:parameters.alphaEdit", { value: formatNumber(value) }), "alpha", (curve) =>
          curve.type === "catmull-rom" ? { ...curve, alpha: value } : curve,
        ),
      onEnd: end,
    });
    this.alphaPresets = new SegmentedControl({
      label: t("path:parameters.alphaPresets"),
      options: [
        {
          value: 0,
          label: t("path:parameters.alphaUniform"),
          testId: "alpha-uniform",
          ariaLabel: t("path:parameters.alphaUniformLabel"),
        },
        {
          value: 0.5,
          label: t("path:parameters.alphaCentripetal"),
          testId: "alpha-centripetal",
          ariaLabel: t("path:parameters.alphaCentripetalLabel"),
        },
        {
          value: 1,
          label: t("path:parameters.alphaChordal"),
          testId: "alpha-chordal",
          ariaLabel: t("path:parameters.alphaChordalLabel"),
        },
      ],
      onSelect: (value) => {
        actions.edit(t("path:parameters.alphaEdit", { value: formatNumber(value) }), (scene) =>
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
          curveEdit(
            t("path:parameters.kbEdit", { label, value: formatNumber(value) }),
            `kb-${key}`,
            (curve) => (curve.type === "kochanek-bartels" ? { ...curve, [key]: value } : curve),
          ),
        onEnd: end,
      });
    this.kb = {
      tension: kbField("tension", t("path:parameters.kbTension")),
      continuity: kbField("continuity", t("path:parameters.kbContinuity")),
      bias: kbField("bias", t("path:parameters.kbBias")),
    };
    const clearKeys = el("button", {
      className: "chip",
      text: t("path:parameters.kbClearKeys"),
      testId: "kb-clear-keys",
      attrs: { type: "button" },
    });
    clearKeys.addEventListener("click", () => {
      actions.edit(t("path:parameters.kbKeysEdit"), (scene) => {
        const curve = scene.path.curve;
        if (curve.type !== "kochanek-bartels") return scene;
        const { keys: _dropped, ...rest } = curve;
        return withCurve(scene, rest);
      });
    });
    this.kbKeysNote = el("div", { className: "note" }, [
      el("p", {
        text: t("path:parameters.kbKeysNote"),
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
      label: t("path:parameters.grain"),
      min: 1,
      max: 100,
      step: 1,
      numberMax: MAX_GRAIN,
      onInput: (value) =>
        edit(t("path:parameters.grainEdit", { value }), "grain", (scene) =>
          withPath(scene, { grain: value }),
        ),
      onEnd: end,
    });
    this.grainNote = el("p", { className: "hint", testId: "grain-note" });

    this.closed = new CheckboxField({
      testId: "closed",
      label: t("path:parameters.closed"),
      onChange: (closed) => {
        if (
          !actions.edit(closed ? t("path:parameters.closePath") : t("path:parameters.openPath"), (scene) =>
            withPath(scene, { closed }),
          )
        )
          this.closed.setChecked(actions.store.scene.path.closed);
      },
    });
    this.endpoints = new SelectField<"duplicate" | "reflect">({
      testId: "endpoints",
      label: t("path:parameters.endpoints"),
      options: [
        { value: "duplicate", label: t("path:parameters.endpointsDuplicate") },
        { value: "reflect", label: t("path:parameters.endpointsReflect") },
      ],
      onChange: (endpoints) => {
        actions.edit(t("path:parameters.endpointsEdit"), (scene) => withPath(scene, { endpoints }));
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
      label: t("path:parameters.compare", { taus: COMPARE_TAUS.map((tau) => formatNumber(tau)).join(", ") }),
      onChange: (checked) => {
        actions.edit(t("path:parameters.compareEdit"), (scene) =>
          withCompareTensions(scene, checked ? [...COMPARE_TAUS] : null),
        );
      },
    });

    if (grid) {
      this.gridShown = new CheckboxField({
        testId: "show-grid",
        label: t("path:parameters.grid"),
        onChange: (checked) => grid.setEnabled(checked),
      });
      this.gridStep = new NumberField({
        testId: "grid-step",
        label: t("path:parameters.gridStep"),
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
          return edit(
            t("path:parameters.pointEdit", { index, axis: name, value: formatNumber(value) }),
            `point-${index}-${name}`,
            (scene) => withPointMoved(scene, index, point),
          );
        },
        onEnd: end,
      });
    this.coordinates = [axisField(0, "x"), axisField(1, "y"), axisField(2, "z")];
    this.pointSummary = el("p", { className: "hint", testId: "point-summary" });
    this.deleteButton = el("button", {
      className: "button danger",
      text: t("path:parameters.deletePoint"),
      testId: "delete-point",
      attrs: { type: "button", title: t("path:parameters.deletePointTitle") },
    });
    this.deleteButton.addEventListener("click", () => actions.deleteSelected());

    this.element = el("div", { className: "parameter-panel", testId: "parameters" }, [
      el("h2", { text: t("path:parameters.heading") }),
      section("curve", t("path:parameters.sections.curve"), [
        this.curveType.element,
        this.groups.cardinal,
        this.groups["catmull-rom"],
        this.groups["kochanek-bartels"],
      ]),
      section("sampling", t("path:parameters.sections.sampling"), [this.grain.element, this.grainNote]),
      section("path", t("path:parameters.sections.path"), [this.closed.element, this.endpoints.element]),
      section("display", t("path:parameters.sections.display"), [
        ...[...this.toggles.values()].map((t) => t.element),
        this.compare.element,
        this.gridShown?.element ?? null,
        this.gridStep?.element ?? null,
      ]),
      section("point", t("path:parameters.sections.point"), [
        this.pointSummary,
        el(
          "div",
          { className: "coordinates" },
          this.coordinates.map((field) => field.element),
        ),
        this.deleteButton,
      ]),
      section("scene", t("path:parameters.sections.scene"), [this.title.element]),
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
    this.grainNote.textContent = t("path:parameters.grainNote", {
      segments,
      grain: path.grain,
      end: path.closed ? 0 : 1,
      samples,
    });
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
        ? t("path:parameters.pointsNone", { count: path.points.length })
        : t("path:parameters.pointSelected", { index: selected ?? 0, count: path.points.length });
  }
}
