import { ArcLengthParameterization } from "../arclength/arcLengthParameterization.js";
import { buildPathCurve } from "../build/pathCurve.js";
import { closestPointOnCurve } from "../curves/closestPoint.js";
import { tessellateCurve } from "../curves/sampling.js";
import { AnimlabInputError } from "../errors.js";
import type { PathSpec } from "../scene/schema.js";
import {
  type CheckOptions,
  type CheckReport,
  DEFAULT_CHECK_TOLERANCE,
  type Diagnosis,
  type Mismatch,
} from "./checkReport.js";
import { nestedPoints } from "./pointRows.js";

/** A student's arc-length output: any of the length, the A(u) table and points at lengths s. */
export interface ArcLengthOutput {
  /** The total length L. */
  length?: number;
  /** Rows [u, A(u)], u the global parameter i + u_local in [0, segments]. */
  table: number[][];
  /** Rows [s, x, y(, z)]: the point at arc length s. */
  positions: number[][];
}

/**
 * A student's arc-length rows by their column count: one number is the length L, two are a row
 * [u, A(u)] of the table, `dim + 1` are a position [s, x, y(, z)].
 */
export function arcLengthOutputFromRows(
  rows: readonly (readonly number[])[],
  dim: number,
  source = "input",
  lines?: readonly number[],
): ArcLengthOutput {
  const out: ArcLengthOutput = { table: [], positions: [] };
  rows.forEach((row, i) => {
    if (row.length === 1 && out.length === undefined) out.length = row[0]!;
    else if (row.length === 2) out.table.push([...row]);
    else if (row.length === dim + 1) out.positions.push([...row]);
    else {
      throw new AnimlabInputError(
        `${source} line ${lines?.[i] ?? i + 1}`,
        row.join(" "),
        `the length L (1 number), a row u A(u) (2 numbers) or a position s ${dim === 2 ? "x y" : "x y z"} (${dim + 1} numbers)`,
      );
    }
  });
  return out;
}

/**
 * Checks a student's arc-length parameterization of a path (a path or motion scene's `path`):
 * the length L, the table A(u) and the points Q(A⁻¹(s)), against core's ArcLengthParameterization
 * (adaptive Gauss–Legendre to 1e-9 of L).
 *
 * Diagnosis: when a point at length s is on the curve (within the tolerance) but the arc length
 * at its place differs from s by more than the tolerance, the inversion u = A⁻¹(s) stopped too
 * early (a bisection on [u_lo, u_hi] stopped while |A(u) − s| was still large).
 */
export function checkArcLength(
  path: PathSpec,
  got: ArcLengthOutput,
  options: CheckOptions = {},
): CheckReport {
  const tolerance = options.tolerance ?? DEFAULT_CHECK_TOLERANCE;
  const dim = path.dimension;
  const curve = buildPathCurve(path);
  const arc = new ArcLengthParameterization(curve);
  const location = { segment: 0, u: 0 };
  const expectedItems: { label: string; expected: number[]; got: number[] }[] = [];
  if (got.length !== undefined)
    expectedItems.push({ label: "the length L", expected: [arc.totalLength], got: [got.length] });
  for (const [t, a] of got.table) {
    if (!(t! >= 0 && t! <= curve.segmentCount)) {
      throw new AnimlabInputError(
        "table u",
        t,
        `a parameter u = i + u_local in [0, ${curve.segmentCount}] (the segments)`,
      );
    }
    curve.locate(t!, location);
    expectedItems.push({
      label: `A(u) at u = ${t}`,
      expected: [arc.arcLengthAt(location.segment, location.u)],
      got: [a!],
    });
  }
  const positionPoints: number[] = [];
  const theirPoints: number[] = [];
  const point = new Float64Array(dim);
  const offCurveLength: number[] = [];
  let onCurve = true;
  for (const [s, ...xyz] of got.positions) {
    // A student's own L may exceed the reference's by rounding: s within the tolerance of [0, L]
    // is clamped to it, beyond that it is an input error.
    if (!(s! >= -tolerance && s! <= arc.totalLength + tolerance)) {
      throw new AnimlabInputError(
        "position s",
        s,
        `an arc length in [0, ${arc.totalLength}] (the path's length)`,
      );
    }
    arc.pointAtLength(s!, point, "newton", "clamp");
    positionPoints.push(...point);
    theirPoints.push(...xyz);
    expectedItems.push({ label: `the point at s = ${s}`, expected: Array.from(point), got: xyz });
    const distanceOk = Math.hypot(...xyz.map((c, a) => c - point[a]!)) <= tolerance;
    if (!distanceOk) {
      const closest = closestPointOnCurve(curve, xyz);
      if (closest.distance > tolerance) onCurve = false;
      else offCurveLength.push(arc.arcLengthAt(closest.segment, closest.u) - s!);
    }
  }

  let maxError = 0;
  let mismatch: Mismatch | null = null;
  expectedItems.forEach((item, index) => {
    const error = Math.hypot(...item.expected.map((e, a) => e - item.got[a]!));
    const e = Number.isNaN(error) ? Number.POSITIVE_INFINITY : error;
    maxError = Math.max(maxError, e);
    if (mismatch === null && !(e <= tolerance)) {
      mismatch = { index, label: item.label, expected: item.expected, got: item.got, error: e };
    }
  });
  const pass = mismatch === null && expectedItems.length > 0;
  const diagnoses: Diagnosis[] = [];
  if (onCurve && offCurveLength.length > 0) {
    const worst = offCurveLength.reduce((a, b) => (Math.abs(b) > Math.abs(a) ? b : a), 0);
    diagnoses.push({
      code: "bisection-early",
      message: `${offCurveLength.length} of your ${got.positions.length} points are on the curve but not at the asked arc length (up to ${Number(worst.toPrecision(3))} off): the search for u = A⁻¹(s) stopped too early; bisect until |A(u) − s| ≤ ${tolerance} (about log2(L/tolerance) = ${Math.ceil(Math.log2(arc.totalLength / tolerance))} halvings per point), not a fixed few`,
    });
  }
  const notes =
    expectedItems.length === 0 ? ["nothing to compare: no length, no A(u) row and no position"] : [];
  return {
    kind: "arclength",
    pass,
    tolerance,
    expectedCount: expectedItems.length,
    gotCount: expectedItems.length,
    maxError,
    firstMismatch: mismatch,
    diagnoses: pass ? [] : diagnoses,
    notes,
    overlay: {
      dim,
      expected: positionPoints,
      got: theirPoints,
      reference: [nestedPoints(tessellateCurve(curve, 32).coords, dim).flat()],
      closed: false,
    },
  };
}
