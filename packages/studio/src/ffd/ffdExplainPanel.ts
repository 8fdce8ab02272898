import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { controlPointCount } from "./ffdCounts.js";
import type { DeformStats, VertexInfo } from "./ffdViewTypes.js";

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
    text: t("ffd:explain.hint"),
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
      el("thead", {}, [
        el("tr", {}, [el("th", { text: "Pᵢⱼₖ" }), el("th", { text: t("ffd:explain.weight") })]),
      ]),
      this.weightRows,
    ]),
  ]);
  private readonly weightsHint = el("p", { className: "hint", text: t("ffd:explain.noVertex") });

  constructor() {
    const body = el("div", { testId: "ffd-explain-body" }, [
      panelSection({ id: "ffd.explain.vertex", title: t("ffd:explain.sections.vertex") }, [
        this.hint,
        this.vertexFigures,
      ]),
      panelSection({ id: "ffd.explain.weights", title: t("ffd:explain.sections.weights") }, [
        this.weightsHint,
        this.weights,
      ]),
    ]);
    this.element = el("div", { className: "explain-panel ffd-explain", testId: "ffd-explain" }, [
      el("h2", { text: t("ffd:explain.heading") }),
      panelSection({ id: "ffd.explain.lattice", title: t("ffd:explain.sections.lattice") }, [this.lattice]),
      body,
    ]);
    this.update(null, null);
  }

  update(info: VertexInfo | null, stats: DeformStats | null): void {
    if (stats) {
      const [a, b, c] = stats.lattice;
      this.lattice.textContent = t("ffd:explain.lattice", { a, b, c, points: controlPointCount(a * b * c) });
    }
    this.hint.hidden = info !== null;
    this.vertexFigures.hidden = info === null;
    this.weightsHint.hidden = info !== null;
    this.weights.hidden = info === null;
    if (!info) return;
    this.vertex.textContent = t("ffd:view.vertex", { vertex: info.vertex });
    this.position.textContent = `X′ = (${info.position.map((v) => formatFixed(v, 4)).join(", ")})`;
    this.local.textContent = `(s, t, u) = (${info.local.map((v) => formatFixed(v, 4)).join(", ")})`;
    this.weightSum.textContent = t("ffd:explain.weightSum", {
      points: controlPointCount(info.weights.length),
      sum: formatFixed(info.weightSum, 4),
    });
    this.weightRows.replaceChildren(
      ...info.weights
        .slice(0, WEIGHT_ROWS)
        .map((w) =>
          el("tr", {}, [
            el("td", { text: `P${w.point.join("")}` }),
            el("td", { text: formatFixed(w.weight, 4) }),
          ]),
        ),
    );
  }
}
