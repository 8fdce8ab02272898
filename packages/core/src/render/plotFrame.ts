/**
 * Where a plot's data sit on the page: the data rectangle (inside the margins for labels) and
 * the axis ranges mapped onto it. plotShapes draws with these maps, and an interactive view
 * (the studio's hover crosshair, click to seek) inverts them, so a pointer and a drawn point
 * agree exactly. The maps are linear (y up on the page):
 *
 *   px = left + (x − xMin) / (xMax − xMin) · (right − left)
 *   py = bottom − (y − yMin) / (yMax − yMin) · (bottom − top)
 *
 * and their inverses
 *
 *   x = xMin + (px − left) / (right − left) · (xMax − xMin)
 *   y = yMin + (bottom − py) / (bottom − top) · (yMax − yMin).
 */

/** An axis range rounded out to whole ticks: min and max are multiples of step. */
export interface AxisRange {
  min: number;
  max: number;
  step: number;
}

/** A plot's data rectangle in view pixels and the axis ranges drawn on it. */
export interface PlotFrame {
  plot: { left: number; right: number; top: number; bottom: number };
  xRange: AxisRange;
  yRange: AxisRange;
}

/** The page x of data x. */
export function plotPixelX(frame: PlotFrame, x: number): number {
  const { plot, xRange } = frame;
  return plot.left + ((x - xRange.min) / (xRange.max - xRange.min)) * (plot.right - plot.left);
}

/** The page y of data y (larger y is higher on the page). */
export function plotPixelY(frame: PlotFrame, y: number): number {
  const { plot, yRange } = frame;
  return plot.bottom - ((y - yRange.min) / (yRange.max - yRange.min)) * (plot.bottom - plot.top);
}

/** The data x under page x (not clamped: outside the rectangle it extrapolates). */
export function plotDataX(frame: PlotFrame, px: number): number {
  const { plot, xRange } = frame;
  return xRange.min + ((px - plot.left) / (plot.right - plot.left)) * (xRange.max - xRange.min);
}

/** The data y under page y (not clamped). */
export function plotDataY(frame: PlotFrame, py: number): number {
  const { plot, yRange } = frame;
  return yRange.min + ((plot.bottom - py) / (plot.bottom - plot.top)) * (yRange.max - yRange.min);
}
