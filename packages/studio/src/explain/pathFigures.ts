import {
  controlTangents,
  curveWithoutPhantoms,
  type PathScene,
  phantomPoints,
  projectPoints,
  tessellateCurve,
} from "@animlab/core";
import { t } from "../i18n/index.js";
import { cardinalEquivalentTau } from "../state/curveConversion.js";
import { curveOfPath } from "../state/curveOfScene.js";
import { el } from "../ui/dom.js";
import { CheckboxField } from "../ui/fields.js";
import { formatIndex, formatNumber, formatPoint } from "../ui/format.js";
import { ExplainFigure } from "./figure.js";

/** Chords per segment in the panel figures, on a short path… */
const STEPS = 24;
/** …and at most this many vertices per drawn curve: a 280 px figure of a 1,000-point path needs no more. */
const MAX_CURVE_VERTICES = 2400;
/** Most tangent arrows or control points drawn and rows listed (a path may have thousands of points). */
const MAX_ARROWS = 120;
const MAX_ROWS = 60;

/** Chords per segment for a figure of `segments` segments (STEPS, fewer on a long path). */
function stepsFor(segments: number): number {
  return Math.max(2, Math.min(STEPS, Math.floor(MAX_CURVE_VERTICES / Math.max(1, segments))));
}

/** Every control point up to MAX_ARROWS, then every k-th (the first and last always). */
function strideFor(count: number): number {
  return Math.ceil(count / MAX_ARROWS);
}

function concat(...parts: ArrayLike<number>[]): number[] {
  const out: number[] = [];
  for (const part of parts) for (let i = 0; i < part.length; i++) out.push(part[i]!);
  return out;
}

/**
 * "Why are the first and last control points duplicated?": the curve without the phantom
 * points (core's curveWithoutPhantoms: segments 1 … n−3, from P1 to P(n−2)) against the end
 * segments the phantom points P(−1) and P(n) add (core's phantomPoints), in one figure.
 */
export class PhantomFigure {
  readonly element: HTMLElement;
  private readonly figure = new ExplainFigure("explain-phantom-figure", t("path:explain.phantomFigure"));
  private readonly note: HTMLElement;
  private readonly first: HTMLElement;
  private readonly last: HTMLElement;

  constructor() {
    this.note = el("p", { className: "hint", testId: "explain-phantom-note" });
    this.first = el("span", { className: "value", testId: "explain-phantom-first" });
    this.last = el("span", { className: "value", testId: "explain-phantom-last" });
    this.element = el("div", { className: "explain-figure-block", testId: "explain-phantoms" }, [
      el("p", { className: "hint" }, [
        t("path:explain.phantomNeeds"),
        el("span", { className: "legend-swatch inner" }),
        t("path:explain.phantomWithout"),
        el("span", { className: "legend-swatch ends" }),
        t("path:explain.phantomEnds"),
      ]),
      this.figure.element,
      el("dl", { className: "readout" }, [
        el("dt", { text: "P(−1)" }),
        el("dd", {}, [this.first]),
        el("dt", { text: "P(n)" }),
        el("dd", {}, [this.last]),
      ]),
      this.note,
    ]);
  }

  update(scene: PathScene): void {
    const { path, display } = scene;
    const dim = path.dimension;
    const n = path.points.length;
    const project = (coords: ArrayLike<number>) => projectPoints(coords, dim, display.view);
    const phantoms = phantomPoints(path.points, { closed: path.closed, endpoints: path.endpoints });
    this.figure.element.style.display = phantoms === null ? "none" : "";
    if (!phantoms) {
      this.first.textContent = "—";
      this.last.textContent = "—";
      delete this.first.dataset.value;
      delete this.last.dataset.value;
      this.note.textContent = t("path:explain.phantomClosed");
      return;
    }
    this.first.textContent = formatPoint(phantoms.first);
    this.first.dataset.value = JSON.stringify(Array.from(phantoms.first));
    this.last.textContent = formatPoint(phantoms.last);
    this.last.dataset.value = JSON.stringify(Array.from(phantoms.last));
    const reflect = path.endpoints === "reflect";
    this.note.textContent = reflect
      ? t("path:explain.phantomReflected", { n, last: n - 1, before: n - 2 })
      : t("path:explain.phantomDuplicated", { n, last: n - 1 });

    const curve = curveOfPath(path);
    const steps = stepsFor(curve.segmentCount);
    const full = project(tessellateCurve(curve, steps).coords);
    const inner = curveWithoutPhantoms(curve);
    const innerLine = inner ? project(tessellateCurve(inner, steps).coords) : new Float64Array(0);
    const controls = project(new Float64Array(path.points.flat()));
    const first = project(phantoms.first);
    const last = project(phantoms.last);
    const f = this.figure;
    f.begin(concat(full, controls, first, last));
    // The end segments (segment 0 and n−2 of the curve with phantoms).
    const segments = curve.segmentCount;
    f.polyline(full.subarray(0, (steps + 1) * 2), "fig-end-segment", { segment: 0 });
    if (segments > 1) {
      f.polyline(full.subarray((segments - 1) * steps * 2), "fig-end-segment", { segment: segments - 1 });
    }
    if (inner) f.polyline(innerLine, "fig-inner-curve", { segments: inner.segmentCount });
    // The phantom points and their reach to the neighbour they stand in for.
    f.polyline(concat(first, controls.subarray(0, 2)), "fig-phantom-link");
    f.polyline(concat(controls.subarray((n - 1) * 2, n * 2), last), "fig-phantom-link");
    const stride = strideFor(n);
    for (let i = 0; i < n; i++) {
      if (i % stride !== 0 && i > 1 && i < n - 2) continue;
      f.circle(controls[2 * i]!, controls[2 * i + 1]!, 3, "fig-point", { index: i });
      if (i <= 1 || i >= n - 2) f.text(controls[2 * i]!, controls[2 * i + 1]!, `P${i}`, "fig-label");
    }
    for (const [which, at, source, label] of [
      ["first", first, phantoms.first, "P(−1)"],
      ["last", last, phantoms.last, `P(${n})`],
    ] as const) {
      const marker = f.diamond(at[0]!, at[1]!, 7, "fig-phantom", {
        which,
        coords: JSON.stringify(Array.from(source)),
      });
      marker.dataset.label = label;
      f.text(at[0]!, at[1]!, label, "fig-label fig-phantom-label", which === "first" ? 8 : -34, 16);
    }
    if (!inner) {
      this.note.textContent += t("path:explain.phantomNoInner", { n });
    }
  }
}

