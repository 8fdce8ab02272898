/**
 * The real-time tables of a curve's segments (the `table` inversion mode of
 * ArcLengthParameterization), kept in one {@link TablePool}: intervals [s0, s1] of
 * segment-local arc length, on each of which u(s) is the quintic Hermite interpolant of u,
 * du/ds = 1/|Q'| and d^2u/ds^2 = -v'/|Q'|^3 (v' = d|Q'|/du) at both ends, stored in power form
 * in x = (s - s0) / (s1 - s0):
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
 * table is built (segmentTable.ts). So a query takes no square root: two Horner evaluations
 * (A and A' = p).
 *
 * Record (STRIDE numbers): s0, s1, u0, u1, 1 / (s1 - s0), c1 … c5, um, 1 / hu, b,
 * b0 … b7, exact (1 where the model is not trusted: solved by Newton-bisection). All records
 * of all segments live in one Float64Array (no object per segment, nothing for the garbage
 * collector), a segment's records consecutive and in order of s.
 */
export const STRIDE = 22;
/** Offset of the exact flag in a record. */
export const EXACT = 21;
/** Numbers per segment in {@link TablePool.segments}: first record, count, first grid cell. */
export const SEGMENT_STRIDE = 3;

/**
 * Every built segment table of one curve: the interval records, each segment's lookup grid,
 * and per segment where its records and grid start. Tables are appended as they are built;
 * a rebuilt segment's old records become unused and are dropped by {@link compact}.
 */
export class TablePool {
  /** Interval records (STRIDE numbers each), s measured from each segment's start. */
  records = new Float64Array(0);
  /** Records in use (including unused ones of rebuilt segments until compaction). */
  recordCount = 0;
  /**
   * Each segment's grid of 4 equal cells of s per interval: grid[g + c] is the record (global
   * index) holding the cell's start, grid[g + cells] the segment's last record.
   */
  grid = new Int32Array(0);
  gridCount = 0;
  /**
   * Per segment (SEGMENT_STRIDE integers): its first record (-1 until built), its record
   * count and its first grid cell.
   */
  segments: Int32Array;
  /** Per segment: grid cells / segment length. */
  cellScales: Float64Array;
  /** Records belonging to built segments (the rest are unused). */
  liveRecords = 0;

  constructor(segmentCount: number) {
    this.segments = new Int32Array(segmentCount * SEGMENT_STRIDE);
    this.cellScales = new Float64Array(segmentCount);
    for (let i = 0; i < segmentCount; i++) this.segments[i * SEGMENT_STRIDE] = -1;
  }

  /**
   * Makes room for `count` records after the last one in use (a table being built writes
   * there before it is counted: everything is copied when the array grows).
   */
  reserveRecords(count: number): void {
    const need = (this.recordCount + count) * STRIDE;
    if (need <= this.records.length) return;
    let size = Math.max(this.records.length * 2, STRIDE * 64);
    while (size < need) size *= 2;
    const grown = new Float64Array(size);
    grown.set(this.records);
    this.records = grown;
  }

  /** Makes room for `count` more grid cells. */
  reserveGrid(count: number): void {
    const need = this.gridCount + count;
    if (need <= this.grid.length) return;
    let size = Math.max(this.grid.length * 2, 256);
    while (size < need) size *= 2;
    const grown = new Int32Array(size);
    grown.set(this.grid.subarray(0, this.gridCount));
    this.grid = grown;
  }

  /** Whether segment i's table is built. */
  isBuilt(segment: number): boolean {
    return this.segments[segment * SEGMENT_STRIDE]! >= 0;
  }

  /** Number of records of segment i's table (0 if not built). */
  countOf(segment: number): number {
    return this.isBuilt(segment) ? this.segments[segment * SEGMENT_STRIDE + 1]! : 0;
  }

  /** Forgets segment i's table (its records stay until compaction). */
  drop(segment: number): void {
    const m = segment * SEGMENT_STRIDE;
    if (this.segments[m]! < 0) return;
    this.liveRecords -= this.segments[m + 1]!;
    this.segments[m] = -1;
  }

  /**
   * A pool for `segmentCount` segments that keeps this pool's tables of the segments where
   * `keep[i]` is true (the others unbuilt), packed without unused records.
   */
  rebuilt(segmentCount: number, keep: (segment: number) => boolean): TablePool {
    const next = new TablePool(segmentCount);
    const old = this.segments;
    for (let i = 0; i < segmentCount; i++) {
      const m = i * SEGMENT_STRIDE;
      if (m >= old.length || old[m]! < 0 || !keep(i)) continue;
      const first = old[m]!;
      const count = old[m + 1]!;
      const gridFirst = old[m + 2]!;
      const cells = 4 * count;
      next.reserveRecords(count);
      next.reserveGrid(cells + 1);
      const start = next.recordCount;
      next.records.set(this.records.subarray(first * STRIDE, (first + count) * STRIDE), start * STRIDE);
      for (let c = 0; c <= cells; c++)
        next.grid[next.gridCount + c] = this.grid[gridFirst + c]! - first + start;
      next.segments[m] = start;
      next.segments[m + 1] = count;
      next.segments[m + 2] = next.gridCount;
      next.cellScales[i] = this.cellScales[i]!;
      next.recordCount += count;
      next.gridCount += cells + 1;
      next.liveRecords += count;
    }
    return next;
  }
}

/**
 * The record (global index) of segment `segment`'s built table holding the segment-local
 * length s (0 <= s <= the segment's length).
 */
export function intervalAt(pool: TablePool, segment: number, s: number): number {
  const meta = pool.segments;
  const m = segment * SEGMENT_STRIDE;
  const first = meta[m]!;
  const count = meta[m + 1]!;
  const g = meta[m + 2]!;
  const cells = 4 * count;
  const grid = pool.grid;
  const records = pool.records;
  // `| 0` truncates like floor for 0 <= s * cellScale < 2^31 (cells < 2^31), and is cheaper.
  let c = (s * pool.cellScales[segment]!) | 0;
  if (c < 0) c = 0;
  else if (c >= cells) c = cells - 1;
  let lo = grid[g + c]!;
  let hi = grid[g + c + 1]!;
  // Rounding of s * cellScale may put s just outside its cell.
  while (lo > first && records[lo * STRIDE]! > s) lo--;
  const last = first + count - 1;
  while (hi < last && records[(hi + 1) * STRIDE]! <= s) hi++;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (records[mid * STRIDE]! <= s) lo = mid;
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
