/**
 * The lines of a square grid of step `step` (scene units) over the visible range of a 2D view,
 * and the multiples of it that carry a label, for the studio's optional grid and axes.
 */
export interface GridLines {
  /** The step between drawn lines: `step`, or a multiple of it when `step` would draw too many. */
  readonly step: number;
  /** The x of every vertical line within [minX, maxX], increasing (multiples of `step`). */
  readonly xs: number[];
  /** The y of every horizontal line within [minY, maxY], increasing. */
  readonly ys: number[];
  /** The labelled lines: every multiple of this (a multiple of `step`) gets its value written. */
  readonly labelStep: number;
}

/** A visible range in scene coordinates. */
export interface GridRange {
  readonly minX: number;
  readonly maxX: number;
  readonly minY: number;
  readonly maxY: number;
}

/**
 * The smallest "nice" number 1, 2 or 5 × 10^k that is ≥ `value` (> 0): the tick steps of
 * plotting programs (Heckbert, "Nice numbers for graph labels", Graphics Gems, 1990).
 */
export function niceStepAtLeast(value: number): number {
  if (!(value > 0) || !Number.isFinite(value)) throw new RangeError(`niceStepAtLeast: ${value} is not > 0`);
  const power = 10 ** Math.floor(Math.log10(value));
  for (const factor of [1, 2, 5, 10]) {
    const candidate = factor * power;
    // A relative tolerance absorbs 10^k's rounding (log10 of 1000 may give 2.9999…).
    if (candidate >= value * (1 - 1e-12)) return candidate;
  }
  return 10 * power;
}

/**
 * The grid lines of step `step` over `range`: lines at every multiple k · step inside the
 * range. If that would be more than `maxLines` lines along the longer side, the step grows to
 * step · n with n the smallest of 1, 2, 5, 10, 20, … that fits (the grid stays a subset of the
 * multiples of `step`, so snapped points stay on drawn lines). Labels go on every multiple of
 * `labelStep`, the first step · n (n nice) giving at most `maxLabels` labels along the longer side.
 */
export function gridLines(range: GridRange, step: number, maxLines = 80, maxLabels = 8): GridLines {
  if (!(step > 0) || !Number.isFinite(step)) throw new RangeError(`gridLines: step ${step} is not > 0`);
  const span = Math.max(range.maxX - range.minX, range.maxY - range.minY, 0);
  const drawn = step * niceStepAtLeast(Math.max(1, span / step / maxLines));
  const labelStep = step * niceStepAtLeast(Math.max(1, span / step / maxLabels));
  return {
    step: drawn,
    xs: multiplesWithin(range.minX, range.maxX, drawn, step),
    ys: multiplesWithin(range.minY, range.maxY, drawn, step),
    labelStep: Math.max(labelStep, drawn),
  };
}

/** The multiples k · `spacing` in [min, max], rounded onto the grid of `unit` (see snapToGrid). */
function multiplesWithin(min: number, max: number, spacing: number, unit: number): number[] {
  const values: number[] = [];
  if (!(min <= max)) return values;
  const first = Math.ceil(min / spacing);
  const last = Math.floor(max / spacing);
  for (let k = first; k <= last; k++) values.push(snapToGrid(k * spacing, unit));
  return values;
}

/** The decimals of a step written in decimal (0.25 → 2, 20 → 0; at most 12). */
function decimalsOf(step: number): number {
  for (let decimals = 0; decimals < 12; decimals++) {
    const scaled = step * 10 ** decimals;
    if (Math.abs(scaled - Math.round(scaled)) <= 1e-9 * Math.max(1, Math.abs(scaled))) return decimals;
  }
  return 12;
}

/**
 * The nearest multiple of `step` to `value`: round(value / step) · step, written with the
 * decimals of `step` so that a step of 0.1 gives 0.3, not 0.30000000000000004.
 */
export function snapToGrid(value: number, step: number): number {
  if (!(step > 0) || !Number.isFinite(step)) throw new RangeError(`snapToGrid: step ${step} is not > 0`);
  const multiple = Math.round(value / step) * step;
  const snapped = Number(multiple.toFixed(decimalsOf(step)));
  return snapped === 0 ? 0 : snapped; // no −0
}
