/**
 * Axis scales for the speed graphs (presentation only: pixels from values and back).
 * `map` takes a value of [domainMin, domainMax] to a pixel of [rangeStart, rangeEnd];
 * a vertical axis has rangeStart below rangeEnd on screen (y grows downwards).
 */
export class LinearScale {
  constructor(
    readonly domainMin: number,
    readonly domainMax: number,
    readonly rangeStart: number,
    readonly rangeEnd: number,
  ) {}

  map(value: number): number {
    const span = this.domainMax - this.domainMin;
    const f = span === 0 ? 0.5 : (value - this.domainMin) / span;
    return this.rangeStart + f * (this.rangeEnd - this.rangeStart);
  }

  invert(pixel: number): number {
    const span = this.rangeEnd - this.rangeStart;
    const f = span === 0 ? 0 : (pixel - this.rangeStart) / span;
    return this.domainMin + f * (this.domainMax - this.domainMin);
  }
}

/** A round step (1, 2 or 5 times a power of ten) giving about `count` intervals over `span`. */
export function niceStep(span: number, count: number): number {
  if (!(span > 0) || !Number.isFinite(span)) return 1;
  const raw = span / Math.max(1, count);
  const power = 10 ** Math.floor(Math.log10(raw));
  const fraction = raw / power;
  const nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * power;
}

/** The value range to plot `values` in: rounded out to whole ticks, always including 0. */
export function niceRange(values: ArrayLike<number>, count = 4): { min: number; max: number; step: number } {
  let min = 0;
  let max = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i]!;
    if (!Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  if (max - min < 1e-12) max = min + 1;
  const step = niceStep(max - min, count);
  // A value within rounding of a tick (e.g. v = 1.0000000002) does not open a new interval.
  const slack = step * 1e-9;
  return { min: Math.floor((min + slack) / step) * step, max: Math.ceil((max - slack) / step) * step, step };
}

/** The ticks from min to max (inclusive) in steps of `step`, without rounding noise. */
export function ticks(min: number, max: number, step: number): number[] {
  const out: number[] = [];
  const count = Math.round((max - min) / step);
  const decimals = Math.max(0, -Math.floor(Math.log10(step)) + 1);
  for (let i = 0; i <= count; i++) out.push(Number((min + i * step).toFixed(decimals)));
  return out;
}

/** "x0,y0 x1,y1 ..." for an SVG polyline, at 0.01 px. */
export function polylinePoints(xs: ArrayLike<number>, ys: ArrayLike<number>): string {
  const parts: string[] = [];
  for (let i = 0; i < xs.length; i++) parts.push(`${round2(xs[i]!)},${round2(ys[i]!)}`);
  return parts.join(" ");
}

function round2(value: number): number {
  const rounded = Math.round(value * 100) / 100;
  return Object.is(rounded, -0) ? 0 : rounded;
}
