import type { InversionStep } from "./inversionTrace.js";

/**
 * One segment's arc-length function A(u) = ∫₀ᵘ |Q′(v)| dv, as the inversion solvers need it:
 * the speed |Q′(u)| and the integral of the speed between two parameters (u0 ≤ u1).
 * ArcLengthParameterization passes one reusable object per curve (no allocation per query).
 */
export interface SegmentArcLength {
  /** |Q′(u)|. */
  speed(u: number): number;
  /** ∫ |Q′(v)| dv over [u0, u1], u0 ≤ u1, to the caller's tolerance. */
  integral(u0: number, u1: number): number;
}

/** Iteration cap of both solvers (a bisection gains one bit per step: 64 exhaust a double). */
export const MAX_INVERSION_ITERATIONS = 64;

/**
 * Solves A(u) = target on the bracket [lo, hi], where A(lo) = sLo and A(hi) = sHi, by
 * safeguarded Newton–bisection (Press et al., Numerical Recipes, 3rd ed., §9.4, "rtsafe"):
 *
 *   u ← u − (A(u) − target) / |Q′(u)|     (Newton: A′(u) = |Q′(u)|)
 *
 * taken when it stays inside the bracket, a halving of the bracket otherwise; the bracket
 * shrinks every iteration. A at each new iterate is the previous value plus the integral
 * between the two iterates, so no iterate integrates from the segment's start. It stops when
 * |A(u) − target| ≤ `stop`, then takes one more Newton step if it is tiny (≤ 1e-6 in u), which
 * takes the residual to rounding level (quadratic convergence). The first iterate is the
 * linear interpolation of the bracket. `steps`, if given, records every iterate and its
 * residual (the Explain panel's trace).
 */
export function invertByNewton(
  arc: SegmentArcLength,
  target: number,
  lo: number,
  hi: number,
  sLo: number,
  sHi: number,
  stop: number,
  steps?: InversionStep[],
): number {
  if (sHi - sLo <= 0) {
    steps?.push({ kind: "start", u: lo, residual: sLo - target });
    return lo;
  }
  let u = lo + ((target - sLo) / (sHi - sLo)) * (hi - lo);
  let a = sLo + arc.integral(lo, u);
  steps?.push({ kind: "start", u, residual: a - target });
  for (let iteration = 0; iteration < MAX_INVERSION_ITERATIONS; iteration++) {
    const f = a - target;
    const v = arc.speed(u);
    if (Math.abs(f) <= stop) {
      // Converged: one last Newton step, taken only when it is tiny (near a zero of the speed
      // f / v is no longer a good step).
      const step = v > 0 ? f / v : 0;
      if (Math.abs(step) <= 1e-6 && u - step >= lo && u - step <= hi) {
        const polished = u - step;
        if (steps !== undefined) {
          // Not part of the solve: A at the polished u, for the trace's last line.
          const aPolished = polished > u ? a + arc.integral(u, polished) : a - arc.integral(polished, u);
          steps.push({ kind: "polish", u: polished, residual: aPolished - target });
        }
        u = polished;
      }
      break;
    }
    if (f < 0) lo = u;
    else hi = u;
    if (hi - lo <= Number.EPSILON * 4) break;
    let next = v > 0 ? u - f / v : Number.NaN;
    const newtonInside = next > lo && next < hi;
    if (!newtonInside) next = (lo + hi) / 2;
    a += next > u ? arc.integral(u, next) : -arc.integral(next, u);
    u = next;
    steps?.push({ kind: newtonInside ? "newton" : "bisection", u, residual: a - target });
  }
  return u;
}

/**
 * The course's method (lab 4, "弧长参数化": 二分法): solves A(u) = target on [0, 1] (A(0) = 0)
 * by halving the bracket until |A(u) − target| ≤ `stop` or the bracket is a few ulps wide:
 *
 *   u = (lo + hi) / 2;  A(u) < target ? lo = u : hi = u.
 *
 * A(u) is A(lo) plus the integral over [lo, u]. One bit per step, so `stop` should sit well
 * inside the wanted tolerance (ArcLengthParameterization uses 1/1000 of it). `steps`, if
 * given, records every midpoint and its residual.
 */
export function invertByBisection(
  arc: SegmentArcLength,
  target: number,
  stop: number,
  steps?: InversionStep[],
): number {
  let lo = 0;
  let hi = 1;
  let aLo = 0;
  let u = 0.5;
  for (let iteration = 0; iteration < MAX_INVERSION_ITERATIONS; iteration++) {
    u = (lo + hi) / 2;
    const a = aLo + arc.integral(lo, u);
    const f = a - target;
    steps?.push({ kind: "bisection", u, residual: f });
    if (Math.abs(f) <= stop || hi - lo <= Number.EPSILON * 4) break;
    if (f < 0) {
      lo = u;
      aLo = a;
    } else hi = u;
  }
  return u;
}
