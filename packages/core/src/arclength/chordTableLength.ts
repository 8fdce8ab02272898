import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { tessellateCurve } from "../curves/sampling.js";

/**
 * The chord-table length of a curve: the length of the polyline through the points at
 * u = j / chordsPerSegment of every segment (and the curve's end, or its start again for a
 * closed curve),
 *
 *   L_n = sum over segments i, j = 1 … n of |P_i(j/n) − P_i((j−1)/n)|,
 *
 * the table a course builds before it has an arc-length integral (Parent, Computer Animation,
 * 3rd ed., section 3.2.1, estimating arc length by forward differencing). Every chord is no longer than
 * the arc it cuts, so L_n ≤ L and L_n grows towards L as the table is refined (the error falls
 * like 1/n² on a smooth curve). For comparing with the adaptive Gauss–Legendre length.
 */
export function chordTableLength(curve: PiecewiseCubic, chordsPerSegment: number): number {
  const { coords } = tessellateCurve(curve, chordsPerSegment); // validates chordsPerSegment
  const { dim } = curve;
  let length = 0;
  for (let i = dim; i < coords.length; i += dim) {
    let sum = 0;
    for (let a = 0; a < dim; a++) sum += (coords[i + a]! - coords[i - dim + a]!) ** 2;
    length += Math.sqrt(sum);
  }
  return length;
}
