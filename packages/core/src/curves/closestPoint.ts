import { AnimlabInputError } from "../errors.js";
import type { PiecewiseCubic } from "./piecewiseCubic.js";

/**
 * The result of closestPointOnCurve: where on the curve (segment, u) the nearest point is, the
 * point and its distance.
 */
export interface ClosestPoint {
  /** Index of the segment holding the closest point, in [0, segmentCount). */
  segment: number;
  /** Local parameter in [0, 1] of the closest point on `segment`. */
  u: number;
  /** Euclidean distance from the query to the curve. */
  distance: number;
  /** The closest point itself. */
  point: number[];
}

const COARSE_STEPS = 16;
const NEWTON_ITERATIONS = 8;

/**
 * The point of the curve nearest to `query` (used by the studio to report the segment and u
 * under the cursor). Each segment is scanned at 16 steps and its best candidate refined by
 * Newton's method on f(u) = (P(u) - q) · P'(u), f'(u) = |P'(u)|^2 + (P(u) - q) · P''(u),
 * clamped to [0, 1] and accepted only when it lowers the distance.
 */
export function closestPointOnCurve(curve: PiecewiseCubic, query: ArrayLike<number>): ClosestPoint {
  const { dim } = curve;
  if (query.length !== dim) throw new AnimlabInputError("query", query, `a point of ${dim} coordinates`);
  for (let axis = 0; axis < dim; axis++) {
    if (!Number.isFinite(query[axis]))
      throw new AnimlabInputError(`query[${axis}]`, query[axis], "a finite number");
  }
  const p = new Float64Array(3);
  const d1 = new Float64Array(3);
  const d2 = new Float64Array(3);
  const squaredDistance = (segment: number, u: number): number => {
    curve.pointAt(segment, u, p);
    let sum = 0;
    for (let axis = 0; axis < dim; axis++) sum += (p[axis]! - query[axis]!) ** 2;
    return sum;
  };
  let bestSegment = 0;
  let bestU = 0;
  let best = Number.POSITIVE_INFINITY;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    let segmentU = 0;
    let segmentBest = Number.POSITIVE_INFINITY;
    for (let j = 0; j <= COARSE_STEPS; j++) {
      const u = j / COARSE_STEPS;
      const d = squaredDistance(segment, u);
      if (d < segmentBest) {
        segmentBest = d;
        segmentU = u;
      }
    }
    // Newton refinement within this segment (a minimum at a shared end point is found from
    // whichever side reaches it, so each segment is refined, not only the coarse winner).
    for (let iteration = 0; iteration < NEWTON_ITERATIONS; iteration++) {
      curve.pointAt(segment, segmentU, p);
      curve.derivativeAt(segment, segmentU, d1);
      curve.secondDerivativeAt(segment, segmentU, d2);
      let f = 0;
      let df = 0;
      for (let axis = 0; axis < dim; axis++) {
        const r = p[axis]! - query[axis]!;
        f += r * d1[axis]!;
        df += d1[axis]! * d1[axis]! + r * d2[axis]!;
      }
      if (!(df > 0)) break;
      const next = Math.min(1, Math.max(0, segmentU - f / df));
      const d = squaredDistance(segment, next);
      if (!(d < segmentBest)) break;
      segmentBest = d;
      segmentU = next;
    }
    if (segmentBest < best) {
      best = segmentBest;
      bestSegment = segment;
      bestU = segmentU;
    }
  }
  const u = bestU;
  curve.pointAt(bestSegment, u, p);
  return { segment: bestSegment, u, distance: Math.sqrt(best), point: Array.from(p.subarray(0, dim)) };
}
