// biome-ignore-all lint/complexity/useLiteralKeys: bracket access reads the parameterization's private members, type-checked (see traceInversion).
import { AnimlabInputError } from "../errors.js";
import {
  type ArcLengthParameterization,
  INVERSION_MODES,
  type InversionMode,
} from "./arcLengthParameterization.js";
import { shortSpeedIntegral } from "./integrateSpeed.js";
import { speedFromCoefficients } from "./segmentSpeed.js";

/** How an iterate of the inversion was obtained. */
export type InversionStepKind =
  /** Newton–bisection: the first guess, by linear interpolation of A over the bracket. */
  | "start"
  /** u ← u − (A(u) − s) / |Q′(u)|, the step staying inside the bracket. */
  | "newton"
  /** The midpoint of the bracket (bisection, or Newton's step leaving the bracket). */
  | "bisection"
  /** Newton–bisection, once converged: one last tiny Newton step to rounding level. */
  | "polish"
  /** Table mode: the cubic Hermite model of u(s) on the table interval holding s. */
  | "table"
  /** Table mode: the one Newton correction with the 4-point Gauss–Legendre A. */
  | "correction";

/** One iterate u_k of the inversion u = A⁻¹(s). */
export interface InversionStep {
  kind: InversionStepKind;
  /** u_k, the segment-local parameter. */
  u: number;
  /** A(u_k) − s as the solver computes it (for "polish": with one more integral, for the trace). */
  residual: number;
}

/** The steps of one inversion, and where it ended. */
export interface InversionTrace {
  mode: InversionMode;
  /** The target length after clamping to [0, L]. */
  s: number;
  segment: number;
  /** The final u: the one {@link ArcLengthParameterization.parameterAtLength} returns. */
  u: number;
  steps: InversionStep[];
  /** A(segment, u) − s with the parameterization's public A (arcLengthAt). */
  finalResidual: number;
  /** The parameterization's tolerance on |A(u) − s|. */
  tolerance: number;
}

/** Same constants as arcLengthParameterization.ts. */
const MAX_ITERATIONS = 64;
const STRIDE = 6;

/**
 * The inversion u = A⁻¹(s) of {@link ArcLengthParameterization.parameterAtLength}, step by
 * step, for the Motion lab's Explain panel ("the bisection or Newton steps of the current
 * frame's inversion"). It calls the parameterization's own private A (`integrate`, adaptive
 * quadrature split at the speed minima), speed, segment search and real-time table, through
 * TypeScript's bracket access to private members, and repeats the solver's loops statement for
 * statement, recording each iterate; arclength.test.ts's trace tests check that the final u is
 * bit for bit the real inversion's for every mode. Out-of-range s is clamped, as by default.
 */
export function traceInversion(
  arc: ArcLengthParameterization,
  s: number,
  mode: InversionMode = "newton",
): InversionTrace {
  if (!Number.isFinite(s)) throw new AnimlabInputError("s", s, "a finite length");
  if (!INVERSION_MODES.includes(mode)) {
    throw new AnimlabInputError("mode", mode, `one of ${INVERSION_MODES.map((m) => `"${m}"`).join(", ")}`);
  }
  const length = arc.totalLength;
  const target = s <= 0 ? 0 : s > length ? length : s;
  const last = arc.curve.segmentCount - 1;
  const steps: InversionStep[] = [];
  const finish = (segment: number, u: number): InversionTrace => ({
    mode,
    s: target,
    segment,
    u,
    steps,
    finalResidual: arc.arcLengthAt(segment, u) - target,
    tolerance: arc.tolerance,
  });
  if (target <= 0) return finish(0, 0);
  if (target >= length) return finish(last, 1);
  if (mode === "table") return traceTable(arc, target, steps, finish);
  const segment = arc["segmentAt"](target);
  const local = target - arc.cumulativeLengths[segment]!;
  const u =
    mode === "newton"
      ? traceNewtonBisection(arc, segment, local, 0, 1, 0, arc.segmentLengths[segment]!, steps)
      : traceBisection(arc, segment, local, steps);
  return finish(segment, u);
}

