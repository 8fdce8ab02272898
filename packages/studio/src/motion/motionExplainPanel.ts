import type { MotionSample, MotionScene, SceneMotion } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { ArcLengthFigure } from "../explain/arcLengthFigure.js";
import { InversionTraceTable } from "../explain/inversionTraceTable.js";
import { currentLanguage, t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { withMotionDisplay } from "./motionEdits.js";
import { lengthRows, motionReadout, naiveRows, type ReadoutRow } from "./motionReadout.js";
import type { PlotReadout } from "./plotReadout.js";
import { presetOf } from "./speedPresets.js";

/** The distance of a profile-driven motion (Parent §3.2). */
const PROFILE_FORMULA = "s(t) = s₀ + D · f(t / T)";
/** The distance of timing keys: key k's place, eased to key k + 1 (core's KeyedLengthTime). */
const KEYS_FORMULA = "s(t) = sₖ + (sₖ₊₁ − sₖ) · eₖ((t − tₖ) / (tₖ₊₁ − tₖ))";

/** A definition list of readout rows, updated in place (each value has test id `motion-<id>`). */
class Readout {
  readonly element: HTMLDListElement;
  private readonly values = new Map<string, HTMLElement>();

  constructor(testId: string) {
    this.element = el("dl", { className: "readout", testId });
  }

  show(rows: readonly ReadoutRow[]): void {
    const ids = rows.map((row) => row.id).join(" ");
    if (this.element.dataset.rows !== ids) {
      this.values.clear();
      this.element.replaceChildren(
        ...rows.flatMap((row) => {
          const value = el("span", { className: "value", testId: `motion-${row.id}` });
          this.values.set(row.id, value);
          return [el("dt", { text: row.label }), el("dd", {}, [value])];
        }),
      );
      this.element.dataset.rows = ids;
    }
    for (const row of rows) {
      const value = this.values.get(row.id);
      if (!value) continue;
      if (value.textContent !== row.text) value.textContent = row.text;
      value.dataset.value = String(row.value);
    }
  }
}

/**
 * The Motion lab's numbers ("Explain"): how the time becomes a point on the path, s(t) from
 * the speed profile, u = A⁻¹(s) by arc-length inversion, Q(u); with the values at the current
 * time, the path length, where naive uniform-u sampling would be instead, the steps of this
 * frame's inversion, and the plot of A(u) with equal-u against equal-s markers.
 */
export class MotionExplainPanel {
  readonly element: HTMLElement;
  private readonly now = new Readout("motion-readout");
  private readonly length = new Readout("motion-length-readout");
  private readonly naive = new Readout("motion-naive-readout");
  private readonly profile: HTMLElement;
  private readonly plot: ArcLengthFigure;
  /** The A(u) plot's element (the lab puts it in its plots area, beside s, v, a). */
  readonly arcLengthPlot: HTMLElement;
  private readonly trace = new InversionTraceTable();
  private readonly formula: HTMLElement;

  /**
   * With `actions`, the A(u) explanation can show both kinds of markers in the view; `readout`
   * is where the A(u) plot writes its hovered values.
   */
  constructor(actions?: PathActions<MotionScene>, readout?: PlotReadout) {
    this.plot = new ArcLengthFigure(
      actions
        ? (show) =>
            actions.edit(show ? t("motion:explain.showMarkers") : t("motion:explain.hideMarkers"), (scene) =>
              withMotionDisplay(scene, { showUniformMarkers: show, showArcLengthMarkers: show }),
            )
        : undefined,
      readout,
    );
    this.arcLengthPlot = this.plot.plot.element;
    this.profile = el("p", { className: "hint", testId: "motion-profile-formula" });
    this.formula = el("span", { text: PROFILE_FORMULA, testId: "motion-distance-formula" });
    this.element = el("div", { className: "explain-panel motion-explain", testId: "motion-explain" }, [
      el("h2", { text: t("motion:explain.heading") }),
      panelSection({ id: "motion.explain.time-to-position", title: t("motion:explain.timeToPosition") }, [
        el("p", { className: "formula" }, [
          this.formula,
          el("span", { text: "u = A⁻¹(s),  A(u) = ∫ |Q′(v)| dv" }),
          el("span", { text: t("motion:explain.position") }),
        ]),
        this.profile,
      ]),
      panelSection({ id: "motion.explain.now", title: t("motion:explain.now") }, [this.now.element]),
      panelSection({ id: "motion.explain.length", title: t("motion:explain.length") }, [this.length.element]),
      this.trace.element,
      this.plot.element,
      panelSection({ id: "motion.explain.naive", title: t("motion:explain.naive") }, [
        el("p", {
          className: "hint",
          text: t("motion:explain.naiveHint"),
        }),
        this.naive.element,
      ]),
    ]);
  }

  update(scene: MotionScene, built: SceneMotion, sample: MotionSample): void {
    const preset = presetOf(scene.motion.profile.type);
    const { profile } = scene.motion;
    this.formula.textContent = profile.type === "path-keys" ? KEYS_FORMULA : PROFILE_FORMULA;
    this.profile.textContent =
      profile.type === "path-keys"
        ? t("motionKeys:explainProfile", {
            count: profile.keys.length,
            L: formatNumber(built.arc.totalLength, 2),
            T: formatNumber(built.motion.duration),
          })
        : t("motion:explain.profile", {
            label: preset.label.toLocaleLowerCase(currentLanguage()),
            formula: preset.formula,
            D: formatNumber(built.motion.toLength - built.motion.fromLength, 2),
            T: formatNumber(built.motion.duration),
          });
    this.now.show(motionReadout(scene, built, sample));
    this.length.show(lengthRows(built));
    this.naive.show(naiveRows(built, sample.time / built.motion.duration));
    this.trace.update(built, sample);
    this.plot.update(scene, built, sample);
  }
}
