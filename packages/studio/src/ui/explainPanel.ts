import { cardinalMatrix, type PathScene } from "@animlab/core";
import { explainMatrix, geometryRows, segmentOf } from "../explain/explainModel.js";
import { PhantomFigure, TangentFigure } from "../explain/pathFigures.js";
import { t } from "../i18n/index.js";
import type { Hover } from "../state/interaction.js";
import { pointDragInProgress } from "../view2d/dragActivity.js";
import { el } from "./dom.js";
import { formatFixed, formatNumber, formatPoint } from "./format.js";
import { panelSection } from "./panelSection.js";

const ROW_LABELS = ["u³", "u²", "u", "1"];
const COLUMN_LABELS = ["P(i−1)", "P(i)", "P(i+1)", "P(i+2)"];
const AXES = ["x", "y", "z"];
/** The figures are redrawn with every change while a redraw costs at most this (ms)… */
const LIVE_FIGURE_BUDGET_MS = 4;
/** …otherwise once the scene has stayed the same this long (ms), e.g. when a long path's point is dragged. */
const SETTLE_MS = 150;

/**
 * The Explain panel: the Cardinal basis matrix M(tau) with the matrix form of the segment,
 * and, for the segment under the pointer, its index i, the local parameter u, the four control
 * points it uses (phantom points marked) and its power-form coefficients; the tangents at the
 * control points (what τ does to them) and the curve with and without the phantom points.
 */
export class ExplainPanel {
  readonly element: HTMLElement;
  private readonly matrixNote: HTMLElement;
  private readonly matrixBlock: HTMLElement;
  private readonly matrixCells: HTMLTableCellElement[] = [];
  private readonly tauCaption: HTMLElement;
  private readonly segment: HTMLElement;
  private readonly u: HTMLElement;
  private readonly detail: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly geometryBody: HTMLTableSectionElement;
  private readonly coefficientTable: HTMLTableElement;
  private readonly point: HTMLElement;
  private readonly phantoms = new PhantomFigure();
  private readonly tangents: TangentFigure;
  /** The scene the figures were last drawn for (hovering alone does not redraw them). */
  private drawn: PathScene | null = null;
  /** How long the last figure redraw took (ms), and the redraw waiting for the scene to settle. */
  private figureCost = 0;
  private pendingFigures: ReturnType<typeof setTimeout> | undefined;

  /**
   * `title`: the panel's heading ("Explain"; the Motion lab shows it under its own numbers).
   * `onShowTangents`: lets the tangent section draw the tangents in the lab's view (a scene edit).
   * `sectionPrefix`: the first part of the collapsible sections' ids (their open state is remembered).
   */
  constructor(
    title: string = t("path:explain.heading"),
    onShowTangents?: (show: boolean) => void,
    sectionPrefix = "path.explain",
  ) {
    this.tangents = new TangentFigure(onShowTangents);
    this.tauCaption = el("caption", { text: "M(τ)" });
    const head = el("thead", {}, [
      el("tr", {}, [
        el("th", { attrs: { scope: "col" } }),
        ...COLUMN_LABELS.map((c) => el("th", { text: c, attrs: { scope: "col" } })),
      ]),
    ]);
    const body = el("tbody");
    for (let row = 0; row < 4; row++) {
      const cells: HTMLTableCellElement[] = [];
      for (let column = 0; column < 4; column++) {
        const cell = el("td", { attrs: { "data-row": String(row), "data-column": String(column) } });
        cells.push(cell);
        this.matrixCells.push(cell);
      }
      body.append(el("tr", {}, [el("th", { text: ROW_LABELS[row]!, attrs: { scope: "row" } }), ...cells]));
    }
    const matrix = el("table", { className: "matrix", testId: "explain-matrix" }, [
      this.tauCaption,
      head,
      body,
    ]);
    this.matrixNote = el("p", { className: "hint", testId: "explain-matrix-note" });
    this.matrixBlock = el("div", { className: "matrix-block" }, [matrix]);

    this.segment = el("span", { className: "value", testId: "explain-segment", text: "—" });
    this.u = el("span", { className: "value", testId: "explain-u", text: "—" });
    this.hint = el("p", { className: "hint", text: t("path:explain.hoverHint") });
    this.geometryBody = el("tbody");
    const geometry = el("table", { className: "geometry", testId: "explain-controls" }, [
      el("caption", { text: t("path:explain.geometryCaption") }),
      this.geometryBody,
    ]);
    this.coefficientTable = el("table", { className: "coefficients", testId: "explain-coefficients" });
    this.point = el("p", { className: "point", testId: "explain-point" });
    this.detail = el("div", { className: "segment-detail" }, [geometry, this.point, this.coefficientTable]);

    this.element = el("div", { className: "explain-panel", testId: "explain" }, [
      el("h2", { text: title }),
      panelSection({ id: `${sectionPrefix}.matrix`, title: t("path:explain.matrixSection") }, [
        el("p", { className: "formula", testId: "explain-formula" }, [
          el("span", { text: "P(u) = [u³ u² u 1] · M(τ) · " }),
          el("span", { className: "continued", text: "[P(i−1) P(i) P(i+1) P(i+2)]ᵀ" }),
        ]),
        this.matrixNote,
        this.matrixBlock,
      ]),
      panelSection({ id: `${sectionPrefix}.segment`, title: t("path:explain.segmentSection") }, [
        el("dl", { className: "readout" }, [
          el("dt", { text: t("path:explain.segmentLabel") }),
          el("dd", {}, [this.segment]),
          el("dt", { text: "u" }),
          el("dd", {}, [this.u]),
        ]),
        this.hint,
        this.detail,
      ]),
      panelSection({ id: `${sectionPrefix}.tangents`, title: t("path:explain.tangentsSection") }, [
        this.tangents.element,
      ]),
      panelSection({ id: `${sectionPrefix}.phantoms`, title: t("path:explain.phantomsSection") }, [
        this.phantoms.element,
      ]),
    ]);
  }

