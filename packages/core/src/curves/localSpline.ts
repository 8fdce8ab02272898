import type { ResolvedSplineInput } from "./curveOptions.js";
import { segmentControlPoints, segmentCountFor } from "./endpoints.js";
import { PiecewiseCubic } from "./piecewiseCubic.js";

/**
 * Writes the power-form coefficients of one segment: for each axis, [a, b, c, d] at
 * coefficients[(segment * dim + axis) * 4], from the segment's four control points
 * P(i−1), P(i), P(i+1), P(i+2) in `quad` (4 · dim numbers, point-major).
 */
export type SegmentCoefficients = (
  quad: Float64Array,
  dim: number,
  segment: number,
  coefficients: Float64Array,
) => void;

/**
 * A local interpolating spline (Cardinal, Catmull–Rom, Kochanek–Bartels): segment i depends
 * only on P(i−1) … P(i+2), with wrapped indices for a closed curve and phantom end points
 * (segmentControlPoints) for an open one, and runs from P(i) to P(i+1).
 */
export function localSpline(
  resolved: ResolvedSplineInput,
  segmentCoefficients: SegmentCoefficients,
): PiecewiseCubic {
  const { dim } = resolved.points;
  const segmentCount = segmentCountFor(resolved.points.count, resolved.closed);
  const coefficients = new Float64Array(segmentCount * dim * 4);
  const ends = new Float64Array(segmentCount * dim);
  const quad = new Float64Array(4 * dim);
  for (let segment = 0; segment < segmentCount; segment++) {
    segmentControlPoints(resolved.points, segment, resolved.closed, resolved.endpoints, quad);
    segmentCoefficients(quad, dim, segment, coefficients);
    for (let axis = 0; axis < dim; axis++) ends[segment * dim + axis] = quad[2 * dim + axis]!;
  }
  return new PiecewiseCubic(dim, segmentCount, resolved.closed, coefficients, ends);
}
