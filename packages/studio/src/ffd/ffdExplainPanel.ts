import { el } from "../ui/dom.js";
import { panelSection } from "../ui/panelSection.js";
import type { DeformStats, VertexInfo } from "./ffdView.js";

const fmt = (v: number, digits = 3) => (Math.abs(v) < 5e-13 ? 0 : v).toFixed(digits);

/** How many of a vertex's control-point weights the table lists (the largest). */
const WEIGHT_ROWS = 8;

/**
 * The FFD lab's Explain panel, in collapsible sections: the lattice and the FFD sum
 * X′ = X + w Σ bᵢ(s) bⱼ(t) bₖ(u) ΔPᵢⱼₖ (Sederberg and Parry 1986), then the vertex last under
 * the pointer: its deformed position X′, its lattice coordinates (s, t, u) from core's
 * binding, and the weights of the control points that move it (the largest eight, and their sum).
 */
export class FfdExplainPanel {
  readonly element: HTMLElement;
  private readonly lattice = el("p", { testId: "ffd-explain-lattice" });
  private readonly hint = el("p", {
    className: "hint",
    text: "Point at the mesh to explain a vertex (its (s, t, u) also shows beside the pointer).",
  });
  private readonly vertex = el("p", { testId: "ffd-vertex" });
  private readonly position = el("p", { testId: "ffd-vertex-position" });
  private readonly local = el("p", { testId: "ffd-vertex-local" });
  private readonly weightSum = el("p");
  private readonly weightRows = el("tbody");
  private readonly vertexFigures = el("div", { className: "ffd-vertex-figures" }, [
    this.vertex,
    this.position,
    this.local,
  ]);
  private readonly weights = el("div", { className: "ffd-weight-figures" }, [
    this.weightSum,
    el("table", { testId: "ffd-weights", className: "ffd-weights" }, [
      el("thead", {}, [el("tr", {}, [el("th", { text: "Pᵢⱼₖ" }), el("th", { text: "weight" })])]),
      this.weightRows,
    ]),
  ]);
  private readonly weightsHint = el("p", { className: "hint", text: "No vertex explained yet." });

  constructor() {
    const body = el("div", { testId: "ffd-explain-body" }, [
      panelSection({ id: "ffd.explain.vertex", title: "The vertex under the pointer" }, [
        this.hint,
        this.vertexFigures,
      ]),
      panelSection({ id: "ffd.explain.weights", title: "Weights of the control points" }, [
        this.weightsHint,
        this.weights,
      ]),
    ]);
    this.element = el("div", { className: "explain-panel ffd-explain", testId: "ffd-explain" }, [
      el("h2", { text: "Explain" }),
      panelSection({ id: "ffd.explain.lattice", title: "The lattice" }, [this.lattice]),
      body,
    ]);
    this.update(null, null);
  }

  update(info: VertexInfo | null, stats: DeformStats | null): void {
    if (stats) {
      const [a, b, c] = stats.lattice;
      this.lattice.textContent = `Lattice ${a} x ${b} x ${c} = ${a * b * c} control points; X′ = X + w Σ bᵢ(s) bⱼ(t) bₖ(u) ΔPᵢⱼₖ`;
    }
    this.hint.hidden = info !== null;
    this.vertexFigures.hidden = info === null;
    this.weightsHint.hidden = info !== null;
    this.weights.hidden = info === null;
    if (!info) return;
    this.vertex.textContent = `vertex ${info.vertex}`;
    this.position.textContent = `X′ = (${info.position.map((v) => fmt(v, 4)).join(", ")})`;
    this.local.textContent = `(s, t, u) = (${info.local.map((v) => fmt(v, 4)).join(", ")})`;
    this.weightSum.textContent = `${info.weights.length} control points with weight > 0; Σ w = ${info.weightSum.toFixed(4)}; largest:`;
    this.weightRows.replaceChildren(
      ...info.weights
        .slice(0, WEIGHT_ROWS)
        .map((w) =>
          el("tr", {}, [el("td", { text: `P${w.point.join("")}` }), el("td", { text: w.weight.toFixed(4) })]),
        ),
    );
  }
}
