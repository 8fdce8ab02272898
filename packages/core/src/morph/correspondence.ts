import { AnimlabInputError } from "../errors.js";
import { cyclicCorrelation } from "./fft.js";
import { vertexCentroid } from "./polygon.js";

/**
 * A 2D outline as the morph works on it: its points, flat, and the indices of its feature points
 * (the points a correspondence or the feature-spline method keeps).
 */
export interface Outline {
  /** Flat [x0, y0, x1, y1, ...]. */
  xy: Float64Array;
  /** Indices of feature points, ascending. */
  features: number[];
}

/**
 * Resamples an outline to `count` points spaced evenly along its length, keeping every feature
 * point (and, for an open polyline, both ends) as a sample. The samples left after the kept
 * points are shared among the arcs between them in proportion to their lengths (largest
 * remainders first), and placed at equal arc-length steps inside each arc.
 */
export function resampleOutline(outline: Outline, closed: boolean, count: number): Outline {
  const { xy } = outline;
  const n = xy.length / 2;
  const kept = [...new Set(outline.features.filter((f) => f >= 0 && f < n))].sort((a, b) => a - b);
  if (!closed) {
    if (kept[0] !== 0) kept.unshift(0);
    if (kept[kept.length - 1] !== n - 1) kept.push(n - 1);
  } else if (kept.length === 0) kept.push(0);
  if (count < kept.length) {
    throw new AnimlabInputError("samples", count, `at least the ${kept.length} feature points kept`);
  }
  const arcs = closed ? kept.length : kept.length - 1;
  const arcLengths = new Float64Array(arcs);
  for (let a = 0; a < arcs; a++) {
    const from = kept[a]!;
    const to = a + 1 < kept.length ? kept[a + 1]! : kept[0]! + n;
    for (let i = from; i < to; i++) {
      const p = i % n;
      const q = (i + 1) % n;
      arcLengths[a]! += Math.hypot(xy[2 * q]! - xy[2 * p]!, xy[2 * q + 1]! - xy[2 * p + 1]!);
    }
  }
  const total = arcLengths.reduce((s, v) => s + v, 0);
  const free = count - (closed ? kept.length : kept.length);
  const shares = Array.from(arcLengths, (l) => (total > 0 ? (free * l) / total : free / arcs));
  const allotted = shares.map(Math.floor);
  let left = free - allotted.reduce((s, v) => s + v, 0);
  const order = shares
    .map((s, i) => [s - Math.floor(s), i] as const)
    .sort((x, y) => y[0] - x[0] || x[1] - y[1]);
  for (let k = 0; left > 0; k = (k + 1) % order.length, left--) allotted[order[k]![1]]!++;
  const out = new Float64Array(count * 2);
  const features: number[] = [];
  let w = 0;
  for (let a = 0; a < arcs; a++) {
    const from = kept[a]!;
    const to = a + 1 < kept.length ? kept[a + 1]! : kept[0]! + n;
    features.push(w);
    out[2 * w] = xy[2 * from]!;
    out[2 * w + 1] = xy[2 * from + 1]!;
    w++;
    const inside = allotted[a]!;
    // Walk the arc placing `inside` samples at lengths L * j / (inside + 1).
    let i = from;
    let travelled = 0;
    for (let j = 1; j <= inside; j++) {
      const target = (arcLengths[a]! * j) / (inside + 1);
      for (;;) {
        const p = i % n;
        const q = (i + 1) % n;
        const length = Math.hypot(xy[2 * q]! - xy[2 * p]!, xy[2 * q + 1]! - xy[2 * p + 1]!);
        if (travelled + length >= target || i + 1 >= to) {
          const x = length > 0 ? (target - travelled) / length : 0;
          out[2 * w] = xy[2 * p]! + x * (xy[2 * q]! - xy[2 * p]!);
          out[2 * w + 1] = xy[2 * p + 1]! + x * (xy[2 * q + 1]! - xy[2 * p + 1]!);
          w++;
          break;
        }
        travelled += length;
        i++;
      }
    }
  }
  if (!closed) {
    features.push(w);
    out[2 * w] = xy[2 * (n - 1)]!;
    out[2 * w + 1] = xy[2 * (n - 1) + 1]!;
  }
  return { xy: out, features };
}

