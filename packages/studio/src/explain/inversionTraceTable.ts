import { type InversionStepKind, type MotionSample, type SceneMotion, traceInversion } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed, formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";

const KIND = (kind: InversionStepKind): string => t(`explain:inversion.kinds.${kind}`);

const METHOD = (mode: "newton" | "bisection" | "table"): string => t(`explain:inversion.methods.${mode}`);

/**
 * The current frame's inversion u = A⁻¹(s), step by step (core's traceInversion, which repeats
 * the parameterization's own solver): iterate k, u_k and A(u_k) − s, and the final residual
 * against the tolerance.
 */
export class InversionTraceTable {
  readonly element: HTMLElement;
  private readonly method: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private readonly final: HTMLElement;
  private readonly table: HTMLTableElement;

  constructor() {
    this.method = el("p", { className: "hint", testId: "motion-trace-method" });
    this.body = el("tbody");
    this.final = el("p", { className: "point", testId: "motion-trace-final" });
    this.table = el("table", { className: "inversion-trace", testId: "motion-trace" }, [
      el("thead", {}, [
        el("tr", {}, [
          el("th", { text: "k", attrs: { scope: "col" } }),
          el("th", { text: t("explain:inversion.step"), attrs: { scope: "col" } }),
          el("th", { text: "u_k", attrs: { scope: "col" } }),
          el("th", { text: "A(u_k) − s", attrs: { scope: "col" } }),
        ]),
      ]),
      this.body,
    ]);
    this.element = panelSection(
      {
        id: "motion.explain.inversion",
        title: t("explain:inversion.section"),
        testId: "motion-inversion",
      },
      [this.method, this.table, this.final],
    );
  }

  update(built: SceneMotion, sample: MotionSample): void {
    const mode = built.motion.inversion;
    const trace = traceInversion(built.arc, sample.s, mode);
    this.method.textContent = t("explain:inversion.method", {
      method: METHOD(mode),
      segment: trace.segment,
      s: formatNumber(trace.s, 4),
    });
    this.body.replaceChildren(
      ...trace.steps.map((step, k) => {
        const row = el("tr", {}, [
          el("td", { text: String(k) }),
          el("td", { text: KIND(step.kind), className: "step-kind" }),
          el("td", { text: formatFixed(step.u, 9) }),
          el("td", { text: step.residual.toExponential(2).replace(/-/g, "−") }),
        ]);
        row.dataset.kind = step.kind;
        row.dataset.u = String(step.u);
        row.dataset.residual = String(step.residual);
        return row;
      }),
    );
    this.table.hidden = trace.steps.length === 0;
    const ok = Math.abs(trace.finalResidual) <= trace.tolerance;
    this.final.textContent =
      trace.steps.length === 0
        ? t("explain:inversion.atEnd", { u: formatNumber(trace.u, 12) })
        : t("explain:inversion.final", {
            count: trace.steps.length,
            u: formatFixed(trace.u, 9),
            residual: Math.abs(trace.finalResidual).toExponential(2),
            relation: ok ? "≤" : ">",
            tolerance: trace.tolerance.toExponential(2),
          });
    this.final.dataset.u = String(trace.u);
    this.final.dataset.segment = String(trace.segment);
    this.final.dataset.residual = String(trace.finalResidual);
    this.final.dataset.tolerance = String(trace.tolerance);
    this.final.dataset.steps = String(trace.steps.length);
  }
}
