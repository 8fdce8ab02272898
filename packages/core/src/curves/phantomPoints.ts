import { AnimlabInputError } from "../errors.js";
import type { PointsInput } from "../geometry/pointList.js";
import { resolveSplineInput, type SplineOptions } from "./curveOptions.js";
import { segmentControlPoints } from "./endpoints.js";
import { PiecewiseCubic } from "./piecewiseCubic.js";

/** The two phantom control points of an open curve, each `dim` numbers. */
export interface PhantomPoints {
  /** P(−1), the first segment's P(i−1). */
  first: Float64Array;
  /** P(n), the last segment's P(i+2). */
  last: Float64Array;
}

/**
 * The phantom points P(−1) and P(n) an open curve through `points` uses in its first and last
 * segments, by the `endpoints` rule (endpoints.ts): duplicated, P(−1) = P(0) and P(n) = P(n−1)
 * (the course), or reflected, P(−1) = 2P(0) − P(1) and P(n) = 2P(n−1) − P(n−2). They are read
 * from {@link segmentControlPoints}, so they are the points the splines really use. A closed
 * curve wraps its indices and has none: null.
 */
export function phantomPoints(points: PointsInput, options: SplineOptions = {}): PhantomPoints | null {
  const resolved = resolveSplineInput(points, options);
  if (resolved.closed) return null;
  const { dim, count } = resolved.points;
  const quad = new Float64Array(4 * dim);
  segmentControlPoints(resolved.points, 0, false, resolved.endpoints, quad);
  const first = quad.slice(0, dim);
  segmentControlPoints(resolved.points, count - 2, false, resolved.endpoints, quad);
  const last = quad.slice(3 * dim, 4 * dim);
  return { first, last };
}

/**
 * The curve without its phantom points: segments 1 … n−3 of an open curve through n points,
 * the only ones whose four control points P(i−1) … P(i+2) all exist. It runs from P(1) to
 * P(n−2) and is exactly the given curve there (the same coefficients), which is why the course
 * duplicates the end points: without P(−1) and P(n) the segments P(0)→P(1) and P(n−2)→P(n−1)
 * cannot be built. Valid for every spline whose segment i depends on P(i−1) … P(i+2) only
 * (Cardinal, Catmull–Rom with any α, Kochanek–Bartels). Null when n < 4 (no inner segment).
 */
export function curveWithoutPhantoms(curve: PiecewiseCubic): PiecewiseCubic | null {
  if (curve.closed) {
    throw new AnimlabInputError("curve.closed", true, "an open curve (a closed curve has no phantom points)");
  }
  const inner = curve.segmentCount - 2;
  if (inner < 1) return null;
  const { dim } = curve;
  return new PiecewiseCubic(
    dim,
    inner,
    false,
    curve.coefficients.slice(dim * 4, (inner + 1) * dim * 4),
    curve.segmentEnds.slice(dim, (inner + 1) * dim),
  );
}