/**
 * The best match of a closed outline B to A found by bestCyclicAlignment: B's start point (offset),
 * its direction (reversed) and the remaining squared distance (cost).
 */
export interface CyclicAlignment {
  /** B's point (k + i) mod n (or, reversed, (k - i) mod n) matches A's point i. */
  offset: number;
  /** B runs the other way round: its point (k − i) mod n matches A's point i. */
  reversed: boolean;
  /** sum_i |(a_i - centroid A) - (b_match(i) - centroid B)|^2 of the chosen alignment. */
  cost: number;
}

/**
 * The start point and direction of closed outline B that best match A (same point count):
 * the cyclic offset k (and reversal) minimising
 *
 *   C(k) = sum_i |a_i - b_(i+k)|^2 = sum |a_i|^2 + sum |b_i|^2 - 2 Re sum_i conj(a_i) b_(i+k)
 *
 * over centred points, so it maximises the cyclic cross-correlation, computed for every k at
 * once by FFT: O(n log n) for all n offsets and both directions (flubber tries each offset in
 * turn, O(n^2)). Ties go to the smallest offset, forward before reversed.
 */
export function bestCyclicAlignment(a: Float64Array, b: Float64Array, allowReverse = true): CyclicAlignment {
  const n = a.length / 2;
  const centred = (xy: Float64Array) => {
    const [cx, cy] = vertexCentroid(xy);
    const out = new Float64Array(xy.length);
    for (let i = 0; i < n; i++) {
      out[2 * i] = xy[2 * i]! - cx;
      out[2 * i + 1] = xy[2 * i + 1]! - cy;
    }
    return out;
  };
  const ca = centred(a);
  const cb = centred(b);
  let energy = 0;
  for (let i = 0; i < 2 * n; i++) energy += ca[i]! * ca[i]! + cb[i]! * cb[i]!;
  let best: CyclicAlignment = { offset: 0, reversed: false, cost: Number.POSITIVE_INFINITY };
  const consider = (correlation: Float64Array, reversed: boolean) => {
    for (let k = 0; k < n; k++) {
      const cost = energy - 2 * correlation[k]!;
      // Reversed, a_i meets r_(i+k) = b_(-(i+k) mod n): stored as offset -k so that the match
      // of a_i is b_((offset - i) mod n).
      if (cost < best.cost - 1e-12 * energy)
        best = { offset: reversed ? (n - k) % n : k, reversed, cost: Math.max(0, cost) };
    }
  };
  consider(cyclicCorrelation(ca, cb), false);
  if (allowReverse) {
    const reversed = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) {
      reversed[2 * i] = cb[2 * ((n - i) % n)]!;
      reversed[2 * i + 1] = cb[2 * ((n - i) % n) + 1]!;
    }
    consider(cyclicCorrelation(ca, reversed), true);
  }
  return best;
}

/** B's points in the order of an alignment: out_i = b_((k + i) mod n), or b_((k - i) mod n) reversed. */
export function applyAlignment(b: Outline, alignment: { offset: number; reversed: boolean }): Outline {
  const n = b.xy.length / 2;
  const { offset, reversed } = alignment;
  const source = (i: number) => (reversed ? (((offset - i) % n) + n) % n : (offset + i) % n);
  const xy = new Float64Array(2 * n);
  const inverse = new Map<number, number>();
  for (let i = 0; i < n; i++) {
    const j = source(i);
    xy[2 * i] = b.xy[2 * j]!;
    xy[2 * i + 1] = b.xy[2 * j + 1]!;
    inverse.set(j, i);
  }
  const features = b.features.map((f) => inverse.get(f)!).sort((x, y) => x - y);
  return { xy, features };
}
