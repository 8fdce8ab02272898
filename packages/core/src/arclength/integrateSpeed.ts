import { GAUSS_LEGENDRE_8, gaussLegendreRule } from "./gaussLegendre.js";

const { nodes, weights } = GAUSS_LEGENDRE_8;

/**
 * Fixed 8-point Gauss-Legendre estimate of the integral of |P_i'| over [u0, u1]. The
 * coefficients are loaded once (2D as 3D with z = 0): the same operations in the same order as
 * a loop over speedFromCoefficients, so the same bits, without a call per node.
 */
export function gaussSpeedIntegral(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  u0: number,
  u1: number,
): number {
  const half = (u1 - u0) / 2;
  const mid = (u0 + u1) / 2;
  const o = segment * dim * 3;
  const ax = derivatives[o]!;
  const bx = derivatives[o + 1]!;
  const cx = derivatives[o + 2]!;
  const ay = derivatives[o + 3]!;
  const by = derivatives[o + 4]!;
  const cy = derivatives[o + 5]!;
  const three = dim === 3;
  const az = three ? derivatives[o + 6]! : 0;
  const bz = three ? derivatives[o + 7]! : 0;
  const cz = three ? derivatives[o + 8]! : 0;
  let sum = 0;
  for (let k = 0; k < 8; k++) {
    const u = mid + half * nodes[k]!;
    const x = (ax * u + bx) * u + cx;
    const y = (ay * u + by) * u + cy;
    const z = (az * u + bz) * u + cz;
    sum += weights[k]! * Math.sqrt(x * x + y * y + z * z);
  }
  return sum * half;
}

/**
 * A quadrature result: the estimated arc length A_i(u0, u1) in length units and a bound on its
 * error.
 */
export interface IntegralEstimate {
  /** The estimate of the integral, in length units. */
  value: number;
  /** An upper estimate of |value - exact| (sum of |refined - coarse| over accepted intervals). */
  error: number;
}

/** Deepest bisection of an interval (2^-40 of the segment's parameter range). */
const MAX_DEPTH = 40;
/**
 * Most intervals split in one call. A smooth speed needs tens; speeds whose square is
 * subnormal (coordinates near 1e-154 and below) carry only a few significant bits, the halves
 * never agree to rounding level, and without this budget the bisection tree grows to 2^40
 * leaves. Past the budget every pending interval is accepted as it is.
 */
const MAX_SPLITS = 1 << 12;

// Explicit stack of pending intervals (u0, u1, coarse estimate, tolerance, depth), reused.
let stack = new Float64Array(5 * 64);
/** The error estimate of the last {@link adaptiveSpeedIntegral} call. */
let lastError = 0;

/**
 * Adaptive Gauss-Legendre quadrature of the arc-length integrand:
 *
 *   A_i(u0, u1) = integral from u0 to u1 of |P_i'(v)| dv.
 *
 * An interval's 8-point estimate G is compared with the sum of the estimates on its two
 * halves; when |G_left + G_right - G| <= tolerance the refined sum is accepted, otherwise each
 * half is refined with half the tolerance (Parent, Computer Animation, 3rd ed., section 3.2.1,
 * "adaptive Gaussian integration"). The returned error is the sum of the accepted differences,
 * which bounds the error of the coarse estimates and (by a factor of about 2^16 for a smooth
 * integrand) overstates that of the refined sum. Intervals are never split past 2^-40.
 */
export function integrateSpeed(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  u0: number,
  u1: number,
  tolerance: number,
): IntegralEstimate {
  const value = adaptiveSpeedIntegral(derivatives, dim, segment, u0, u1, tolerance);
  return { value, error: lastError };
}

/** The error estimate of the last adaptiveSpeedIntegral (or integrateSpeed) call. */
export function lastIntegralError(): number {
  return lastError;
}

/**
 * {@link integrateSpeed} without the result object (the build and query loops allocate
 * nothing): the same intervals in the same order, so the same value bit for bit; its error
 * estimate is left in {@link lastIntegralError}.
 */
