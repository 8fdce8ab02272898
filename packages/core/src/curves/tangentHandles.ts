import type { PiecewiseCubic } from "./piecewiseCubic.js";

/**
 * The tangent at every control point, as the line from P - P'/3 to P + P'/3: the two Bezier
 * handles of the Hermite tangent P' (a cubic Hermite segment with tangents m0, m1 is the Bezier
 * curve with inner control points P0 + m0/3 and P1 - m1/3). This is what the course's
 * question "what does tau do to the tangents?" is answered with: the handles grow with tau.
 *
 * Returns flat coordinates, two points (2 * dim numbers) per control point: the tangent at
 * each segment's start (u = 0) and, for an open curve, at the last point (end of the last
 * segment).
 */
export function tangentHandles(curve: PiecewiseCubic): Float64Array {
  const { dim, segmentCount, closed } = curve;
  const count = segmentCount + (closed ? 0 : 1);
  const out = new Float64Array(count * 2 * dim);
  const p = new Float64Array(3);
  const d = new Float64Array(3);
  for (let i = 0; i < count; i++) {
    const segment = Math.min(i, segmentCount - 1);
    const u = i < segmentCount ? 0 : 1;
    curve.pointAt(segment, u, p);
    curve.derivativeAt(segment, u, d);
    for (let axis = 0; axis < dim; axis++) {
      out[i * 2 * dim + axis] = p[axis]! - d[axis]! / 3;
      out[i * 2 * dim + dim + axis] = p[axis]! + d[axis]! / 3;
    }
  }
  return out;
}
