import type { Morph, MorphMethodName, MorphQuality, MorphScene } from "@animlab/core";
import { MorphPathFigure } from "../explain/morphPathFigure.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";

const WHY: Record<MorphMethodName, string> = {
  linear: t("morph:explain.whyText.linear"),
  vector: t("morph:explain.whyText.vector"),
  intrinsic: t("morph:explain.whyText.intrinsic"),
  "feature-spline": t("morph:explain.whyText.feature-spline"),
};

/** Column headings of the quality table. */
export const METHOD_SHORT_NAMES: Record<MorphMethodName, string> = {
  linear: t("morph:shortNames.linear"),
  vector: t("morph:shortNames.vector"),
  intrinsic: t("morph:shortNames.intrinsic"),
  "feature-spline": t("morph:shortNames.feature-spline"),
};

/** The quality table's rows: test id, label, and how a figure of core's MorphQuality is shown. */
const ROWS: readonly {
  id: string;
  label: string;
  value: (q: MorphQuality) => number;
  text: (v: number) => string;
}[] = [
  {
    id: "closure-gap",
    label: t("morph:explain.rows.closureGap"),
    value: (q) => q.closureGap,
    text: (v) => t("morph:explain.percent", { value: formatFixed(v * 100, 2) }),
  },
  {
    id: "edge-deviation",
    label: t("morph:explain.rows.edgeDeviation"),
    value: (q) => q.edgeLengthDeviation,
    text: (v) => t("morph:explain.percent", { value: formatFixed(v * 100, 2) }),
  },
  {
    id: "area",
    label: t("morph:explain.rows.area"),
    value: (q) => Math.abs(q.area),
    text: (v) => formatFixed(v, 1),
  },
  {
    id: "interpolated-area",
    label: t("morph:explain.rows.interpolatedArea"),
    value: (q) => Math.abs(q.interpolatedArea),
    text: (v) => formatFixed(v, 1),
  },
  {
    id: "self-intersections",
    label: t("morph:explain.rows.selfIntersections"),
    value: (q) => q.selfIntersections,
    text: (v) => String(v),
  },
];

/** The scene's morph and, in compare mode, the same keyframes morphed by the compared method. */
export interface ExplainedMorphs {
  scene: MorphScene;
  morph: Morph;
  compare: { method: MorphMethodName; morph: Morph } | { method: MorphMethodName; error: string } | null;
}

/**
 * The Morph lab's Explain panel: the quality of the in-between at the timeline's time (core's
 * qualityAt: closure gap, edge-length deviation, area against interpolated area,
 * self-intersections) for the method shown and, when a second method is compared, for that one
 * in a second column; why each method behaves as it does; and the vertex paths of linear
 * against vector interpolation with the vector method's closure gap drawn.
 */
export class MorphExplainPanel {
  readonly element: HTMLElement;
  private readonly time: HTMLElement;
  private readonly methodHead: HTMLElement;
  private readonly compareHead: HTMLElement;
  private readonly cells: { main: HTMLElement; compare: HTMLElement }[] = [];
  private readonly compareNote: HTMLElement;
  private readonly why: HTMLElement;
  private readonly compareWhy: HTMLElement;
  private readonly table: HTMLElement;
  readonly paths = new MorphPathFigure();

  constructor() {
    this.time = el("span", { className: "value", testId: "morph-time" });
    this.methodHead = el("th", { testId: "morph-quality-method", attrs: { scope: "col" } });
    this.compareHead = el("th", { testId: "morph-quality-compare-method", attrs: { scope: "col" } });
    const body = el(
      "tbody",
      {},
      ROWS.map((row) => {
        const main = el("td", { testId: `morph-${row.id}` });
        const compare = el("td", { testId: `morph-compare-${row.id}`, className: "morph-compare-cell" });
        this.cells.push({ main, compare });
        return el("tr", {}, [el("th", { text: row.label, attrs: { scope: "row" } }), main, compare]);
      }),
    );
    this.table = el("table", { className: "morph-quality", testId: "morph-quality" }, [
      el("thead", {}, [el("tr", {}, [el("td"), this.methodHead, this.compareHead])]),
      body,
    ]);
    this.compareNote = el("p", { className: "hint", testId: "morph-compare-note" });
    this.why = el("p", { className: "explain-text", testId: "morph-why" });
    this.compareWhy = el("p", { className: "explain-text", testId: "morph-compare-why" });
    this.element = el("div", { className: "explain-panel morph-explain", testId: "morph-explain" }, [
      el("h2", { text: t("morph:explain.heading") }),
      panelSection(
        { id: "morph.explain.quality", title: t("morph:explain.quality"), testId: "morph-quality-section" },
        [
          el("p", { className: "hint morph-quality-time" }, [
            t("morph:explain.qualityAt"),
            this.time,
            t("morph:explain.qualityAtEnd"),
          ]),
          this.table,
          this.compareNote,
        ],
      ),
      panelSection({ id: "morph.explain.why", title: t("morph:explain.why") }, [this.why, this.compareWhy]),
      this.paths.element,
    ]);
  }

  private set(cell: HTMLElement, value: number, text: string): void {
    cell.textContent = text;
    cell.dataset.value = String(value);
  }

  /** `stalePaths`: leave the vertex-path figure as it is for now (MorphPathFigure.update). */
  update(morphs: ExplainedMorphs, time: number, options: { stalePaths?: boolean } = {}): void {
    const { scene, morph, compare } = morphs;
    this.time.textContent = formatFixed(time, 3);
    this.time.dataset.value = String(time);
    const method = scene.morph.method;
    this.methodHead.textContent = METHOD_SHORT_NAMES[method];
    this.methodHead.dataset.method = method;
    const quality = morph.qualityAt(time);
    const other = compare && "morph" in compare ? compare.morph.qualityAt(time) : null;
    ROWS.forEach((row, r) => {
      const { main, compare: cell } = this.cells[r]!;
      this.set(main, row.value(quality), row.text(row.value(quality)));
      if (other) this.set(cell, row.value(other), row.text(row.value(other)));
      else {
        cell.textContent = "";
        delete cell.dataset.value;
      }
    });
    this.table.dataset.columns = compare ? "2" : "1";
    this.compareHead.hidden = !compare;
    for (const { compare: cell } of this.cells) cell.hidden = !compare;
    if (compare) {
      this.compareHead.textContent = METHOD_SHORT_NAMES[compare.method];
      this.compareHead.dataset.method = compare.method;
    }
    this.compareNote.hidden = !(compare && "error" in compare);
    this.compareNote.textContent = compare && "error" in compare ? compare.error : "";
    this.why.textContent = WHY[method];
    this.compareWhy.hidden = !compare;
    this.compareWhy.textContent = compare ? WHY[compare.method] : "";
    this.paths.update(scene, morph, time, { stale: options.stalePaths ?? false });
  }
}
