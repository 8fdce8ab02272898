// Building one segment's table for the `table` inversion mode of ArcLengthParameterization; the
// table's record layout, pool and queries are in segmentTableQuery.ts, the speed interpolant's
// constants in chebyshevSpeed.ts.
import { CHEBYSHEV, POWER, SPEED_POINTS } from "./chebyshevSpeed.js";
import { adaptiveSpeedIntegral, shortSpeedIntegral } from "./integrateSpeed.js";
import { EXACT, SEGMENT_STRIDE, STRIDE, type TablePool } from "./segmentTableQuery.js";

export { intervalAt, STRIDE, TablePool, tableLength, tableNewtonStep } from "./segmentTableQuery.js";

/** Numbers per interval in the build's scratch records (a pool record without its flag). */
const SCRATCH_STRIDE = 21;

/** Speeds at the Chebyshev points of the candidate interval (scratch). */
const speedSamples = new Float64Array(SPEED_POINTS);
/** b_0 … b_7, then b, of the candidate interval (scratch). */
const integral = new Float64Array(SPEED_POINTS + 1);

/** Deepest subdivision of a segment while building its table (intervals of 2^-24 in u). */
const MAX_TABLE_DEPTH = 24;
/**
 * Most table intervals per segment. Ordinary segments need a few; past this (degenerate input
 * such as coordinates near the underflow limit) the rest of the segment becomes exact-solve
 * intervals, so the build time stays bounded.
 */
const MAX_INTERVALS_PER_SEGMENT = 4096;
/** Narrowest table interval in u; below it an interval is a leaf solved exactly. */
const MIN_TABLE_INTERVAL = 2 ** -30;

/** d|Q'|/du at the u of the last {@link speedAndSlope} call. */
let slope = 0;

/** |Q'(u)| of the segment at offset o (as speedFromCoefficients, same bits); its slope into `slope`. */
function speedAndSlope(d: Float64Array, o: number, three: boolean, u: number): number {
  const ax = d[o]!;
  const bx = d[o + 1]!;
  const ay = d[o + 3]!;
  const by = d[o + 4]!;
  const az = three ? d[o + 6]! : 0;
  const bz = three ? d[o + 7]! : 0;
  const x = (ax * u + bx) * u + d[o + 2]!;
  const y = (ay * u + by) * u + d[o + 5]!;
  const z = three ? (az * u + bz) * u + d[o + 8]! : 0;
  const v = Math.sqrt(x * x + y * y + z * z);
  const dot = x * (2 * ax * u + bx) + y * (2 * ay * u + by) + z * (2 * az * u + bz);
  slope = v > 0 ? dot / v : 0;
  return v;
}

const G2 = 1 / Math.sqrt(3);

/** The 2-point rule over [u0, u1]. */
function g2(d: Float64Array, o: number, three: boolean, u0: number, u1: number): number {
  const half = (u1 - u0) / 2;
  const mid = (u0 + u1) / 2;
  let u = mid - half * G2;
  let x = (d[o]! * u + d[o + 1]!) * u + d[o + 2]!;
  let y = (d[o + 3]! * u + d[o + 4]!) * u + d[o + 5]!;
  let z = three ? (d[o + 6]! * u + d[o + 7]!) * u + d[o + 8]! : 0;
  let sum = Math.sqrt(x * x + y * y + z * z);
  u = mid + half * G2;
  x = (d[o]! * u + d[o + 1]!) * u + d[o + 2]!;
  y = (d[o + 3]! * u + d[o + 4]!) * u + d[o + 5]!;
  z = three ? (d[o + 6]! * u + d[o + 7]!) * u + d[o + 8]! : 0;
  sum += Math.sqrt(x * x + y * y + z * z);
  return sum * half;
}

/** |model(s) - u| for the quintic of a candidate interval. */
function modelError(
  x: number,
  u0: number,
  c1: number,
  c2: number,
  c3: number,
  c4: number,
  c5: number,
  u: number,
): number {
  return Math.abs(u0 + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * c5)))) - u);
}