/** ArcLengthParameterization.solveNewtonBisection, recording each iterate. */
function traceNewtonBisection(
  arc: ArcLengthParameterization,
  segment: number,
  target: number,
  lo: number,
  hi: number,
  sLo: number,
  sHi: number,
  steps: InversionStep[],
): number {
  if (sHi - sLo <= 0) {
    steps.push({ kind: "start", u: lo, residual: sLo - target });
    return lo;
  }
  const integrate = (u0: number, u1: number) => arc["integrate"](segment, u0, u1);
  let u = lo + ((target - sLo) / (sHi - sLo)) * (hi - lo);
  let a = sLo + integrate(lo, u);
  steps.push({ kind: "start", u, residual: a - target });
  const stop = arc.tolerance / 8;
  for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
    const f = a - target;
    const v = arc["speed"](segment, u);
    if (Math.abs(f) <= stop) {
      const step = v > 0 ? f / v : 0;
      if (Math.abs(step) <= 1e-6 && u - step >= lo && u - step <= hi) {
        const next = u - step;
        // Not part of the solver: A at the polished u, for the trace's last line.
        const polished = next > u ? a + integrate(u, next) : a - integrate(next, u);
        u = next;
        steps.push({ kind: "polish", u, residual: polished - target });
      }
      break;
    }
    if (f < 0) lo = u;
    else hi = u;
    if (hi - lo <= Number.EPSILON * 4) break;
    let next = v > 0 ? u - f / v : Number.NaN;
    let kind: InversionStepKind = "newton";
    if (!(next > lo && next < hi)) {
      next = (lo + hi) / 2;
      kind = "bisection";
    }
    a += next > u ? integrate(u, next) : -integrate(next, u);
    u = next;
    steps.push({ kind, u, residual: a - target });
  }
  return u;
}

/** ArcLengthParameterization.solveBisection (the course's method), recording each iterate. */
function traceBisection(
  arc: ArcLengthParameterization,
  segment: number,
  target: number,
  steps: InversionStep[],
): number {
  let lo = 0;
  let hi = 1;
  let aLo = 0;
  let u = 0.5;
  const stop = arc.tolerance / 1000;
  for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
    u = (lo + hi) / 2;
    const a = aLo + arc["integrate"](segment, lo, u);
    const f = a - target;
    steps.push({ kind: "bisection", u, residual: f });
    if (Math.abs(f) <= stop || hi - lo <= Number.EPSILON * 4) break;
    if (f < 0) {
      lo = u;
      aLo = a;
    } else hi = u;
  }
  return u;
}

/** ArcLengthParameterization.invertByTable, recording the model's u and the corrected u. */
function traceTable(
  arc: ArcLengthParameterization,
  s: number,
  steps: InversionStep[],
  finish: (segment: number, u: number) => InversionTrace,
): InversionTrace {
  const starts = arc["tableStarts"];
  let lo = 0;
  let hi = starts.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (starts[mid]! <= s) lo = mid;
    else hi = mid - 1;
  }
  const t = arc["table"];
  const o = lo * STRIDE;
  const s0 = t[o]!;
  const s1 = t[o + 1]!;
  const u0 = t[o + 2]!;
  const u1 = t[o + 3]!;
  const segment = arc["tableSegment"][lo]!;
  const h = s1 - s0;
  if (!(h > 0)) {
    steps.push({ kind: "table", u: u0, residual: s0 - s });
    return finish(segment, u0);
  }
  if (arc["tableExact"][lo] === 1) {
    const base = arc.cumulativeLengths[segment]!;
    return finish(segment, traceNewtonBisection(arc, segment, s - base, u0, u1, s0 - base, s1 - base, steps));
  }
  const x = (s - s0) / h;
  const x2 = x * x;
  const x3 = x2 * x;
  let u =
    (2 * x3 - 3 * x2 + 1) * u0 +
    (x3 - 2 * x2 + x) * h * t[o + 4]! +
    (-2 * x3 + 3 * x2) * u1 +
    (x3 - x2) * h * t[o + 5]!;
  if (u < u0) u = u0;
  else if (u > u1) u = u1;
  const { dim } = arc.curve;
  const derivatives = arc["derivatives"];
  const f = s0 + shortSpeedIntegral(derivatives, dim, segment, u0, u) - s;
  steps.push({ kind: "table", u, residual: f });
  const v = speedFromCoefficients(derivatives, dim, segment, u);
  if (v > 0) {
    u -= f / v;
    if (u < u0) u = u0;
    else if (u > u1) u = u1;
    steps.push({
      kind: "correction",
      u,
      residual: s0 + shortSpeedIntegral(derivatives, dim, segment, u0, u) - s,
    });
  }
  return finish(segment, u);
}
