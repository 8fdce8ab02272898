import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";

/**
 * Derivative coefficients of every segment, for fast speed evaluation:
 * P_i'(u) = A u^2 + B u + C per axis with A = 3a, B = 2b, C = c, stored flat as
 * `[(segment * dim + axis) * 3 + 0..2]`.
 */
export function derivativeCoefficients(curve: PiecewiseCubic): Float64Array {
  const { dim, segmentCount, coefficients: k } = curve;
  const out = new Float64Array(segmentCount * dim * 3);
  for (let i = 0; i < segmentCount * dim; i++) {
    out[i * 3] = 3 * k[i * 4]!;
    out[i * 3 + 1] = 2 * k[i * 4 + 1]!;
    out[i * 3 + 2] = k[i * 4 + 2]!;
  }
  return out;
}

/**
 * |P_i'(u)|, the speed of segment i at u, from {@link derivativeCoefficients}. The sum of
 * squares per axis (not an expanded quartic) keeps full relative accuracy near zero speed.
 */
export function speedFromCoefficients(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  u: number,
): number {
  let sum = 0;
  const base = segment * dim * 3;
  for (let axis = 0; axis < dim; axis++) {
    const o = base + axis * 3;
    const v = (derivatives[o]! * u + derivatives[o + 1]!) * u + derivatives[o + 2]!;
    sum += v * v;
  }
  return Math.sqrt(sum);
}
