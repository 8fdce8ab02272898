import {
  ARC_LENGTH_MARKER_COLOR,
  type AxisRange,
  arcLengthSamples,
  type MotionSample,
  type MotionScene,
  niceRange,
  type PlotSpec,
  type SceneMotion,
  UNIFORM_MARKER_COLOR,
} from "@animlab/core";
import { t } from "../i18n/index.js";
import { InteractivePlot } from "../motion/interactivePlot.js";
import type { PlotReadout } from "../motion/plotReadout.js";
import { el } from "../ui/dom.js";
import { CheckboxField } from "../ui/fields.js";
import { formatFixed, formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { setSvgAttributes, svgEl } from "../ui/svg.js";

/** Points of the A(U) graph per segment. */
const PER_SEGMENT = 16;
/** Decimals of U, u and A shown on hover. */
export const PARAMETER_DECIMALS = 3;
export const LENGTH_DECIMALS = 2;

/** The U axis: whole segments 0 … n when there are few, else core's nice range. */
function parameterRange(n: number): AxisRange {
  return n <= 12 ? { min: 0, max: n, step: 1 } : niceRange([0, n], 6, false);
}

/**
 * The Motion lab's A(u) plot: the arc length A against the global parameter U = i + u (core's
 * arcLengthSamples), drawn by core's plotShapes beside the straight line L·U/n that A would be
 * if u were arc length; the current frame's (U, s) marked; and "why equal u steps are not equal
 * distances": the view's two kinds of markers, in the view's colours. Equal steps of U (orange,
 * core's uniformParameterPositions spacing) land at unequal A — their A is ticked on the A
 * axis; equal steps of s (blue, u = A⁻¹(s) by the scene's inversion) land at unequal U, ticked
 * on the U axis. Hovering reads U, its segment and u, and A(U) from core's parameterization.
 * `plot` goes in the lab's plots area; `element` (the explanation) in the Explain panel.
 */
export class ArcLengthFigure {
  readonly element: HTMLElement;
  readonly plot: InteractivePlot;
  private readonly markers: SVGGElement;
  private readonly marker: SVGCircleElement;
  private readonly guide: SVGPolylineElement;
  private readonly spacing: HTMLElement;
  private readonly showMarkers: CheckboxField | null;
  private drawn: SceneMotion | null = null;
  private drawnCount = 0;
  private sample: MotionSample | null = null;
  /** The marker data of the last drawing: equal steps of U at their A, equal steps of s at their U. */
  private equalU: [number, number][] = [];
  private equalS: [number, number][] = [];

  /**
   * `onShowMarkers`: shows or hides both kinds of markers in the lab's view (a scene edit);
   * `readout`: where the hovered values are written.
   */
  constructor(onShowMarkers?: (show: boolean) => void, readout?: PlotReadout) {
    this.showMarkers = onShowMarkers
      ? new CheckboxField({
          testId: "explain-show-markers",
          label: t("explain:arcLength.showMarkers"),
          onChange: onShowMarkers,
        })
      : null;
    this.plot = new InteractivePlot({
      testId: "motion-au-plot",
      label: t("explain:arcLength.plotLabel"),
      hover: (U) => readout?.show(U === null ? null : this.valuesAt(U)),
    });
    this.markers = svgEl("g", { class: "au-markers" });
    this.guide = svgEl("polyline", { class: "au-guide", fill: "none" });
    this.marker = svgEl("circle", { class: "au-current", r: 4.5, "data-testid": "motion-au-current" });
    this.plot.overlay.append(this.markers, this.guide, this.marker);
    this.plot.onLayout(() => {
      this.placeMarkers();
      this.placeCurrent();
    });
    this.spacing = el("p", { className: "hint", testId: "motion-marker-spacing" });
    this.element = panelSection(
      {
        id: "motion.explain.arc-length-plot",
        title: t("explain:arcLength.section"),
        testId: "motion-arc-length-plot",
      },
      [
        el("p", {
          className: "hint",
          text: t("explain:arcLength.plotNote"),
        }),
        this.spacing,
        this.showMarkers?.element,
        el("p", {
          className: "hint",
          text: t("explain:arcLength.viewNote"),
        }),
      ],
    );
  }

  update(scene: MotionScene, built: SceneMotion, sample: MotionSample): void {
    const count = scene.display.markerCount;
    this.showMarkers?.setChecked(scene.display.showUniformMarkers && scene.display.showArcLengthMarkers);
    if (this.drawn !== built || this.drawnCount !== count) {
      this.drawn = built;
      this.drawnCount = count;
      this.draw(built, count);
    }
    this.sample = sample;
    this.placeCurrent();
  }

  /** U, its segment i and u, and A(U) = A(i, u), from core's curve and parameterization. */
  private valuesAt(U: number) {
    const built = this.drawn;
    if (!built) return null;
    const location = { segment: 0, u: 0 };
    built.curve.locate(U, location);
    const A = built.arc.arcLengthAt(location.segment, location.u);
    return [
      { key: "U", label: "U = i + u", value: U, text: formatFixed(U, PARAMETER_DECIMALS) },
      { key: "segment", label: "i", value: location.segment, text: String(location.segment) },
      { key: "u", label: "u", value: location.u, text: formatFixed(location.u, PARAMETER_DECIMALS) },
      { key: "A", label: "A(u)", value: A, text: formatNumber(A, LENGTH_DECIMALS), unit: t("motion:units") },
    ];
  }

  private draw(built: SceneMotion, count: number): void {
    const { arc, curve } = built;
    const n = curve.segmentCount;
    const L = arc.totalLength;
    const pairs = arcLengthSamples(arc, PER_SEGMENT);
    const U = new Float64Array(pairs.length / 2);
    const A = new Float64Array(pairs.length / 2);
    for (let k = 0; k < U.length; k++) {
      U[k] = pairs[2 * k]!;
      A[k] = pairs[2 * k + 1]!;
    }
    const spec: PlotSpec = {
      title: t("explain:arcLength.plotTitle", { unit: t("motion:units") }),
      xLabel: "",
      yLabel: "",
      xRange: parameterRange(n),
      series: [
        { x: U, y: A, label: "A(U)" },
        { x: [0, n], y: [0, L], color: "#9a9a9a", dash: "6 4" },
      ],
    };
    this.plot.setSpec(spec, [0, n], t("explain:arcLength.plotAria", { n, L: formatNumber(L, 2) }));
    this.plot.svg.dataset.samples = String(U.length);

    // Equal steps of U, and of s, with the view's marker colours.
    const location = { segment: 0, u: 0 };
    this.equalU = [];
    this.equalS = [];
    for (let k = 0; k < count; k++) {
      const Uk = count === 1 ? 0 : (k / (count - 1)) * n;
      curve.locate(Uk, location);
      this.equalU.push([Uk, arc.arcLengthAt(location.segment, location.u)]);
      const sk = count === 1 ? 0 : (k / (count - 1)) * L;
      arc.parameterAtLength(sk, location, built.motion.inversion);
      this.equalS.push([location.segment + location.u, sk]);
    }
    this.placeMarkers();

    let shortest = Number.POSITIVE_INFINITY;
    let longest = 0;
    for (let k = 1; k < this.equalU.length; k++) {
      const step = this.equalU[k]![1] - this.equalU[k - 1]![1];
      shortest = Math.min(shortest, step);
      longest = Math.max(longest, step);
    }
    const even = count > 1 ? L / (count - 1) : 0;
    this.spacing.dataset.shortest = String(shortest);
    this.spacing.dataset.longest = String(longest);
    this.spacing.dataset.even = String(even);
    this.spacing.textContent =
      count > 1
        ? t("explain:arcLength.spacing", {
            count,
            shortest: formatNumber(shortest, 2),
            longest: formatNumber(longest, 2),
            even: formatNumber(even, 2),
          })
        : "";
  }

  /** The marker dots and their axis ticks, at the plot's current layout. */
  private placeMarkers(): void {
    const { frame } = this.plot;
    if (!frame) return;
    const { left, bottom } = frame.plot;
    const nodes: SVGElement[] = [];
    for (const [U, s] of this.equalU) {
      const [x, y] = this.plot.pixel(U, s)!;
      nodes.push(
        svgEl("line", {
          class: "fig-uniform-tick",
          stroke: UNIFORM_MARKER_COLOR,
          x1: left - 6,
          y1: round(y),
          x2: left,
          y2: round(y),
        }),
        svgEl("circle", {
          class: "fig-uniform",
          fill: UNIFORM_MARKER_COLOR,
          r: 2.5,
          cx: round(x),
          cy: round(y),
          "data-u": U,
          "data-s": s,
        }),
      );
    }
    for (const [U, s] of this.equalS) {
      const [x, y] = this.plot.pixel(U, s)!;
      nodes.push(
        svgEl("line", {
          class: "fig-arc-tick",
          stroke: ARC_LENGTH_MARKER_COLOR,
          x1: round(x),
          y1: bottom,
          x2: round(x),
          y2: bottom + 6,
        }),
        svgEl("circle", {
          class: "fig-arc",
          fill: ARC_LENGTH_MARKER_COLOR,
          r: 2.5,
          cx: round(x),
          cy: round(y),
          "data-u": U,
          "data-s": s,
        }),
      );
    }
    this.markers.replaceChildren(...nodes);
  }

  /** The current frame's (U, s) and its guide lines to both axes. */
  private placeCurrent(): void {
    const { sample } = this;
    const { frame } = this.plot;
    if (!sample) return;
    const U = sample.segment + sample.u;
    setSvgAttributes(this.marker, { "data-u": U, "data-s": sample.s });
    this.plot.setCursor(null);
    if (!frame) return;
    const [x, y] = this.plot.pixel(U, sample.s)!;
    setSvgAttributes(this.marker, { cx: round(x), cy: round(y) });
    setSvgAttributes(this.guide, {
      points: `${round(x)},${frame.plot.bottom} ${round(x)},${round(y)} ${frame.plot.left},${round(y)}`,
    });
  }
}

function round(value: number): number {
  return Math.round(value * 100) / 100;
}
