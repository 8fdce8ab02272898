import { el } from "../ui/dom.js";
import { panelSection } from "../ui/panelSection.js";
import type { DeformStats } from "./ffdView.js";

/**
 * The FFD lab's "Performance" section (collapsed until the user opens it, then remembered):
 * the last deform time and which of core's kernels ran, the last step's parts (evaluation,
 * normals, fold-over, colours, bounds; a split with a worker), and "Measure deform" over the
 * teapot, the bunny and a 200k-vertex plane. Figures for developers and curious students,
 * out of the way of the lattice's controls.
 */
export class FfdPerformanceSection {
  readonly element: HTMLDetailsElement;
  private readonly deformTime = el("p", { testId: "ffd-deform-time", className: "hint" });
  private readonly stepTime = el("p", { testId: "ffd-step-time", className: "hint" });
  private readonly measured = el("pre", { testId: "ffd-measure-result", className: "ffd-measure" });

  constructor(measure: () => void) {
    const button = el("button", {
      className: "button",
      text: "Measure deform (teapot, bunny, 200k plane)",
      testId: "ffd-measure",
      attrs: { type: "button" },
    });
    button.addEventListener("click", measure);
    this.element = panelSection(
      { id: "ffd.performance", title: "Performance", closed: true, testId: "ffd-performance" },
      [this.deformTime, this.stepTime, button, this.measured],
    );
  }

  showStats(stats: DeformStats): void {
    this.deformTime.textContent =
      `deform: ${stats.deformMs.toFixed(1)} ms (${stats.kernel === "wasm-simd" ? "WebAssembly SIMD" : "JavaScript"})` +
      (stats.dragMs === null ? "" : ` · last drag update: ${stats.dragMs.toFixed(1)} ms`);
    const { step } = stats;
    this.stepTime.textContent =
      `last step: ${step.total.toFixed(1)} ms = evaluate ${step.evaluate.toFixed(1)} + normals ${step.normals.toFixed(1)} + fold-over ${step.foldOver.toFixed(1)} + colours ${step.colors.toFixed(1)} + bounds ${step.bounds.toFixed(1)}` +
      (step.normalsWorker === null ? "" : ` · normals in a worker: ${step.normalsWorker.toFixed(1)} ms`) +
      (step.split === null
        ? ""
        : ` · split: ${step.split.mainVertices} vertices here + ${step.split.workerVertices} in a worker (${step.split.workerEvaluate.toFixed(1)} ms there), complete after ${step.split.latency.toFixed(1)} ms (worker started after ${step.split.toWorker.toFixed(1)} ms, its reply waited ${step.split.back.toFixed(1)} ms)`);
  }

  showMeasured(text: string): void {
    this.measured.textContent = text;
  }
}