// Scratch for the build (reused; a table is copied out of it at the end).
let records = new Float64Array(SCRATCH_STRIDE * 64);
let flags = new Uint8Array(64);
/** Pending intervals: u0, v0, w0, u1, v1, w1, depth (w = dv/du). */
let pending = new Float64Array(7 * 64);

/**
 * Builds the table of segment `segment` of length `length` (pieces between its speed minima
 * `minima`, which are forced nodes so that no interval straddles a kink).
 *
 * Intervals are taken depth first, left to right, so each starts where the last one closed.
 * One is accepted when the speed varies by less than a factor 2 across it; its length from the
 * 4-point rule on its halves agrees with the 4-point rule over the whole interval to
 * `newtonTolerance` (the rule's error falls like the 9th power of the width, so the halves'
 * sum is exact to rounding); at its quarter and mid points the quintic model of u(s) is within
 * `modelTolerance` of the exact u in length units, and the error left after the query's one
 * Newton step (|v'| du^2 / 2, Newton's quadratic term) within `newtonTolerance`; and the
 * integral of its speed polynomial matches its length at the midpoint and the end to
 * `newtonTolerance`. Otherwise it is split into 2, 4 or 8 equal parts, as many as the failed
 * test's order predicts. The lengths must add up to each piece's exact (adaptive) length; if
 * they did not, the piece's intervals would all be solved exactly. Intervals where the speed
 * vanishes at an end (a cusp or a stationary point) are subdivided to the depth limit and then
 * flagged for the Newton-bisection solver, with adaptive lengths. Nothing is allocated per
 * interval: the build runs in module scratch arrays and appends the table to `pool` at the end.
 */
