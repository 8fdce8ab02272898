import { AnimlabInputError } from "../errors.js";
import {
  type ArcLengthParameterization,
  INVERSION_MODES,
  type InversionMode,
} from "./arcLengthParameterization.js";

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
  /** Table mode: the one Newton correction, with A from the interval's speed polynomial. */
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

/**
 * The inversion u = A⁻¹(s) of {@link ArcLengthParameterization.parameterAtLength}, step by
 * step, for the Motion lab's Explain panel ("the bisection or Newton steps of the current
 * frame's inversion"). The parameterization's solvers record each iterate as they go (its
 * `steps` argument), so the trace is the real inversion, not a copy of it; arclength.test.ts
 * checks the final u bit for bit against an untraced call for every mode. Out-of-range s is
 * clamped, as by default.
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
  const steps: InversionStep[] = [];
  const { segment, u } = arc.parameterAtLength(target, { segment: 0, u: 0 }, mode, "clamp", steps);
  return {
    mode,
    s: target,
    segment,
    u,
    steps,
    finalResidual: arc.arcLengthAt(segment, u) - target,
    tolerance: arc.tolerance,
  };
}