export function adaptiveSpeedIntegral(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  u0: number,
  u1: number,
  tolerance: number,
): number {
  lastError = 0;
  if (u1 === u0) return 0;
  let value = 0;
  let error = 0;
  let top = 5;
  let splits = 0;
  stack[0] = u0;
  stack[1] = u1;
  stack[2] = gaussSpeedIntegral(derivatives, dim, segment, u0, u1);
  stack[3] = tolerance;
  stack[4] = 0;
  while (top > 0) {
    top -= 5;
    const a = stack[top]!;
    const b = stack[top + 1]!;
    const coarse = stack[top + 2]!;
    const tol = stack[top + 3]!;
    const depth = stack[top + 4]!;
    const m = (a + b) / 2;
    const left = gaussSpeedIntegral(derivatives, dim, segment, a, m);
    const right = gaussSpeedIntegral(derivatives, dim, segment, m, b);
    const refined = left + right;
    const difference = Math.abs(refined - coarse);
    // Nothing is gained below rounding level: accept once the halves agree to 16 ulp of the
    // value, whatever the tolerance (a tolerance that underflows, for tiny coordinates,
    // would otherwise split every interval to the depth limit).
    // A speed that overflows (refined not finite) cannot be refined either: stop, and let the
    // caller refuse the infinite length (splitting NaN differences would run to 2^40 intervals).
    if (
      difference <= tol ||
      difference <= 16 * Number.EPSILON * Math.abs(refined) ||
      depth >= MAX_DEPTH ||
      !Number.isFinite(refined) ||
      splits >= MAX_SPLITS
    ) {
      value += refined;
      error += difference;
    } else {
      splits++;
      if (top + 10 > stack.length) {
        const grown = new Float64Array(stack.length * 2);
        grown.set(stack);
        stack = grown;
      }
      stack[top] = a;
      stack[top + 1] = m;
      stack[top + 2] = left;
      stack[top + 3] = tol / 2;
      stack[top + 4] = depth + 1;
      stack[top + 5] = m;
      stack[top + 6] = b;
      stack[top + 7] = right;
      stack[top + 8] = tol / 2;
      stack[top + 9] = depth + 1;
      top += 10;
    }
  }
  lastError = error;
  return value;
}

/**
 * A_i over [u0, u1] by adaptive quadrature, split first at the segment's speed minima (kinks,
 * see speedMinima.ts), each piece to `tolerance`.
 */
export function integrateAcrossMinima(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  minima: readonly number[],
  u0: number,
  u1: number,
  tolerance: number,
): number {
  let total = 0;
  let start = u0;
  for (let k = 0; k < minima.length; k++) {
    const m = minima[k]!;
    if (m <= start || m >= u1) continue;
    total += adaptiveSpeedIntegral(derivatives, dim, segment, start, m, tolerance);
    start = m;
  }
  return total + adaptiveSpeedIntegral(derivatives, dim, segment, start, u1, tolerance);
}

const { nodes: nodes4, weights: weights4 } = gaussLegendreRule(4);
const X0 = nodes4[0]!;
const X1 = nodes4[1]!;
const W0 = weights4[0]!;
const W1 = weights4[1]!;

/**
 * The integral of |P_i'| over a short interval [u0, u1] by the 4-point Gauss-Legendre rule
 * (exact for degree 7), written out for 2D and 3D: the real-time table's Newton step. Its
 * intervals are built so that the speed varies by less than a factor 2 and u(s) is within 1e-6
 * of the length of a cubic Hermite model, where the 4-point rule is accurate to rounding (the
 * 1e-10 round-trip tests in arcLength.test.ts check this against the 8-point rule).
 */
export function shortSpeedIntegral(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  u0: number,
  u1: number,
): number {
  const half = (u1 - u0) / 2;
  const mid = (u0 + u1) / 2;
  const o = segment * dim * 3;
  const ax = derivatives[o]!;
  const bx = derivatives[o + 1]!;
  const cx = derivatives[o + 2]!;
  const ay = derivatives[o + 3]!;
  const by = derivatives[o + 4]!;
  const cy = derivatives[o + 5]!;
  const three = dim === 3;
  const az = three ? derivatives[o + 6]! : 0;
  const bz = three ? derivatives[o + 7]! : 0;
  const cz = three ? derivatives[o + 8]! : 0;
  // Nodes X0, X1, -X1, -X0 (X0 < X1 < 0), in the order of the loop this replaces (same bits).
  let u = mid + half * X0;
  let x = (ax * u + bx) * u + cx;
  let y = (ay * u + by) * u + cy;
  let z = (az * u + bz) * u + cz;
  let sum = W0 * Math.sqrt(x * x + y * y + z * z);
  u = mid + half * X1;
  x = (ax * u + bx) * u + cx;
  y = (ay * u + by) * u + cy;
  z = (az * u + bz) * u + cz;
  sum += W1 * Math.sqrt(x * x + y * y + z * z);
  u = mid + half * -X1;
  x = (ax * u + bx) * u + cx;
  y = (ay * u + by) * u + cy;
  z = (az * u + bz) * u + cz;
  sum += W1 * Math.sqrt(x * x + y * y + z * z);
  u = mid + half * -X0;
  x = (ax * u + bx) * u + cx;
  y = (ay * u + by) * u + cy;
  z = (az * u + bz) * u + cz;
  sum += W0 * Math.sqrt(x * x + y * y + z * z);
  return sum * half;
}