export function buildSegmentTable(
  derivatives: Float64Array,
  dim: number,
  segment: number,
  length: number,
  minima: readonly number[],
  tolerance: number,
  totalLengthEstimate: number,
  pool: TablePool,
): void {
  if (!(length > 0)) {
    // One empty interval over [0, 1].
    records.fill(0, 0, SCRATCH_STRIDE);
    records[3] = 1;
    flags[0] = 0;
    appendTable(pool, segment, 1, 0);
    return;
  }
  const o = segment * dim * 3;
  const three = dim === 3;
  const d = derivatives;

  // The model error before the Newton step; one step squares the relative error, so 1e-6 of
  // the length leaves ~1e-11 of it after (measured in bench/arclength.bench.mjs).
  const modelTolerance = Math.max(1e-6 * totalLengthEstimate, tolerance, 1e-9 * length);
  // Tolerance after the Newton step, never below rounding level of the segment's length.
  const newtonTolerance = Math.max(tolerance / 64, 64 * Number.EPSILON * length);
  const quadratureTolerance = tolerance / 1024;
  const tinySpeed = 1e-9 * length;

  let count = 0;
  let top = 0;
  const rounding = 16 * Number.EPSILON * length;
  let pieceStart = 0;
  let pieceS0 = 0;
  for (let k = 0; k <= minima.length; k++) {
    const pieceEnd = k < minima.length ? minima[k]! : 1;
    const pieceS1 =
      k === minima.length
        ? length
        : pieceS0 +
          adaptiveSpeedIntegral(derivatives, dim, segment, pieceStart, pieceEnd, quadratureTolerance);
    const firstOfPiece = count;
    // Pending intervals, depth-first, left first: u0, v0, w0, u1, v1, w1, depth. Their start
    // lengths are not stored: the intervals are closed in order, so an interval starts where
    // the last one closed (sRun).
    pending[0] = pieceStart;
    pending[1] = speedAndSlope(d, o, three, pieceStart);
    pending[2] = slope;
    pending[3] = pieceEnd;
    pending[4] = speedAndSlope(d, o, three, pieceEnd);
    pending[5] = slope;
    pending[6] = 0;
    top = 7;
    let sRun = pieceS0;
    while (top > 0) {
      top -= 7;
      const u0 = pending[top]!;
      const v0 = pending[top + 1]!;
      const w0 = pending[top + 2]!;
      const u1 = pending[top + 3]!;
      const v1 = pending[top + 4]!;
      const w1 = pending[top + 5]!;
      const depth = pending[top + 6]!;
      const s0 = sRun;
      const uq1 = 0.75 * u0 + 0.25 * u1;
      const um = 0.5 * (u0 + u1);
      const uq3 = 0.25 * u0 + 0.75 * u1;
      const vq1 = speedAndSlope(d, o, three, uq1);
      const wq1 = slope;
      const vm = speedAndSlope(d, o, three, um);
      const wm = slope;
      const vq3 = speedAndSlope(d, o, three, uq3);
      const wq3 = slope;
      const fastest = Math.max(v0, v1, vm, vq1, vq3);
      const slowest = Math.min(v0, v1, vm, vq1, vq3);
      // The speed must be nearly constant across the interval (within a factor of 2), so that
      // the check points represent it.
      let trusted = v0 > tinySpeed && v1 > tinySpeed && fastest <= 2 * slowest;
      // How many times to halve the interval when it is not trusted (1 = bisect), from how
      // far its errors are above their tolerances and the order at which they fall.
      let halvings = 1;
      let h = 0;
      let c1 = 0;
      let c2 = 0;
      let c3 = 0;
      let c4 = 0;
      let c5 = 0;
      if (trusted) {
        // The interval's length from the 4-point rule on its halves, checked against the
        // 4-point rule over the whole interval (the query's A, which must be exact to
        // newtonTolerance here; its error falls like the 9th power of the width).
        const left = shortSpeedIntegral(d, dim, segment, u0, um);
        h = left + shortSpeedIntegral(d, dim, segment, um, u1);
        const quadratureError = Math.abs(shortSpeedIntegral(d, dim, segment, u0, u1) - h);
        if (!(h > 0) || quadratureError > newtonTolerance) {
          trusted = false;
          if (h > 0) halvings = Math.ceil(Math.log2(quadratureError / newtonTolerance) / 9);
        } else {
          // Lengths at the quarter points for the model check only (2-point rule on the
          // quarters: ~1e-8 of the interval, far below the model tolerance).
          const sq1 = g2(d, o, three, u0, uq1);
          const sm = left;
          const sq3 = left + g2(d, o, three, um, uq3);
          // Quintic Hermite in x = (s - s0) / h: derivatives d = h du/ds, e = h^2 d2u/ds2.
          const d0 = h / v0;
          const d1 = h / v1;
          const e0 = (-h * h * w0) / (v0 * v0 * v0);
          const e1 = (-h * h * w1) / (v1 * v1 * v1);
          const delta = u1 - u0;
          c1 = d0;
          c2 = e0 / 2;
          c3 = 10 * delta - 6 * d0 - 4 * d1 - (3 * e0 - e1) / 2;
          c4 = -15 * delta + 8 * d0 + 7 * d1 + (3 * e0 - 2 * e1) / 2;
          c5 = 6 * delta - 3 * d0 - 3 * d1 - (e0 - e1) / 2;
          const du1 = modelError(sq1 / h, u0, c1, c2, c3, c4, c5, uq1);
          const du2 = modelError(sm / h, u0, c1, c2, c3, c4, c5, um);
          const du3 = modelError(sq3 / h, u0, c1, c2, c3, c4, c5, uq3);
          const error = Math.max(du1 * vq1, du2 * vm, du3 * vq3);
          // After the query's Newton step the error in length is about |v'| du^2 / 2.
          const afterNewton =
            0.5 * Math.max(Math.abs(wq1) * du1 * du1, Math.abs(wm) * du2 * du2, Math.abs(wq3) * du3 * du3);
          if (error <= modelTolerance && afterNewton <= newtonTolerance) {
            // The speed interpolant and its integral (see the top of this file), checked
            // against the lengths at the midpoint and the end.
            const hu = (u1 - u0) / 2;
            for (let j = 0; j < SPEED_POINTS; j++) {
              speedSamples[j] = speedAndSlope(d, o, three, um + hu * CHEBYSHEV[j]!);
            }
            let constant = 0;
            let atMid = 0;
            let atEnd = 0;
            for (let j = SPEED_POINTS - 1; j >= 0; j--) {
              let a = 0;
              for (let k = 0; k < SPEED_POINTS; k++) a += POWER[j * SPEED_POINTS + k]! * speedSamples[k]!;
              const b = (hu * a) / (j + 1);
              integral[j] = b;
              // sum of b_j (-1)^(j+1), and the value at t = 1.
              constant += j % 2 === 0 ? -b : b;
              atEnd += b;
            }
            constant = -constant;
            // A(um) - s0 = b + 0 (t = 0), A(u1) - s0 = b + sum b_j.
            atMid = constant;
            atEnd += constant;
            integral[SPEED_POINTS] = constant;
            if (!(Math.abs(atMid - left) <= newtonTolerance && Math.abs(atEnd - h) <= newtonTolerance)) {
              trusted = false;
            }
          } else {
            trusted = false;
            // The model error falls like the 6th power of the width, afterNewton the 12th.
            halvings = Math.ceil(
              Math.max(Math.log2(error / modelTolerance) / 6, Math.log2(afterNewton / newtonTolerance) / 12),
            );
          }
        }
      }
      if (
        trusted ||
        depth >= MAX_TABLE_DEPTH ||
        u1 - u0 <= MIN_TABLE_INTERVAL ||
        count >= MAX_INTERVALS_PER_SEGMENT
      ) {
        // An untrusted interval is solved exactly: its length by the adaptive rule.
        if (!trusted) h = adaptiveSpeedIntegral(derivatives, dim, segment, u0, u1, quadratureTolerance);
        if ((count + 1) * SCRATCH_STRIDE > records.length) {
          const grown = new Float64Array(records.length * 2);
          grown.set(records);
          records = grown;
          const grownFlags = new Uint8Array(flags.length * 2);
          grownFlags.set(flags);
          flags = grownFlags;
        }
        const r = count * SCRATCH_STRIDE;
        sRun = s0 + h;
        records[r] = s0;
        records[r + 1] = sRun;
        records[r + 2] = u0;
        records[r + 3] = u1;
        records[r + 4] = h > 0 ? 1 / h : 0;
        records[r + 5] = c1;
        records[r + 6] = c2;
        records[r + 7] = c3;
        records[r + 8] = c4;
        records[r + 9] = c5;
        records[r + 10] = 0.5 * (u0 + u1);
        records[r + 11] = u1 > u0 ? 2 / (u1 - u0) : 0;
        for (let j = 0; j <= SPEED_POINTS; j++)
          records[r + 12 + j] = trusted ? integral[(j + SPEED_POINTS) % (SPEED_POINTS + 1)]! : 0;
        flags[count] = trusted ? 0 : 1;
        count++;
        continue;
      }
      // Split into 2^halvings equal parts (1 to 3 halvings, never past the depth limit),
      // pushed right to left so that the leftmost is taken next.
      if (!(halvings >= 1)) halvings = 1;
      else if (halvings > 3) halvings = 3;
      if (depth + halvings > MAX_TABLE_DEPTH) halvings = MAX_TABLE_DEPTH - depth;
      const parts = 1 << halvings;
      if (top + 7 * parts > pending.length) {
        let size = pending.length * 2;
        while (top + 7 * parts > size) size *= 2;
        const grown = new Float64Array(size);
        grown.set(pending);
        pending = grown;
      }
      let uRight = u1;
      let vRight = v1;
      let wRight = w1;
      for (let j = parts - 1; j >= 0; j--) {
        let uLeft = u0;
        let vLeft = v0;
        let wLeft = w0;
        if (j > 0) {
          uLeft = u0 + ((u1 - u0) * j) / parts;
          if (j * 4 === parts) {
            vLeft = vq1;
            wLeft = wq1;
          } else if (j * 2 === parts) {
            vLeft = vm;
            wLeft = wm;
          } else if (j * 4 === 3 * parts) {
            vLeft = vq3;
            wLeft = wq3;
          } else {
            vLeft = speedAndSlope(d, o, three, uLeft);
            wLeft = slope;
          }
        }
        pending[top] = uLeft;
        pending[top + 1] = vLeft;
        pending[top + 2] = wLeft;
        pending[top + 3] = uRight;
        pending[top + 4] = vRight;
        pending[top + 5] = wRight;
        pending[top + 6] = depth + halvings;
        top += 7;
        uRight = uLeft;
        vRight = vLeft;
        wRight = wLeft;
      }
    }
    // The intervals' lengths must add up to the piece's (exact) length. They do to rounding
    // for a smooth speed; if not (never seen), the piece's intervals are all solved exactly,
    // with exact lengths.
    if (Math.abs(sRun - pieceS1) > Math.max(quadratureTolerance, rounding)) {
      let s = pieceS0;
      for (let j = firstOfPiece; j < count; j++) {
        const r = j * SCRATCH_STRIDE;
        records[r] = s;
        s += adaptiveSpeedIntegral(
          derivatives,
          dim,
          segment,
          records[r + 2]!,
          records[r + 3]!,
          quadratureTolerance,
        );
        records[r + 1] = s;
        flags[j] = 1;
      }
    } else if (sRun !== pieceS1 && sRun > pieceS0) {
      // Spread the rounding-level difference over the piece's nodes in proportion to their
      // length (the 4-point rule's small error has one sign along a smooth piece), so that the
      // node lengths, which arcLengthAt adds to, stay within ~1e-15 of the adaptive ones.
      const scale = (pieceS1 - pieceS0) / (sRun - pieceS0);
      for (let j = firstOfPiece; j < count; j++) {
        const r = j * SCRATCH_STRIDE;
        records[r] = pieceS0 + (records[r]! - pieceS0) * scale;
        records[r + 1] = pieceS0 + (records[r + 1]! - pieceS0) * scale;
      }
    }
    // The piece's last interval ends exactly at the piece's end (its model keeps its own 1/h).
    records[(count - 1) * SCRATCH_STRIDE + 1] = pieceS1;
    pieceStart = pieceEnd;
    pieceS0 = pieceS1;
  }
  appendTable(pool, segment, count, length);
}

