import { requireNumberInRange } from "../errors.js";

/**
 * The Cardinal spline basis matrix M(tau) of the course guide (section 2.1):
 *
 *   P(u) = [u^3 u^2 u 1] M(tau) [P(i-1) P(i) P(i+1) P(i+2)]^T,  u in [0, 1],
 *
 *   M(tau) = [ [ -tau, 2 - tau,   tau - 2,  tau ],
 *              [ 2tau, tau - 3, 3 - 2 tau, -tau ],
 *              [ -tau,       0,       tau,    0 ],
 *              [    0,       1,         0,    0 ] ]
 *
 * It is the Hermite matrix times the map from the four control points to
 * (P(i), P(i+1), tau (P(i+1) - P(i-1)), tau (P(i+2) - P(i))); see docs/math/cardinal.md for the
 * derivation. tau = 0.5 gives the Catmull-Rom matrix; tau = 0 gives straight segments.
 *
 * Returned row-major as 16 numbers, in the same order as the course's `m[0..15]`.
 */
export function cardinalMatrix(tau: number, out: Float64Array = new Float64Array(16)): Float64Array {
  requireNumberInRange("tension", tau, 0, 1);
  // Row 0: coefficients of u^3.
  out[0] = -tau;
  out[1] = 2 - tau;
  out[2] = tau - 2;
  out[3] = tau;
  // Row 1: coefficients of u^2.
  out[4] = 2 * tau;
  out[5] = tau - 3;
  out[6] = 3 - 2 * tau;
  out[7] = -tau;
  // Row 2: coefficients of u (the tangent at u = 0 is tau (P(i+1) - P(i-1))).
  out[8] = -tau;
  out[9] = 0;
  out[10] = tau;
  out[11] = 0;
  // Row 3: the constant term, P(i).
  out[12] = 0;
  out[13] = 1;
  out[14] = 0;
  out[15] = 0;
  return out;
}

/**
 * Converts the "tension" c of the other common convention (d3's curveCardinal.tension,
 * Kochanek-Bartels' T, Wikipedia's cardinal spline) to the course's tau: tau = (1 - c) / 2.
 * c = 0 is Catmull-Rom (tau = 0.5), c = 1 gives straight segments (tau = 0).
 */
export function tauFromCardinalTension(c: number): number {
  requireNumberInRange("c", c, -1, 1);
  return (1 - c) / 2;
}

/** The inverse of {@link tauFromCardinalTension}: c = 1 - 2 tau. */
export function cardinalTensionFromTau(tau: number): number {
  requireNumberInRange("tau", tau, 0, 1);
  return 1 - 2 * tau;
}
