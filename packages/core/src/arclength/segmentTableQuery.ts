/**
 * One segment's real-time table for u = A^-1(s) (the `table` inversion mode of
 * ArcLengthParameterization): intervals [s0, s1] of segment-local arc length, on each of which
 * u(s) is the quintic Hermite interpolant of u, du/ds = 1/|Q'| and d^2u/ds^2 = -v'/|Q'|^3
 * (v' = d|Q'|/du) at both ends, stored in power form in x = (s - s0) / (s1 - s0):
 *
 *   u(x) = u0 + c1 x + c2 x^2 + c3 x^3 + c4 x^4 + c5 x^5.
 *
 * The query's Newton step needs A(u) inside the interval: the speed |Q'| is interpolated at the
 * 8 Chebyshev points of [u0, u1] by a polynomial p of degree 7 in t = (u - um) / hu
 * (um = (u0 + u1) / 2, hu = (u1 - u0) / 2), and
 *
 *   A(u) = s0 + b + t (b0 + t (b1 + ... + t b7)),   b_j = hu a_j / (j + 1),   b = -sum_j b_j (-1)^(j+1),
 *
 * its integral from u0, checked against the interval's length at its midpoint and end when the
 * table is built. So a query takes no square root: two Horner evaluations (A and A' = p).
 *
 * Record (STRIDE numbers): s0, s1, u0, u1, 1 / (s1 - s0), c1 … c5, um, 1 / hu, b, b0 … b7.
 */
export const STRIDE = 21;

/** One segment's table: its interval records, which of them are solved exactly, and its grid. */
export interface SegmentTable {
  /** Interval records, s measured from the segment's start; the last ends at its length. */
  intervals: Float64Array;
  /** 1 where the model is not trusted (zero speed inside): solved by Newton-bisection. */
  exact: Uint8Array;
  /**
   * A grid of `index.length - 1` equal cells of s over the segment: index[c] is the interval
   * holding the cell's start, index[cells] the last interval. A lookup is one multiplication and
   * a binary search between index[c] and index[c + 1] (usually zero or one step).
   */
  index: Int32Array;
  /** cells / segment length. */
  cellScale: number;
}

/** The interval of `table` holding the segment-local length s (0 <= s <= length). */
export function intervalAt(table: SegmentTable, s: number): number {
  const { intervals, index } = table;
  const cells = index.length - 1;
  // `| 0` truncates like floor for 0 <= s * cellScale < 2^31 (cells < 2^31), and is cheaper.
  let c = (s * table.cellScale) | 0;
  if (c < 0) c = 0;
  else if (c >= cells) c = cells - 1;
  let lo = index[c]!;
  let hi = index[c + 1]!;
  // Rounding of s * cellScale may put s just outside its cell.
  while (lo > 0 && intervals[lo * STRIDE]! > s) lo--;
  const last = index[cells]!;
  while (hi < last && intervals[(hi + 1) * STRIDE]! <= s) hi++;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (intervals[mid * STRIDE]! <= s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * A(u) on the trusted interval whose record starts at t[o] (segment-local, from the interval's
 * speed polynomial; see the top of this file).
 */
export function tableLength(t: Float64Array, o: number, u: number): number {
  const y = (u - t[o + 10]!) * t[o + 11]!;
  let r = t[o + 20]!;
  r = r * y + t[o + 19]!;
  r = r * y + t[o + 18]!;
  r = r * y + t[o + 17]!;
  r = r * y + t[o + 16]!;
  r = r * y + t[o + 15]!;
  r = r * y + t[o + 14]!;
  r = r * y + t[o + 13]!;
  return t[o]! + t[o + 12]! + y * r;
}

/**
 * The table query's Newton correction on the trusted interval whose record starts at t[o]:
 * f = A(u) - s with A from the interval's speed polynomial (as {@link tableLength}, same bits),
 * and u - f / A'(u) clamped to [u0, u1] (u itself when A'(u) is not positive).
 */
export function tableNewtonStep(t: Float64Array, o: number, u: number, s: number): number {
  const y = (u - t[o + 10]!) * t[o + 11]!;
  // R(y) = b0 + y (b1 + ... + y b7) and R'(y), by Horner.
  let r = t[o + 20]!;
  let dr = r;
  r = r * y + t[o + 19]!;
  dr = dr * y + r;
  r = r * y + t[o + 18]!;
  dr = dr * y + r;
  r = r * y + t[o + 17]!;
  dr = dr * y + r;
  r = r * y + t[o + 16]!;
  dr = dr * y + r;
  r = r * y + t[o + 15]!;
  dr = dr * y + r;
  r = r * y + t[o + 14]!;
  dr = dr * y + r;
  r = r * y + t[o + 13]!;
  const f = t[o]! + t[o + 12]! + y * r - s;
  const v = (r + y * dr) * t[o + 11]!;
  if (!(v > 0)) return u;
  const next = u - f / v;
  const u0 = t[o + 2]!;
  const u1 = t[o + 3]!;
  return next < u0 ? u0 : next > u1 ? u1 : next;
}