/**
 * Appends the scratch table (`count` intervals of a segment of length `length`) to the pool,
 * each record with its exact flag, and builds its lookup grid: four cells per interval.
 */
function appendTable(pool: TablePool, segment: number, count: number, length: number): void {
  pool.reserveRecords(count);
  const first = pool.recordCount;
  const t = pool.records;
  for (let j = 0; j < count; j++) {
    const r = (first + j) * STRIDE;
    const q = j * SCRATCH_STRIDE;
    for (let i = 0; i < SCRATCH_STRIDE; i++) t[r + i] = records[q + i]!;
    t[r + EXACT] = flags[j]!;
  }
  const cells = 4 * count;
  pool.reserveGrid(cells + 1);
  const g = pool.gridCount;
  const grid = pool.grid;
  const cellScale = length > 0 ? cells / length : 0;
  let k = 0;
  for (let c = 0; c < cells; c++) {
    const start = cellScale > 0 ? c / cellScale : 0;
    while (k + 1 < count && records[(k + 1) * SCRATCH_STRIDE]! <= start) k++;
    grid[g + c] = first + k;
  }
  grid[g + cells] = first + count - 1;
  const m = segment * SEGMENT_STRIDE;
  pool.segments[m] = first;
  pool.segments[m + 1] = count;
  pool.segments[m + 2] = g;
  pool.cellScales[segment] = cellScale;
  pool.recordCount = first + count;
  pool.gridCount = g + cells + 1;
  pool.liveRecords += count;
}
