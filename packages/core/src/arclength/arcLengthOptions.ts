// The options and result types of ArcLengthParameterization (arcLengthParameterization.ts).

/**
 * How u = A^-1(s) is solved.
 * - `newton` (default): safeguarded Newton-bisection on the segment found from the cumulative
 *   lengths, with A evaluated by adaptive quadrature (exact to the tolerance; ~µs per query).
 * - `bisection`: the course's method (bisection on u, A by quadrature); a reference.
 * - `table`: real-time. A table of (u, s, du/ds, d2u/ds2) nodes per segment (segmentTable.ts,
 *   built on the segment's first query), quintic Hermite interpolation of u(s) with
 *   du/ds = 1/|Q'(u)|, then one Newton correction whose A is the node's exact length plus the
 *   integral of a degree-7 interpolant of the speed over the short interval (checked against
 *   the interval's exact length when the table is built; no square root per query); u(s) is C1
 *   (C2 inside a segment), so the speed of an object driven through it is continuous.
 */
export type InversionMode = "newton" | "bisection" | "table";
/**
 * Every InversionMode, ArcLengthParameterization's default (`newton`) first; a motion scene's
 * `inversion` takes the same values (default `table`).
 */
export const INVERSION_MODES: readonly InversionMode[] = ["newton", "bisection", "table"];

/** What a length outside [0, L] does: clamp to the ends, throw, or wrap around (loops). */
export type OutOfRangePolicy = "clamp" | "reject" | "wrap";

/** Options of an ArcLengthParameterization. */
export interface ArcLengthOptions {
  /**
   * Absolute tolerance in length units for A(u) and for the inverse. Default: 1e-9 of the total
   * length. Kept fixed by {@link ArcLengthParameterization.update}.
   */
  tolerance?: number;
}

/**
 * A point of a piecewise curve by its segment index and local parameter u in [0, 1] (what
 * parameterAtLength returns; the global parameter is segment + u).
 */
export interface CurveLocation {
  segment: number;
  u: number;
}