/**
 * "What does τ do to the tangents?": the tangent P′(i) at every control point (core's
 * controlTangents), drawn at full length from P(i), with its length; for a Cardinal spline
 * P′(i) = τ (P(i+1) − P(i−1)).
 */
export class TangentFigure {
  readonly element: HTMLElement;
  private readonly figure = new ExplainFigure("explain-tangent-figure", t("path:explain.tangentFigure"));
  private readonly formula: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private readonly showInView: CheckboxField | null;

  /** `onShowInView`: draws or hides the tangents in the lab's view (a scene edit). */
  constructor(onShowInView?: (show: boolean) => void) {
    this.showInView = onShowInView
      ? new CheckboxField({
          testId: "explain-show-tangents",
          label: t("path:explain.tangentsInView"),
          onChange: onShowInView,
        })
      : null;
    this.formula = el("p", { className: "hint", testId: "explain-tangent-formula" });
    this.body = el("tbody");
    this.element = el("div", { className: "explain-figure-block", testId: "explain-tangents" }, [
      this.formula,
      this.figure.element,
      el("table", { className: "tangents", testId: "explain-tangent-table" }, [
        el("thead", {}, [
          el("tr", {}, [
            el("th", { text: "i", attrs: { scope: "col" } }),
            el("th", { text: "P′(i)", attrs: { scope: "col" } }),
            el("th", { text: "|P′(i)|", attrs: { scope: "col" } }),
          ]),
        ]),
        this.body,
      ]),
      el("p", {
        className: "hint",
        text: t("path:explain.tangentArrows"),
      }),
      this.showInView?.element,
    ]);
  }

  update(scene: PathScene): void {
    const { path, display } = scene;
    const dim = path.dimension;
    const curve = curveOfPath(path);
    const { vectors, lengths } = controlTangents(curve);
    this.showInView?.setChecked(display.showTangents);
    const tau = cardinalEquivalentTau(path.curve);
    const ends = path.closed
      ? t("path:explain.tangentClosed")
      : path.endpoints === "reflect"
        ? t("path:explain.tangentReflected")
        : t("path:explain.tangentDuplicated");
    this.formula.textContent =
      tau === undefined
        ? t(
            path.curve.type === "catmull-rom"
              ? "path:explain.tangentNoTauCatmullRom"
              : "path:explain.tangentNoTauKb",
          )
        : t("path:explain.tangentFormula", { tau: formatNumber(tau), ends });
    this.formula.dataset.tau = tau === undefined ? "" : String(tau);

    const count = lengths.length;
    const controls = new Float64Array(count * dim);
    const tips = new Float64Array(count * dim);
    for (let i = 0; i < count; i++) {
      for (let axis = 0; axis < dim; axis++) {
        const p = path.points[i]![axis]!;
        controls[i * dim + axis] = p;
        tips[i * dim + axis] = p + vectors[i * dim + axis]!;
      }
    }
    const project = (coords: ArrayLike<number>) => projectPoints(coords, dim, display.view);
    const line = project(tessellateCurve(curve, stepsFor(curve.segmentCount)).coords);
    const base = project(controls);
    const tip = project(tips);
    const f = this.figure;
    f.begin(concat(line, base, tip));
    f.polyline(line, "fig-curve");
    const rows: HTMLTableRowElement[] = [];
    // Long paths: every control point's arrow up to MAX_ARROWS, then every k-th; the table lists the first rows.
    const stride = strideFor(count);
    for (let i = 0; i < count; i++) {
      if (i % stride !== 0 && i !== count - 1) continue;
      const vector = Array.from(vectors.subarray(i * dim, i * dim + dim));
      f.arrow(base[2 * i]!, base[2 * i + 1]!, tip[2 * i]!, tip[2 * i + 1]!, "fig-tangent", {
        index: i,
        length: lengths[i]!,
        vector: JSON.stringify(vector),
      });
      f.circle(base[2 * i]!, base[2 * i + 1]!, 3, "fig-point", { index: i });
      const length = el("td", { text: formatNumber(lengths[i]!, 3), testId: `explain-tangent-length-${i}` });
      length.dataset.value = String(lengths[i]!);
      if (rows.length >= MAX_ROWS) continue;
      rows.push(
        el("tr", {}, [
          el("th", { text: `P${formatIndex(i)}`, attrs: { scope: "row" } }),
          el("td", { className: "coords", text: formatPoint(vector) }),
          length,
        ]),
      );
    }
    if (count > rows.length) {
      const listed =
        stride > 1
          ? t("path:explain.tangentsListedEvery", { shown: rows.length, count, stride })
          : t("path:explain.tangentsListed", { shown: rows.length, count });
      rows.push(el("tr", {}, [el("td", { text: listed, attrs: { colspan: "3" } })]));
    }
    this.body.replaceChildren(...rows);
  }
}
