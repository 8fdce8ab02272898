import { AnimlabInputError } from "../errors.js";
import type { Drawing, Shape } from "./drawing.js";
import { GUIDE_COLOR, seriesColor } from "./palette.js";
import { type AxisRange, type PlotFrame, plotPixelX, plotPixelY } from "./plotFrame.js";

export type { AxisRange } from "./plotFrame.js";

/**
 * Line plots as display lists (axes, ticks, tick labels, one polyline per series), for the
 * figures of real computed data: s(t), v(t), a(t) of a motion, A(u) against u, … The same
 * Drawing goes to SVG and PNG like every other picture, and the studio draws its live plots
 * with it (adding only a pointer overlay). Presentation only: the data are computed elsewhere
 * (core's math) and passed in.
 *
 * A value of the axis range [min, max] is mapped linearly onto the plot rectangle (plotFrame.ts
 * has the maps and their inverses):
 *   px = left + (x - xMin) / (xMax - xMin) * (right - left),
 *   py = bottom - (y - yMin) / (yMax - yMin) * (bottom - top)     (y up on the page).
 */

/** A round step (1, 2 or 5 times a power of ten) giving about `count` intervals over `span`. */
export function niceStep(span: number, count: number): number {
  if (!(span > 0) || !Number.isFinite(span)) return 1;
  const raw = span / Math.max(1, count);
  const power = 10 ** Math.floor(Math.log10(raw));
  const fraction = raw / power;
  const nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * power;
}

/**
 * The range to plot `values` in, rounded out to whole ticks of a nice step (about `count`
 * intervals). With `includeZero` (default) the range always contains 0, so a speed that never
 * stops is not drawn as if it did. Non-finite values are ignored; a constant (or empty) series
 * gets a range one step wide.
 */