  update(scene: PathScene, hover: Hover | null): void {
    this.updateMatrix(scene);
    this.updateSegment(scene, hover);
    if (this.drawn === scene) return;
    clearTimeout(this.pendingFigures);
    if (this.figureCost <= LIVE_FIGURE_BUDGET_MS) this.drawFigures(scene);
    else this.drawFiguresLater(scene);
  }

  /** Draws the figures once the scene has settled and no point is being dragged. */
  private drawFiguresLater(scene: PathScene): void {
    this.pendingFigures = setTimeout(() => {
      // A loaded machine may take longer than SETTLE_MS between two moves of one drag.
      if (pointDragInProgress()) this.drawFiguresLater(scene);
      else this.drawFigures(scene);
    }, SETTLE_MS);
  }

  /**
   * Redraws the tangent and phantom figures. They cover the whole path, so on a long path a
   * redraw costs more than a frame: then they wait until the edit pauses (the segment readout
   * above them stays live).
   */
  private drawFigures(scene: PathScene): void {
    const start = performance.now();
    this.drawn = scene;
    this.tangents.update(scene);
    this.phantoms.update(scene);
    this.figureCost = performance.now() - start;
  }

  private updateMatrix(scene: PathScene): void {
    const { tau, note } = explainMatrix(scene.path.curve);
    const compared = scene.display.compareTensions;
    this.matrixNote.textContent =
      compared && compared.length > 0
        ? t("path:explain.compared", { note, taus: compared.map((tau) => formatNumber(tau)).join(", ") })
        : note;
    this.matrixBlock.hidden = tau === undefined;
    if (tau === undefined) return;
    this.tauCaption.textContent = `M(τ = ${formatNumber(tau)})`;
    const m = cardinalMatrix(tau);
    this.matrixCells.forEach((cell, k) => {
      const value = m[k]!;
      cell.textContent = formatNumber(value);
      cell.dataset.value = String(value);
    });
  }

  private updateSegment(scene: PathScene, hover: Hover | null): void {
    const data = hover ? segmentOf(scene, hover.segment) : undefined;
    this.hint.hidden = data !== undefined;
    this.detail.hidden = data === undefined;
    if (!hover || !data) {
      this.segment.textContent = "—";
      this.u.textContent = "—";
      delete this.segment.dataset.value;
      delete this.u.dataset.value;
      return;
    }
    const i = hover.segment;
    const next = scene.path.closed ? (i + 1) % scene.path.points.length : i + 1;
    this.segment.textContent = t("path:explain.segmentValue", { index: i, next });
    this.segment.dataset.value = String(i);
    this.u.textContent = formatFixed(hover.u, 3);
    this.u.dataset.value = String(hover.u);

    this.geometryBody.replaceChildren(
      ...geometryRows(scene, data).map((row) =>
        el("tr", { className: row.phantom ? "phantom" : "" }, [
          el("th", { text: row.role, attrs: { scope: "row" } }),
          el("td", { text: row.source }),
          el("td", { className: "coords", text: formatPoint(row.point) }),
        ]),
      ),
    );
    this.point.textContent = `P(${formatFixed(hover.u, 3)}) = ${formatPoint(hover.point)}`;

    const dim = scene.path.dimension;
    this.coefficientTable.replaceChildren(
      el("caption", { text: t("path:explain.powerForm") }),
      el("thead", {}, [
        el("tr", {}, [
          el("th"),
          ...AXES.slice(0, dim).map((a) => el("th", { text: a, attrs: { scope: "col" } })),
        ]),
      ]),
      el(
        "tbody",
        {},
        ["a", "b", "c", "d"].map((name, row) =>
          el("tr", {}, [
            el("th", { text: name, attrs: { scope: "row" } }),
            ...data.coefficients.map((axis) => el("td", { text: formatNumber(axis[row]!, 3) })),
          ]),
        ),
      ),
    );
  }
}
