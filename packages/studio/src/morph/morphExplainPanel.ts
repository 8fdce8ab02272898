import type { Morph, MorphMethodName, MorphScene } from "@animlab/core";
import { MorphPathFigure } from "../explain/morphPathFigure.js";
import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";

const WHY: Record<MorphMethodName, string> = {
  linear:
    "Linear: every vertex moves on the straight chord from its start to its end position. Edges shrink while they turn, so a shape that turns (the flipped pencil) shrinks, and at half a turn collapses to a point.",
  vector:
    "Vector: edge lengths and edge angles are interpolated and the edges chained from the anchor. Lengths and angles stay right, so the shape keeps its size while it turns; but the chain need not close: the closure gap is how far its end misses its start.",
  intrinsic:
    "Intrinsic: lengths and turning angles are interpolated, then the edges are adjusted by least squares so the outline closes (Sederberg et al. 1993): no closure gap, at the price of small edge-length deviations.",
  "feature-spline":
    "Feature points + spline: only the feature points are interpolated; a Cardinal spline through them draws the outline.",
};

interface Row {
  value: HTMLElement;
}

/**
 * The Morph lab's Explain panel: the quality of the in-between at the current time (core's
 * qualityAt: closure gap, edge-length deviation, area against interpolated area,
 * self-intersections), why the method behaves as it does, and the vertex paths of linear
 * against vector interpolation with the vector method's closure gap drawn.
 */
export class MorphExplainPanel {
  readonly element: HTMLElement;
  private readonly rows: Record<string, Row> = {};
  private readonly why: HTMLElement;
  private readonly paths = new MorphPathFigure();

  constructor() {
    const row = (id: string, label: string) => {
      const value = el("dd", { testId: `morph-${id}` });
      this.rows[id] = { value };
      return [el("dt", { text: label }), value];
    };
    this.why = el("p", { className: "explain-text", testId: "morph-why" });
    this.element = el("section", { className: "panel morph-explain", testId: "morph-explain" }, [
      el("h2", { text: "In-between quality" }),
      el("dl", { className: "readout" }, [
        ...row("time", "Time"),
        ...row("closure-gap", "Closure gap (of perimeter)"),
        ...row("edge-deviation", "Edge-length deviation"),
        ...row("area", "Area"),
        ...row("interpolated-area", "Interpolated area"),
        ...row("self-intersections", "Self-intersections"),
      ]),
      this.why,
      this.paths.element,
    ]);
  }

  private set(id: string, value: number, text: string): void {
    const cell = this.rows[id]!.value;
    cell.textContent = text;
    cell.dataset.value = String(value);
  }

  update(scene: MorphScene, morph: Morph, time: number): void {
    const q = morph.qualityAt(time);
    this.set("time", time, formatFixed(time, 3));
    this.set("closure-gap", q.closureGap, `${formatFixed(q.closureGap * 100, 2)} %`);
    this.set("edge-deviation", q.edgeLengthDeviation, `${formatFixed(q.edgeLengthDeviation * 100, 2)} %`);
    this.set("area", Math.abs(q.area), formatFixed(Math.abs(q.area), 1));
    this.set("interpolated-area", Math.abs(q.interpolatedArea), formatFixed(Math.abs(q.interpolatedArea), 1));
    this.set("self-intersections", q.selfIntersections, String(q.selfIntersections));
    this.why.textContent = WHY[scene.morph.method];
    this.paths.update(scene, morph, time);
  }
}
