import type { SpeedSeries } from "@animlab/core";
import { formatNumber } from "../ui/format.js";
import { setSvgAttributes, svgEl, svgText } from "../ui/svg.js";
import { LinearScale, niceRange, polylinePoints, ticks } from "./plotScale.js";

const WIDTH = 224;
const HEIGHT = 64;
const PLOT = { left: 36, right: 218, top: 13, bottom: 50 };

export type PlotName = "s" | "v" | "a";

interface PlotSpec {
  name: PlotName;
  title: string;
  unit: (length: string) => string;
}

const PLOTS: readonly PlotSpec[] = [
  { name: "s", title: "s(t) distance", unit: (length) => length },
  { name: "v", title: "v(t) speed", unit: (length) => `${length}/s` },
  { name: "a", title: "a(t) acceleration", unit: (length) => `${length}/s²` },
];

class Plot {
  readonly element: SVGSVGElement;
  private readonly line: SVGPolylineElement;
  private readonly zero: SVGLineElement;
  private readonly axis: SVGGElement;
  private readonly cursor: SVGLineElement;
  private readonly caption: SVGTextElement;
  private x = new LinearScale(0, 1, PLOT.left, PLOT.right);

  constructor(private readonly spec: PlotSpec) {
    this.line = svgEl("polyline", { class: "plot-line", "data-testid": `plot-${spec.name}-line` });
    this.zero = svgEl("line", { class: "plot-zero", x1: PLOT.left, x2: PLOT.right });
    this.axis = svgEl("g", { class: "plot-labels" });
    this.cursor = svgEl("line", { class: "time-cursor", y1: PLOT.top, y2: PLOT.bottom });
    this.caption = svgText(spec.title, { class: "plot-title", x: PLOT.left, y: PLOT.top - 4 });
    this.element = svgEl(
      "svg",
      {
        class: `speed-plot plot-${spec.name}`,
        viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
        role: "img",
        "data-testid": `plot-${spec.name}`,
        "aria-label": spec.title,
      },
      [
        svgEl("rect", {
          class: "plot-frame",
          x: PLOT.left,
          y: PLOT.top,
          width: PLOT.right - PLOT.left,
          height: PLOT.bottom - PLOT.top,
        }),
        this.axis,
        this.zero,
        this.line,
        this.cursor,
        this.caption,
      ],
    );
  }

  render(times: Float64Array, values: Float64Array, duration: number, length: string): void {
    const range = niceRange(values, 2);
    const y = new LinearScale(range.min, range.max, PLOT.bottom, PLOT.top);
    this.x = new LinearScale(0, duration, PLOT.left, PLOT.right);
    const xs = times.map((t) => this.x.map(t));
    const ys = values.map((v) => y.map(v));
    setSvgAttributes(this.line, { points: polylinePoints(xs, ys) });
    setSvgAttributes(this.zero, { y1: y.map(0), y2: y.map(0) });
    const unit = this.spec.unit(length);
    this.caption.textContent = `${this.spec.title} (${unit})`;
    this.element.setAttribute("aria-label", `${this.spec.title} in ${unit} over ${formatNumber(duration)} s`);
    const labels: SVGElement[] = [];
    for (const value of ticks(range.min, range.max, range.step)) {
      labels.push(
        svgText(formatNumber(value, 3), { x: PLOT.left - 4, y: y.map(value) + 3, "text-anchor": "end" }),
        svgEl("line", {
          class: "plot-tick",
          x1: PLOT.left - 3,
          x2: PLOT.left,
          y1: y.map(value),
          y2: y.map(value),
        }),
      );
    }
    const timeRange = niceRange([0, duration], 4);
    for (const t of ticks(0, timeRange.max, timeRange.step)) {
      if (t > duration + 1e-9) break;
      labels.push(
        svgText(`${formatNumber(t, 2)}`, { x: this.x.map(t), y: PLOT.bottom + 11, "text-anchor": "middle" }),
      );
    }
    this.axis.replaceChildren(...labels);
  }

  setTime(time: number): void {
    const px = this.x.map(time);
    setSvgAttributes(this.cursor, { x1: px, x2: px });
  }
}

/**
 * Live plots of the motion's distance s(t), speed v(t) and acceleration a(t) in real units
 * (length units of the scene and seconds), from core's speedSeries of the built motion, with a
 * cursor at the current time.
 */
export class SpeedPlots {
  readonly element: HTMLElement;
  private readonly plots: Map<PlotName, Plot>;

  constructor() {
    this.plots = new Map(PLOTS.map((spec) => [spec.name, new Plot(spec)]));
    const host = document.createElement("div");
    host.className = "speed-plots";
    host.dataset.testid = "speed-plots";
    for (const plot of this.plots.values()) host.append(plot.element);
    this.element = host;
  }

  render(series: SpeedSeries, length = "units"): void {
    this.plots.get("s")!.render(series.times, series.distance, series.duration, length);
    this.plots.get("v")!.render(series.times, series.speed, series.duration, length);
    this.plots.get("a")!.render(series.times, series.acceleration, series.duration, length);
  }

  setTime(time: number): void {
    for (const plot of this.plots.values()) plot.setTime(time);
  }
}
