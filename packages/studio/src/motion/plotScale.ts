import { axisTicks } from "@animlab/core";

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

/**
 * Round steps, ranges rounded out to whole ticks and the ticks themselves come from core's plot
 * module (the figures `animlab figures` draws use the same), so the studio's graphs and the
 * report's plots choose the same axes.
 */
export { niceRange, niceStep } from "@animlab/core";

/** The ticks from min to max (inclusive) in steps of `step`, without rounding noise. */
export function ticks(min: number, max: number, step: number): number[] {
  return axisTicks({ min, max, step });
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
