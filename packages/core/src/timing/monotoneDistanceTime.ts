import { AnimlabInputError } from "../errors.js";
import type { DistanceTimeFunction, DistanceTimeKey } from "./distanceTime.js";

/**
 * A drawn distance–time curve that never runs backwards: the monotone piecewise cubic Hermite
 * interpolant of (t, s) keys by Fritsch and Carlson ("Monotone piecewise cubic interpolation",
 * SIAM J. Numer. Anal. 17(2), 1980), with the slopes of Fritsch and Butland (1984) as in
 * Moler's pchip (Numerical Computing with MATLAB, §3.4):
 *
 *   δ_k = (s_{k+1} − s_k) / h_k,  h_k = t_{k+1} − t_k;
 *   interior slope d_k = 0 when δ_{k−1} δ_k ≤ 0, else the weighted harmonic mean
 *     (w1 + w2) / (w1/δ_{k−1} + w2/δ_k), w1 = 2h_k + h_{k−1}, w2 = h_k + 2h_{k−1};
 *   end slopes by the one-sided three-point formula, set to 0 if its sign differs from δ and
 *   to 3δ if it exceeds it where the data turn.
 *
 * On every interval the Hermite cubic with these slopes stays between its end values, so for
 * keys with non-decreasing s the distance s(t) is non-decreasing: an object driven by it never
 * reverses, which a Cardinal spline through the same keys (VelocityCurve) cannot promise. The
 * curve is C¹; v = s′(t) and a = s″(t) are its exact derivatives.
 */
export class MonotoneDistanceTime implements DistanceTimeFunction {
  readonly keys: readonly DistanceTimeKey[];
  private readonly times: Float64Array;
  private readonly values: Float64Array;
  private readonly slopes: Float64Array;

  constructor(keys: readonly DistanceTimeKey[]) {
    if (!Array.isArray(keys) || keys.length < 2)
      throw new AnimlabInputError("keys", keys, "an array of at least 2 (t, s) keys");
    keys.forEach((key, i) => {
      for (const name of ["t", "s"] as const) {
        const value = key?.[name];
        if (typeof value !== "number" || !Number.isFinite(value) || value < 0 || value > 1)
          throw new AnimlabInputError(`keys[${i}].${name}`, value, "a finite number in [0, 1]");
      }
      if (i > 0 && !(key.t > keys[i - 1]!.t))
        throw new AnimlabInputError(
          `keys[${i}].t`,
          key.t,
          `greater than keys[${i - 1}].t (${keys[i - 1]!.t})`,
        );
    });
    if (keys[0]!.t !== 0)
      throw new AnimlabInputError("keys[0].t", keys[0]!.t, "0 (the curve starts at time 0)");
    const last = keys.length - 1;
    if (keys[last]!.t !== 1)
      throw new AnimlabInputError(`keys[${last}].t`, keys[last]!.t, "1 (the curve ends at the end time)");
    this.keys = keys.map((k) => ({ t: k.t, s: k.s }));
    this.times = Float64Array.from(keys, (k) => k.t);
    this.values = Float64Array.from(keys, (k) => k.s);
    this.slopes = pchipSlopes(this.times, this.values);
  }

  /** s(t), t clamped to [0, 1]. */
  distance(t: number): number {
    const { x, s0, s1, m0, m1 } = this.locate(t);
    // Cubic Hermite basis: h00 = 2x³ − 3x² + 1, h10 = x³ − 2x² + x, h01 = −2x³ + 3x², h11 = x³ − x².
    const x2 = x * x;
    const x3 = x2 * x;
    return (2 * x3 - 3 * x2 + 1) * s0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * s1 + (x3 - x2) * m1;
  }

  /** v(t) = s′(t). */
  velocity(t: number): number {
    const { h, x, s0, s1, m0, m1 } = this.locate(t);
    const x2 = x * x;
    return ((6 * x2 - 6 * x) * (s0 - s1) + (3 * x2 - 4 * x + 1) * m0 + (3 * x2 - 2 * x) * m1) / h;
  }

  /** a(t) = s″(t) (jumps at the keys: the curve is C¹). */
  acceleration(t: number): number {
    const { h, x, s0, s1, m0, m1 } = this.locate(t);
    return ((12 * x - 6) * (s0 - s1) + (6 * x - 4) * m0 + (6 * x - 2) * m1) / (h * h);
  }

  /**
   * The Hermite data of t's interval: its width h, t's place x in [0, 1] within it, the end
   * values and the end slopes scaled to the interval (m = d h). Reused object (no allocation).
   */
  private locate(t: number): { h: number; x: number; s0: number; s1: number; m0: number; m1: number } {
    const k = this.interval(t);
    const h = this.times[k + 1]! - this.times[k]!;
    const local = this.local;
    local.h = h;
    local.x = (clamp01(t) - this.times[k]!) / h;
    local.s0 = this.values[k]!;
    local.s1 = this.values[k + 1]!;
    local.m0 = this.slopes[k]! * h;
    local.m1 = this.slopes[k + 1]! * h;
    return local;
  }

  private readonly local = { h: 0, x: 0, s0: 0, s1: 0, m0: 0, m1: 0 };

  /** The key interval containing t (binary search; t clamped). */
  private interval(t: number): number {
    const times = this.times;
    let lo = 0;
    let hi = times.length - 2;
    const x = clamp01(t);
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid]! <= x) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }
}

function clamp01(x: number): number {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}

/** The Fritsch–Butland / pchip slopes at the keys (see MonotoneDistanceTime). */
export function pchipSlopes(t: Float64Array, s: Float64Array): Float64Array {
  const n = t.length;
  const d = new Float64Array(n);
  const h = new Float64Array(n - 1);
  const delta = new Float64Array(n - 1);
  for (let k = 0; k < n - 1; k++) {
    h[k] = t[k + 1]! - t[k]!;
    delta[k] = (s[k + 1]! - s[k]!) / h[k]!;
  }
  if (n === 2) {
    d[0] = delta[0]!;
    d[1] = delta[0]!;
    return d;
  }
  for (let k = 1; k < n - 1; k++) {
    const a = delta[k - 1]!;
    const b = delta[k]!;
    if (a * b <= 0) d[k] = 0;
    else {
      const w1 = 2 * h[k]! + h[k - 1]!;
      const w2 = h[k]! + 2 * h[k - 1]!;
      d[k] = (w1 + w2) / (w1 / a + w2 / b);
    }
  }
  d[0] = endSlope(h[0]!, h[1]!, delta[0]!, delta[1]!);
  d[n - 1] = endSlope(h[n - 2]!, h[n - 3]!, delta[n - 2]!, delta[n - 3]!);
  return d;
}

/** One-sided three-point end slope, shape-preserving (Moler, pchip). */
function endSlope(h0: number, h1: number, del0: number, del1: number): number {
  let d = ((2 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (Math.sign(d) !== Math.sign(del0)) d = 0;
  else if (Math.sign(del0) !== Math.sign(del1) && Math.abs(d) > Math.abs(3 * del0)) d = 3 * del0;
  return d;
}
