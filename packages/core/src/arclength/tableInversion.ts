import type { InversionStep } from "./inversionTrace.js";
import { invertByNewton, type SegmentArcLength } from "./invertArcLength.js";
import {
  EXACT,
  intervalAt,
  STRIDE,
  type TablePool,
  tableLength,
  tableNewtonStep,
} from "./segmentTableQuery.js";

/**
 * u = A^-1(s) in one segment by its real-time table, built in `pool` (the `table` inversion
 * mode of ArcLengthParameterization): find the interval [s0, s1] holding the segment-local length
 * `local`, evaluate the interval's quintic Hermite model of u(s) (segmentTableQuery.ts), clamp
 * it to [u0, u1], and make one Newton correction u ← u − (A(u) − s) / A′(u) with A from the
 * interval's speed polynomial (exact to the table's tolerance). Intervals the table does not
 * trust (zero speed inside) are solved by safeguarded Newton–bisection on `arc` to `stop`.
 * `steps`, if given, receives the model's guess and the correction (inversionTrace.ts).
 */
export function invertInTable(
  pool: TablePool,
  segment: number,
  local: number,
  arc: SegmentArcLength,
  stop: number,
  steps?: InversionStep[],
): number {
  const k = intervalAt(pool, segment, local);
  const t = pool.records;
  const o = k * STRIDE;
  const s0 = t[o]!;
  const s1 = t[o + 1]!;
  const u0 = t[o + 2]!;
  const u1 = t[o + 3]!;
  if (!(s1 > s0)) {
    steps?.push({ kind: "table", u: u0, residual: s0 - local });
    return u0;
  }
  if (t[o + EXACT] === 1) return invertByNewton(arc, local, u0, u1, s0, s1, stop, steps);
  // Quintic Hermite model of u(s) on [s0, s1], in power form in x = (s − s0) / (s1 − s0).
  const x = (local - s0) * t[o + 4]!;
  let u = u0 + x * (t[o + 5]! + x * (t[o + 6]! + x * (t[o + 7]! + x * (t[o + 8]! + x * t[o + 9]!))));
  if (u < u0) u = u0;
  else if (u > u1) u = u1;
  const corrected = tableNewtonStep(t, o, u, local);
  if (steps !== undefined) {
    steps.push({ kind: "table", u, residual: tableLength(t, o, u) - local });
    steps.push({ kind: "correction", u: corrected, residual: tableLength(t, o, corrected) - local });
  }
  return corrected;
}