export function niceRange(values: ArrayLike<number>, count = 4, includeZero = true): AxisRange {
  let min = includeZero ? 0 : Number.POSITIVE_INFINITY;
  let max = includeZero ? 0 : Number.NEGATIVE_INFINITY;
  for (let i = 0; i < values.length; i++) {
    const v = values[i]!;
    if (!Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  if (!(min <= max)) {
    min = 0;
    max = 1;
  }
  if (max - min <= 1e-12 * Math.max(1, Math.abs(min))) max = min + Math.max(1, Math.abs(min));
  const step = niceStep(max - min, count);
  // A value within rounding of a tick (v = 1.0000000002) does not open a new interval.
  const slack = step * 1e-9;
  // + 0 turns −0 (a range ending at a negative zero) into 0.
  return {
    min: Math.floor((min + slack) / step) * step + 0,
    max: Math.ceil((max - slack) / step) * step + 0,
    step,
  };
}

/** The ticks of a range, min to max inclusive, without rounding noise (0.30000000000000004). */
export function axisTicks(range: AxisRange): number[] {
  const out: number[] = [];
  const count = Math.round((range.max - range.min) / range.step);
  const decimals = Math.max(0, -Math.floor(Math.log10(range.step)) + 1);
  for (let i = 0; i <= count; i++) out.push(Number((range.min + i * range.step).toFixed(decimals)));
  return out;
}

/** A tick label: at most 4 significant digits, no trailing zeros, "−" for minus. */
export function tickLabel(value: number): string {
  if (value === 0) return "0";
  const text = Math.abs(value) >= 1e5 || Math.abs(value) < 1e-3 ? value.toExponential(1) : String(value);
  return text.replace(/^-/, "−");
}

/** One line of a plot: its samples (drawn as a polyline in data order), legend label and stroke. */
export interface PlotSeries {
  /** x and y of each sample (same length, at least 1). */
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  /** The legend entry (a legend is drawn when more than one series has one). */
  label?: string;
  /** Stroke colour; default seriesColor of the series' index. */
  color?: string;
  /** SVG stroke-dasharray, e.g. "4 3"; default solid. */
  dash?: string;
}

/** What one plot shows: a title, the axis labels, the series and, optionally, fixed axis ranges. */
export interface PlotSpec {
  title: string;
  xLabel: string;
  yLabel: string;
  series: PlotSeries[];
  /** Fixed axis ranges; default nice ranges around the data (x not forced to include 0). */
  xRange?: AxisRange;
  yRange?: AxisRange;
}

/** A rectangle in view pixels. */
export interface PlotRect {
  left: number;
  top: number;
  width: number;
  height: number;
}

/** The plot's shapes and its frame: the data rectangle (inside the margins) and axis ranges. */
export interface PlotLayout extends PlotFrame {
  shapes: Shape[];
}

/** Space around the data rectangle for the title, tick labels and axis labels (pixels). */
export interface PlotMargin {
  left: number;
  right: number;
  top: number;
  bottom: number;
}

/** The report figures' margins: room for a title line, a y label above the axis and an x label. */
export const PLOT_MARGIN: Readonly<PlotMargin> = { left: 62, right: 16, top: 44, bottom: 40 };

/** How plotShapes lays a plot out in its rectangle. */
export interface PlotStyle {
  /** Default PLOT_MARGIN. A compact plot (the studio's) passes smaller ones and empty labels. */
  margin?: PlotMargin;
}
const TEXT_COLOR = "#222222";
const AXIS_COLOR = "#444444";

/**
 * The shapes of one plot inside `rect` (several plots can share a Drawing): a frame, ticks with
 * labels on both axes, a light zero line, the series as polylines, the title, axis labels and a
 * legend (top left, inside the frame) when more than one series is labelled. An empty title or
 * axis label draws nothing.
 */
export function plotShapes(spec: PlotSpec, rect: PlotRect, style: PlotStyle = {}): PlotLayout {
  const margin = style.margin ?? PLOT_MARGIN;
  if (spec.series.length === 0) throw new AnimlabInputError("series", spec.series, "at least one series");
  spec.series.forEach((s, index) => {
    if (s.x.length !== s.y.length || s.x.length === 0) {
      throw new AnimlabInputError(
        `series[${index}]`,
        `${s.x.length} x, ${s.y.length} y`,
        "as many x as y values, at least one",
      );
    }
  });
  const all = (key: "x" | "y") => {
    const values: number[] = [];
    for (const s of spec.series) for (let i = 0; i < s[key].length; i++) values.push(s[key][i]!);
    return values;
  };
  const xRange = spec.xRange ?? niceRange(all("x"), 6, false);
  const yRange = spec.yRange ?? niceRange(all("y"), 5, true);
  const plot = {
    left: rect.left + margin.left,
    right: rect.left + rect.width - margin.right,
    top: rect.top + margin.top,
    bottom: rect.top + rect.height - margin.bottom,
  };
  const frame: PlotFrame = { plot, xRange, yRange };
  const px = (x: number) => plotPixelX(frame, x);
  const py = (y: number) => plotPixelY(frame, y);
  const shapes: Shape[] = [];
  const line = (points: number[], stroke: string, strokeWidth: number, dash?: string, tag?: string) =>
    shapes.push({
      type: "polyline",
      role: "control-polygon",
      points,
      closed: false,
      stroke,
      strokeWidth,
      ...(dash ? { dash } : {}),
      ...(tag ? { tag } : {}),
    });
  const text = (x: number, y: number, value: string, size: number, anchor: "start" | "middle" | "end") => {
    if (value !== "")
      shapes.push({ type: "text", role: "label", x, y, text: value, size, fill: TEXT_COLOR, anchor });
  };

  for (const tick of axisTicks(yRange)) {
    const y = py(tick);
    line([plot.left - 4, y, plot.left, y], AXIS_COLOR, 1);
    text(plot.left - 7, y + 4, tickLabel(tick), 11, "end");
  }
  for (const tick of axisTicks(xRange)) {
    const x = px(tick);
    line([x, plot.bottom, x, plot.bottom + 4], AXIS_COLOR, 1);
    text(x, plot.bottom + 16, tickLabel(tick), 11, "middle");
  }
  if (yRange.min < 0 && yRange.max > 0) line([plot.left, py(0), plot.right, py(0)], GUIDE_COLOR, 1, "3 3");
  line(
    [
      plot.left,
      plot.top,
      plot.right,
      plot.top,
      plot.right,
      plot.bottom,
      plot.left,
      plot.bottom,
      plot.left,
      plot.top,
    ],
    AXIS_COLOR,
    1,
    undefined,
    "axes",
  );
  spec.series.forEach((s, index) => {
    const points: number[] = [];
    for (let i = 0; i < s.x.length; i++) points.push(px(s.x[i]!), py(s.y[i]!));
    shapes.push({
      type: "polyline",
      role: "curve",
      points,
      closed: false,
      stroke: s.color ?? seriesColor(index),
      strokeWidth: 2,
      ...(s.dash ? { dash: s.dash } : {}),
      tag: s.label ?? `series ${index}`,
    });
  });
  text(plot.left, rect.top + 18, spec.title, 13, "start");
  text((plot.left + plot.right) / 2, plot.bottom + 33, spec.xLabel, 12, "middle");
  text(rect.left + 4, plot.top - 8, spec.yLabel, 11, "start");
  const labelled = spec.series.filter((s) => s.label);
  if (labelled.length > 1) {
    spec.series.forEach((s, index) => {
      if (!s.label) return;
      const y = plot.top + 14 + 16 * index;
      shapes.push({
        type: "polyline",
        role: "legend",
        points: [plot.left + 10, y - 4, plot.left + 34, y - 4],
        closed: false,
        stroke: s.color ?? seriesColor(index),
        strokeWidth: 2.5,
        ...(s.dash ? { dash: s.dash } : {}),
        tag: s.label,
      });
      shapes.push({
        type: "text",
        role: "legend",
        x: plot.left + 40,
        y,
        text: s.label,
        size: 11,
        fill: TEXT_COLOR,
      });
    });
  }
  return { shapes, xRange, yRange, plot };
}

/** A picture of stacked plots (plotDrawing), with each plot's axis ranges and frame. */
export interface PlotDrawing extends Drawing {
  /** The axis ranges of each plot, top to bottom. */
  axes: { x: AxisRange; y: AxisRange }[];
  /** Each plot's frame (data rectangle and ranges), top to bottom: for pointer interaction. */
  frames: PlotFrame[];
}

/**
 * Plots stacked top to bottom in one picture of `width` × (`panelHeight` · plots) pixels: the
 * s(t), v(t), a(t) figure of a speed profile, or a single plot.
 */
export function plotDrawing(
  plots: PlotSpec[],
  options: { width?: number; panelHeight?: number; background?: string; margin?: PlotMargin } = {},
): PlotDrawing {
  const width = options.width ?? 640;
  const panelHeight = options.panelHeight ?? 200;
  if (plots.length === 0) throw new AnimlabInputError("plots", plots, "at least one plot");
  const shapes: Shape[] = [];
  const axes: { x: AxisRange; y: AxisRange }[] = [];
  const frames: PlotFrame[] = [];
  const style: PlotStyle = options.margin ? { margin: options.margin } : {};
  plots.forEach((spec, index) => {
    const layout = plotShapes(spec, { left: 0, top: index * panelHeight, width, height: panelHeight }, style);
    shapes.push(...layout.shapes);
    axes.push({ x: layout.xRange, y: layout.yRange });
    frames.push({ plot: layout.plot, xRange: layout.xRange, yRange: layout.yRange });
  });
  return {
    width,
    height: panelHeight * plots.length,
    background: options.background ?? "#ffffff",
    shapes,
    axes,
    frames,
  };
}
