import {
  ARC_LENGTH_MARKER_COLOR,
  arcLengthSamples,
  type MotionSample,
  type MotionScene,
  type SceneMotion,
  UNIFORM_MARKER_COLOR,
} from "@animlab/core";
import { LinearScale } from "../motion/plotScale.js";
import { el } from "../ui/dom.js";
import { CheckboxField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import { setSvgAttributes, svgEl, svgText } from "../ui/svg.js";

const WIDTH = 280;
const HEIGHT = 190;
const LEFT = 44;
const RIGHT = WIDTH - 10;
const TOP = 10;
const BOTTOM = HEIGHT - 28;
/** Points of the A(U) graph per segment. */
const PER_SEGMENT = 16;

/**
 * The Motion lab's A(u) plot: the arc length A against the global parameter U = i + u (core's
 * arcLengthSamples), the current frame's (U, s) marked; and "why equal u steps are not equal
 * distances": the view's two kinds of markers, in the view's colours. Equal steps of U (orange,
 * core's uniformParameterPositions spacing) land at unequal A — their A is ticked on the s axis;
 * equal steps of s (blue, u = A⁻¹(s) by the scene's inversion) land at unequal U, ticked on the
 * u axis.
 */
export class ArcLengthFigure {
  readonly element: HTMLElement;
  private readonly svg: SVGSVGElement;
  private readonly content: SVGGElement;
  private readonly marker: SVGCircleElement;
  private readonly guide: SVGPolylineElement;
  private readonly spacing: HTMLElement;
  private readonly showMarkers: CheckboxField | null;
  private drawn: SceneMotion | null = null;
  private drawnCount = 0;
  private x = new LinearScale(0, 1, LEFT, RIGHT);
  private y = new LinearScale(0, 1, BOTTOM, TOP);

  /** `onShowMarkers`: shows or hides both kinds of markers in the lab's view (a scene edit). */
  constructor(onShowMarkers?: (show: boolean) => void) {
    this.showMarkers = onShowMarkers
      ? new CheckboxField({
          testId: "explain-show-markers",
          label: "Show both kinds of markers in the view",
          onChange: onShowMarkers,
        })
      : null;
    this.content = svgEl("g");
    this.guide = svgEl("polyline", {
      class: "fig-guide",
      fill: "none",
      stroke: "#b42318",
      "stroke-dasharray": "3 3",
    });
    this.marker = svgEl("circle", { class: "fig-marker", r: 4, "data-testid": "motion-au-current" });
    this.svg = svgEl(
      "svg",
      {
        class: "explain-figure",
        viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
        width: WIDTH,
        height: HEIGHT,
        role: "img",
        "aria-label": "Arc length A against u",
        "data-testid": "motion-au-plot",
      },
      [this.content, this.guide, this.marker],
    );
    this.spacing = el("p", { className: "hint", testId: "motion-marker-spacing" });
    this.element = el("section", { className: "panel-section", testId: "motion-arc-length-plot" }, [
      el("h3", { text: "A(u) against u, and why equal u steps are not equal distances" }),
      this.svg,
      this.spacing,
      this.showMarkers?.element,
      el("p", {
        className: "hint",
        text: "In the view the orange markers are these equal steps of u; the blue ones are the object at equal time steps, equal steps of s when the speed profile is constant.",
      }),
    ]);
  }

  update(scene: MotionScene, built: SceneMotion, sample: MotionSample): void {
    const count = scene.display.markerCount;
    this.showMarkers?.setChecked(scene.display.showUniformMarkers && scene.display.showArcLengthMarkers);
    if (this.drawn !== built || this.drawnCount !== count) {
      this.drawn = built;
      this.drawnCount = count;
      this.draw(built, count);
    }
    const U = sample.segment + sample.u;
    const px = this.x.map(U);
    const py = this.y.map(sample.s);
    setSvgAttributes(this.marker, { cx: round(px), cy: round(py), "data-u": U, "data-s": sample.s });
    setSvgAttributes(this.guide, {
      points: `${round(px)},${BOTTOM} ${round(px)},${round(py)} ${LEFT},${round(py)}`,
    });
  }

  private draw(built: SceneMotion, count: number): void {
    const { arc, curve } = built;
    const n = curve.segmentCount;
    const L = arc.totalLength;
    this.x = new LinearScale(0, n, LEFT, RIGHT);
    this.y = new LinearScale(0, L > 0 ? L : 1, BOTTOM, TOP);
    const { x, y } = this;
    const nodes: SVGElement[] = [];
    for (let i = 0; i <= n; i++) {
      nodes.push(svgEl("line", { class: "fig-grid", x1: x.map(i), y1: TOP, x2: x.map(i), y2: BOTTOM }));
    }
    nodes.push(
      svgEl("polyline", {
        class: "fig-axis",
        fill: "none",
        points: `${LEFT},${TOP} ${LEFT},${BOTTOM} ${RIGHT},${BOTTOM}`,
      }),
      svgText("0", { class: "fig-label", x: LEFT - 4, y: BOTTOM + 12, "text-anchor": "end" }),
      svgText(String(n), { class: "fig-label", x: RIGHT, y: BOTTOM + 12, "text-anchor": "middle" }),
      svgText(formatNumber(L, 1), { class: "fig-label", x: LEFT - 4, y: TOP + 8, "text-anchor": "end" }),
      svgText("U = i + u", {
        class: "fig-label",
        x: (LEFT + RIGHT) / 2,
        y: BOTTOM + 22,
        "text-anchor": "middle",
      }),
      svgText("A", { class: "fig-label", x: LEFT - 18, y: (TOP + BOTTOM) / 2 }),
    );
    const pairs = arcLengthSamples(arc, PER_SEGMENT);
    const points: string[] = [];
    for (let k = 0; k < pairs.length; k += 2)
      points.push(`${round(x.map(pairs[k]!))},${round(y.map(pairs[k + 1]!))}`);
    nodes.push(
      svgEl("polyline", {
        class: "fig-curve",
        fill: "none",
        points: points.join(" "),
        "data-testid": "motion-au-curve",
        "data-samples": pairs.length / 2,
      }),
    );

    // Equal steps of U, and of s, with the view's marker colours.
    const location = { segment: 0, u: 0 };
    const uniformS: number[] = [];
    const equalU: number[] = [];
    for (let k = 0; k < count; k++) {
      const U = count === 1 ? 0 : (k / (count - 1)) * n;
      curve.locate(U, location);
      const s = arc.arcLengthAt(location.segment, location.u);
      uniformS.push(s);
      nodes.push(
        svgEl("line", {
          class: "fig-uniform-tick",
          stroke: UNIFORM_MARKER_COLOR,
          x1: LEFT - 6,
          y1: y.map(s),
          x2: LEFT,
          y2: y.map(s),
        }),
        svgEl("circle", {
          class: "fig-uniform",
          fill: UNIFORM_MARKER_COLOR,
          r: 2,
          cx: x.map(U),
          cy: y.map(s),
          "data-u": U,
          "data-s": s,
        }),
      );
      const sk = count === 1 ? 0 : (k / (count - 1)) * L;
      arc.parameterAtLength(sk, location, built.motion.inversion);
      const Uk = location.segment + location.u;
      equalU.push(Uk);
      nodes.push(
        svgEl("line", {
          class: "fig-arc-tick",
          stroke: ARC_LENGTH_MARKER_COLOR,
          x1: x.map(Uk),
          y1: BOTTOM,
          x2: x.map(Uk),
          y2: BOTTOM + 6,
        }),
        svgEl("circle", {
          class: "fig-arc",
          fill: ARC_LENGTH_MARKER_COLOR,
          r: 2,
          cx: x.map(Uk),
          cy: y.map(sk),
          "data-u": Uk,
          "data-s": sk,
        }),
      );
    }
    this.content.replaceChildren(...nodes);

    let shortest = Number.POSITIVE_INFINITY;
    let longest = 0;
    for (let k = 1; k < uniformS.length; k++) {
      const step = uniformS[k]! - uniformS[k - 1]!;
      shortest = Math.min(shortest, step);
      longest = Math.max(longest, step);
    }
    const even = count > 1 ? L / (count - 1) : 0;
    this.spacing.dataset.shortest = String(shortest);
    this.spacing.dataset.longest = String(longest);
    this.spacing.dataset.even = String(even);
    this.spacing.textContent =
      count > 1
        ? `${count} equal steps of u (orange, the view's uniform-u markers) cover between ${formatNumber(shortest, 2)} and ${formatNumber(longest, 2)} of path each (ticks on the A axis); ${count} equal steps of s (blue) cover ${formatNumber(even, 2)} each, at unequal u (ticks on the u axis). A(u) is not a straight line: its slope is the speed |Q′(u)|, which changes along the curve.`
        : "";
  }
}

function round(value: number): number {
  return Math.round(value * 100) / 100;
}
