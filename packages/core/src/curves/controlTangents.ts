import type { PiecewiseCubic } from "./piecewiseCubic.js";

/** The tangent P′ = dP/du at every control point of a curve, and its length. */
export interface ControlTangents {
  /** `count * dim` numbers: the tangent at control point i is `vectors[i * dim .. i * dim + dim)`. */
  vectors: Float64Array;
  /** |P′| at each control point. */
  lengths: Float64Array;
}

/**
 * The tangent vector at each control point, P′(i) = dP_i/du at u = 0 (the start of segment i),
 * and for an open curve at the last point dP/du at u = 1 of the last segment. For a Cardinal
 * spline this is τ (P(i+1) − P(i−1)) (row "u" of M(τ) is [−τ, 0, τ, 0]; docs/math/cardinal.md
 * §2), with the phantom points at the ends: τ (P(1) − P(0)) when they are duplicated,
 * 2τ (P(1) − P(0)) when reflected. For Catmull–Rom with α > 0 and Kochanek–Bartels it is the
 * curve's own outgoing tangent (KB's incoming tangent differs where continuity ≠ 0).
 *
 * These are the full Hermite tangents; {@link tangentHandles} draws the same vectors divided by
 * three (the Bézier handles of the segment).
 */
export function controlTangents(curve: PiecewiseCubic): ControlTangents {
  const { dim, segmentCount, closed } = curve;
  const count = segmentCount + (closed ? 0 : 1);
  const vectors = new Float64Array(count * dim);
  const lengths = new Float64Array(count);
  const d = new Float64Array(3);
  for (let i = 0; i < count; i++) {
    const last = i === segmentCount;
    curve.derivativeAt(last ? segmentCount - 1 : i, last ? 1 : 0, d);
    let squared = 0;
    for (let axis = 0; axis < dim; axis++) {
      vectors[i * dim + axis] = d[axis]!;
      squared += d[axis]! * d[axis]!;
    }
    lengths[i] = Math.sqrt(squared);
  }
  return { vectors, lengths };
}
