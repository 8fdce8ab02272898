import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatCount, formatFixed } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import type { DeformStats } from "./ffdViewTypes.js";
import { deformPathOf } from "./gpuDeformPath.js";

/** Milliseconds as the section shows them: one decimal. */
const ms = (value: number) => formatFixed(value, 1);

/**
 * The FFD lab's "Performance" section (collapsed until the user opens it, then remembered):
 * the last deform time and which of core's kernels ran, the last step's parts (evaluation,
 * normals, fold-over, colours, bounds; a split with a worker), which path deforms the mesh
 * (CPU or GPU, gpuDeformPath.ts) and why, and "Measure deform" over the
 * teapot, the bunny and a 200k-vertex plane. Figures for developers and curious students,
 * out of the way of the lattice's controls.
 */
export class FfdPerformanceSection {
  readonly element: HTMLDetailsElement;
  private readonly deformPath = el("p", { testId: "ffd-deform-path", className: "hint" });
  private readonly deformTime = el("p", { testId: "ffd-deform-time", className: "hint" });
  private readonly stepTime = el("p", { testId: "ffd-step-time", className: "hint" });
  private readonly measured = el("pre", { testId: "ffd-measure-result", className: "ffd-measure" });

  constructor(measure: () => void) {
    const button = el("button", {
      className: "button",
      text: t("ffd:performance.measure"),
      testId: "ffd-measure",
      attrs: { type: "button" },
    });
    button.addEventListener("click", measure);
    this.element = panelSection(
      { id: "ffd.performance", title: t("ffd:performance.title"), closed: true, testId: "ffd-performance" },
      [this.deformPath, this.deformTime, this.stepTime, button, this.measured],
    );
  }

  showStats(stats: DeformStats): void {
    const withPath = deformPathOf(stats);
    if (withPath) {
      const { path, reason, vertices, threshold, latticePoints, basis, maxLatticePoints } =
        withPath.deformPath;
      this.deformPath.dataset.path = path;
      this.deformPath.dataset.reason = reason;
      this.deformPath.textContent = t("ffdGpu:path", {
        path: t(`ffdGpu:paths.${path}`),
        reason: t(`ffdGpu:reasons.${reason}`, {
          vertices: formatCount(vertices),
          threshold: formatCount(threshold),
          points: formatCount(latticePoints),
          basis: t(`ffdGpu:bases.${basis}`),
          max: formatCount(maxLatticePoints),
        }),
      });
    }
    if (withPath?.gpu) {
      const { upload, catchUp } = withPath.gpu;
      this.deformTime.textContent = "";
      this.stepTime.textContent = [
        t("ffdGpu:gpuStep", { upload: ms(upload) }),
        catchUp === null ? t("ffdGpu:catchUpPending") : t("ffdGpu:catchUp", { ms: ms(catchUp) }),
      ].join(" · ");
      return;
    }
    const deform = [
      t("ffd:performance.deform", {
        ms: ms(stats.deformMs),
        kernel: t(`ffd:performance.kernels.${stats.kernel}`),
      }),
    ];
    if (stats.dragMs !== null) deform.push(t("ffd:performance.dragUpdate", { ms: ms(stats.dragMs) }));
    this.deformTime.textContent = deform.join(" · ");
    const { step } = stats;
    const parts = [
      t("ffd:performance.step", {
        total: ms(step.total),
        evaluate: ms(step.evaluate),
        normals: ms(step.normals),
        foldOver: ms(step.foldOver),
        colors: ms(step.colors),
        bounds: ms(step.bounds),
      }),
    ];
    if (step.normalsWorker !== null)
      parts.push(t("ffd:performance.normalsWorker", { ms: ms(step.normalsWorker) }));
    if (step.split !== null)
      parts.push(
        t("ffd:performance.split", {
          main: step.split.mainVertices,
          worker: step.split.workerVertices,
          workerMs: ms(step.split.workerEvaluate),
          latency: ms(step.split.latency),
          toWorker: ms(step.split.toWorker),
          back: ms(step.split.back),
        }),
      );
    this.stepTime.textContent = parts.join(" · ");
  }

  showMeasured(text: string): void {
    this.measured.textContent = text;
  }
}
