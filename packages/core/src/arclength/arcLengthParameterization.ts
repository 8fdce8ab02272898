import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { AnimlabInputError } from "../errors.js";
import { gaussSpeedIntegral, integrateSpeed, shortSpeedIntegral } from "./integrateSpeed.js";
import type { InversionStep } from "./inversionTrace.js";
import { derivativeCoefficients, speedFromCoefficients } from "./segmentSpeed.js";
import { speedMinima } from "./speedMinima.js";

/**
 * How u = A^-1(s) is solved.
 * - `newton` (default): safeguarded Newton-bisection on the segment found from the cumulative
 *   lengths, with A evaluated by adaptive quadrature (exact to the tolerance; ~µs per query).
 * - `bisection`: the course's method (bisection on u, A by quadrature); a reference.
 * - `table`: real-time. A precomputed table of (u, s, du/ds) nodes per segment, cubic Hermite
 *   interpolation of u(s) with du/ds = 1/|Q'(u)|, then one Newton correction whose A is the
 *   node's exact length plus a 4-point Gauss-Legendre integral over the short interval
 *   (shortSpeedIntegral, accurate to rounding there); u(s) is C1, so the speed of an object
 *   driven through it is continuous.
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

/** Interval record in the flat table: s0, s1, u0, u1, du/ds at s0 and s1 (6 numbers). */
const STRIDE = 6;
/** Deepest subdivision of a segment while building its table (intervals of 2^-24 in u). */
const MAX_TABLE_DEPTH = 24;
/**
 * Most table intervals per segment. Ordinary segments need tens; past this (degenerate input
 * such as coordinates near the underflow limit) the rest of the segment becomes exact-solve
 * intervals, so the build time stays bounded.
 */
const MAX_INTERVALS_PER_SEGMENT = 4096;
/** Narrowest table interval in u; below it an interval is a leaf solved exactly. */
const MIN_TABLE_INTERVAL = 2 ** -30;
/**
 * Shortest segment measured; shorter ones have length 0. Below it the squared speed is
 * subnormal (2.2e-308 is the smallest normal double): see docs/reliability.md.
 */
const MIN_SEGMENT_LENGTH = 1e-150;
/** Newton/bisection iteration cap (each halves the bracket at worst: 2^-64 < 1 ulp of u). */
const MAX_ITERATIONS = 64;

interface SegmentTable {
  /** Interval records relative to the segment start (s measured from the segment's start). */
  intervals: Float64Array;
  /** 1 where the Hermite model is not trusted (zero speed inside): solved by Newton-bisection. */
  exact: Uint8Array;
}

/**
 * Arc-length parameterization of a piecewise cubic Q(u) (the course's lab 4; Parent,
 * Computer Animation, section 3.2):
 *
 *   A(u) = integral from 0 to u of |Q'(v)| dv,   and its inverse u = A^-1(s).
 *
 * Lengths are per segment (adaptive Gauss-Legendre, see {@link integrateSpeed}); the global
 * length at (segment i, u) is the sum of the lengths of segments 0..i-1 plus A_i(u).
 * s = 0 maps exactly to the start and s = L exactly to the end. Segments of zero length
 * (coincident control points) are skipped by the inverse and never produce NaN.
 */
export class ArcLengthParameterization {
  curve: PiecewiseCubic;
  readonly tolerance: number;
  /** L, the total length. */
  totalLength = 0;
  /** Estimated absolute error of L (sum of the quadrature error estimates). */
  lengthError = 0;
  /** Length of each segment. */
  segmentLengths: Float64Array;
  /** cumulativeLengths[i] = length of segments 0..i-1; cumulativeLengths[n] = L. */
  cumulativeLengths: Float64Array;
  /** Number of segments whose lengths and table were (re)computed by the last build or update. */
  rebuiltSegments = 0;

  private derivatives: Float64Array;
  private segmentErrors: Float64Array;
  private tables: SegmentTable[];
  /** Interior speed minima of each segment (see speedMinima.ts). */
  private minima: number[][];
  // Flat table over all segments (global s), rebuilt from `tables` after every change.
  private table = new Float64Array(0);
  private tableSegment = new Int32Array(0);
  private tableExact = new Uint8Array(0);
  private tableStarts = new Float64Array(0);

  constructor(curve: PiecewiseCubic, options: ArcLengthOptions = {}) {
    this.curve = curve;
    this.derivatives = derivativeCoefficients(curve);
    const n = curve.segmentCount;
    this.segmentLengths = new Float64Array(n);
    this.segmentErrors = new Float64Array(n);
    this.cumulativeLengths = new Float64Array(n + 1);
    this.tables = new Array<SegmentTable>(n);
    this.minima = new Array<number[]>(n);
    if (options.tolerance !== undefined) {
      const t = options.tolerance;
      if (typeof t !== "number" || !(t > 0) || !Number.isFinite(t)) {
        throw new AnimlabInputError("tolerance", t, "a positive finite length");
      }
      this.tolerance = t;
    } else {
      // A first estimate of L (one 8-point rule per segment) sets the default tolerance.
      let estimate = 0;
      for (let i = 0; i < n; i++) estimate += gaussSpeedIntegral(this.derivatives, curve.dim, i, 0, 1);
      this.tolerance = estimate > 0 ? 1e-9 * estimate : 1e-12;
    }
    for (let i = 0; i < n; i++) this.buildSegment(i);
    this.rebuiltSegments = n;
    this.finish();
  }

  /**
   * Replaces the curve by `next` (for example after a control point moved) and recomputes only
   * the segments whose coefficients changed: moving one control point of a Cardinal spline
   * touches at most four segments. Returns the number of segments recomputed.
   */
  update(next: PiecewiseCubic): number {
    const previous = this.curve;
    const n = next.segmentCount;
    const sameShape = next.dim === previous.dim && n === previous.segmentCount;
    const oldTables = this.tables;
    const oldLengths = this.segmentLengths;
    const oldErrors = this.segmentErrors;
    const oldMinima = this.minima;
    this.curve = next;
    this.derivatives = derivativeCoefficients(next);
    if (!sameShape) {
      this.segmentLengths = new Float64Array(n);
      this.segmentErrors = new Float64Array(n);
      this.cumulativeLengths = new Float64Array(n + 1);
      this.tables = new Array<SegmentTable>(n);
      this.minima = new Array<number[]>(n);
    }
    let rebuilt = 0;
    const block = next.dim * 4;
    for (let i = 0; i < n; i++) {
      let unchanged = sameShape;
      for (let k = 0; unchanged && k < block; k++) {
        if (next.coefficients[i * block + k] !== previous.coefficients[i * block + k]) unchanged = false;
      }
      if (unchanged) {
        this.tables[i] = oldTables[i]!;
        this.segmentLengths[i] = oldLengths[i]!;
        this.segmentErrors[i] = oldErrors[i]!;
        this.minima[i] = oldMinima[i]!;
      } else {
        this.buildSegment(i);
        rebuilt++;
      }
    }
    this.rebuiltSegments = rebuilt;
    this.finish();
    return rebuilt;
  }

  /** The global arc length at (segment, u): the length of the curve from its start to Q_i(u). */
  arcLengthAt(segment: number, u: number): number {
    if (!Number.isInteger(segment) || segment < 0 || segment >= this.curve.segmentCount) {
      throw new AnimlabInputError("segment", segment, `an integer in [0, ${this.curve.segmentCount - 1}]`);
    }
    if (!(u >= 0 && u <= 1)) throw new AnimlabInputError("u", u, "a number in [0, 1]");
    if (u === 0) return this.cumulativeLengths[segment]!;
    if (u === 1) return this.cumulativeLengths[segment + 1]!;
    return this.cumulativeLengths[segment]! + this.localLength(segment, u);
  }

  /**
   * u = A^-1(s): the (segment, u) at arc length s from the start, by the chosen mode. The
   * result satisfies |A(segment, u) - s| <= tolerance (newton, bisection) or about 1e-3 of it
   * (table; see docs/math/arclength.md). With `steps`, each iterate u_k and its residual
   * A(u_k) − s is appended to it as the solver goes (the Explain panel's trace; see
   * inversionTrace.ts): the same code path, so the trace is exactly the real inversion.
   */
  parameterAtLength(
    s: number,
    out: CurveLocation = { segment: 0, u: 0 },
    mode: InversionMode = "newton",
    outOfRange: OutOfRangePolicy = "clamp",
    steps?: InversionStep[],
  ): CurveLocation {
    const length = this.totalLength;
    let target = s;
    if (!Number.isFinite(target)) throw new AnimlabInputError("s", s, "a finite length");
    if (target < 0 || target > length) {
      if (outOfRange === "reject") throw new AnimlabInputError("s", s, `a length in [0, ${length}]`);
      if (outOfRange === "wrap" && length > 0) {
        target = target - Math.floor(target / length) * length;
        if (target >= length) target = 0;
      } else target = target < 0 ? 0 : length;
    }
    const last = this.curve.segmentCount - 1;
    if (target <= 0) {
      out.segment = 0;
      out.u = 0;
      return out;
    }
    if (target >= length) {
      out.segment = last;
      out.u = 1;
      return out;
    }
    if (mode === "table") return this.invertByTable(target, out, steps);
    if (mode !== "newton" && mode !== "bisection") {
      throw new AnimlabInputError("mode", mode, `one of ${INVERSION_MODES.map((m) => `"${m}"`).join(", ")}`);
    }
    // The segment containing s: the last i with cumulative[i] <= s and a positive length.
    const segment = this.segmentAt(target);
    const local = target - this.cumulativeLengths[segment]!;
    out.segment = segment;
    out.u =
      mode === "newton"
        ? this.solveNewtonBisection(segment, local, 0, 1, 0, this.segmentLengths[segment]!, steps)
        : this.solveBisection(segment, local, steps);
    return out;
  }

  /** Q(A^-1(s)): the point at arc length s (see {@link parameterAtLength}). */
  pointAtLength(
    s: number,
    out: Float64Array | number[],
    mode: InversionMode = "newton",
    outOfRange: OutOfRangePolicy = "clamp",
  ): Float64Array | number[] {
    this.parameterAtLength(s, scratchLocation, mode, outOfRange);
    return this.curve.pointAt(scratchLocation.segment, scratchLocation.u, out);
  }

  /** Number of intervals in the real-time table (a measure of its memory: 6 doubles each). */
  get tableSize(): number {
    return this.tableSegment.length;
  }

  // ---------------------------------------------------------------------------------------

  private speed(segment: number, u: number): number {
    return speedFromCoefficients(this.derivatives, this.curve.dim, segment, u);
  }

  /** |d|Q'|/du| = |Q' · Q''| / |Q'| (0 where the speed is 0). */
  private speedDerivative(segment: number, u: number): number {
    const { dim } = this.curve;
    const d = this.derivatives;
    let dot = 0;
    let squared = 0;
    for (let axis = 0; axis < dim; axis++) {
      const o = (segment * dim + axis) * 3;
      const first = (d[o]! * u + d[o + 1]!) * u + d[o + 2]!;
      const second = 2 * d[o]! * u + d[o + 1]!;
      dot += first * second;
      squared += first * first;
    }
    return squared > 0 ? Math.abs(dot) / Math.sqrt(squared) : 0;
  }

  /** A_i over [u0, u1] by adaptive quadrature, split at the segment's speed minima (kinks). */
  private integrate(segment: number, u0: number, u1: number): number {
    const minima = this.minima[segment]!;
    const tol = this.tolerance / 1024;
    let total = 0;
    let start = u0;
    for (const m of minima) {
      if (m <= start || m >= u1) continue;
      total += integrateSpeed(this.derivatives, this.curve.dim, segment, start, m, tol).value;
      start = m;
    }
    return total + integrateSpeed(this.derivatives, this.curve.dim, segment, start, u1, tol).value;
  }

  /** A_i(u) within the segment, from the table interval containing u (8-point rule). */
  private localLength(segment: number, u: number): number {
    const { intervals, exact } = this.tables[segment]!;
    const count = exact.length;
    let lo = 0;
    let hi = count - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (intervals[mid * STRIDE + 2]! <= u) lo = mid;
      else hi = mid - 1;
    }
    const o = lo * STRIDE;
    const u0 = intervals[o + 2]!;
    const partial =
      exact[lo] === 1
        ? this.integrate(segment, u0, u)
        : gaussSpeedIntegral(this.derivatives, this.curve.dim, segment, u0, u);
    return intervals[o]! + partial;
  }

  private segmentAt(s: number): number {
    const cumulative = this.cumulativeLengths;
    const n = this.curve.segmentCount;
    let lo = 0;
    let hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (cumulative[mid]! <= s) lo = mid;
      else hi = mid - 1;
    }
    // Skip zero-length segments (s at their start belongs to the next segment with length).
    while (lo < n - 1 && this.segmentLengths[lo] === 0) lo++;
    return lo;
  }

  /**
   * Safeguarded Newton-bisection for A_i(u) = target on [lo, hi] with A_i(lo) = sLo,
   * A_i(hi) = sHi (Press et al., Numerical Recipes, "rtsafe"): a Newton step
   * u <- u - (A(u) - target) / |Q'(u)| is taken when it stays inside the bracket, a bisection
   * otherwise, and the bracket shrinks every iteration. A at each new iterate is the previous
   * value plus the integral between the two iterates. `steps`, if given, records each iterate.
   */
  private solveNewtonBisection(
    segment: number,
    target: number,
    lo: number,
    hi: number,
    sLo: number,
    sHi: number,
    steps?: InversionStep[],
  ): number {
    if (sHi - sLo <= 0) {
      steps?.push({ kind: "start", u: lo, residual: sLo - target });
      return lo;
    }
    let u = lo + ((target - sLo) / (sHi - sLo)) * (hi - lo);
    let a = sLo + this.integrate(segment, lo, u);
    steps?.push({ kind: "start", u, residual: a - target });
    const stop = this.tolerance / 8;
    for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
      const f = a - target;
      const v = this.speed(segment, u);
      if (Math.abs(f) <= stop) {
        // Converged to the tolerance: one last Newton step (quadratic convergence) takes the
        // residual to rounding level at the cost of one speed evaluation.
        // Taken only when the step is tiny (near a zero of the speed f / v is no longer a
        // good step).
        const step = v > 0 ? f / v : 0;
        if (Math.abs(step) <= 1e-6 && u - step >= lo && u - step <= hi) {
          const polished = u - step;
          if (steps !== undefined) {
            // Not part of the solve: A at the polished u, for the trace's last line.
            const aPolished =
              polished > u
                ? a + this.integrate(segment, u, polished)
                : a - this.integrate(segment, polished, u);
            steps.push({ kind: "polish", u: polished, residual: aPolished - target });
          }
          u = polished;
        }
        break;
      }
      if (f < 0) lo = u;
      else hi = u;
      if (hi - lo <= Number.EPSILON * 4) break;
      let next = v > 0 ? u - f / v : Number.NaN;
      const newtonInside = next > lo && next < hi;
      if (!newtonInside) next = (lo + hi) / 2;
      a += next > u ? this.integrate(segment, u, next) : -this.integrate(segment, next, u);
      u = next;
      steps?.push({ kind: newtonInside ? "newton" : "bisection", u, residual: a - target });
    }
    return u;
  }

  /** The course's bisection: halve [lo, hi] until |A(u) - s| <= tolerance. */
  private solveBisection(segment: number, target: number, steps?: InversionStep[]): number {
    let lo = 0;
    let hi = 1;
    let aLo = 0;
    let u = 0.5;
    // Bisection gains one bit per step; stop well inside the tolerance (1e-12 of L by default).
    const stop = this.tolerance / 1000;
    for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
      u = (lo + hi) / 2;
      const a = aLo + this.integrate(segment, lo, u);
      const f = a - target;
      steps?.push({ kind: "bisection", u, residual: f });
      if (Math.abs(f) <= stop || hi - lo <= Number.EPSILON * 4) break;
      if (f < 0) {
        lo = u;
        aLo = a;
      } else hi = u;
    }
    return u;
  }

  private invertByTable(s: number, out: CurveLocation, steps?: InversionStep[]): CurveLocation {
    const starts = this.tableStarts;
    let lo = 0;
    let hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid]! <= s) lo = mid;
      else hi = mid - 1;
    }
    const t = this.table;
    const o = lo * STRIDE;
    const s0 = t[o]!;
    const s1 = t[o + 1]!;
    const u0 = t[o + 2]!;
    const u1 = t[o + 3]!;
    const segment = this.tableSegment[lo]!;
    out.segment = segment;
    const h = s1 - s0;
    if (!(h > 0)) {
      steps?.push({ kind: "table", u: u0, residual: s0 - s });
      out.u = u0;
      return out;
    }
    if (this.tableExact[lo] === 1) {
      const base = this.cumulativeLengths[segment]!;
      out.u = this.solveNewtonBisection(segment, s - base, u0, u1, s0 - base, s1 - base, steps);
      return out;
    }
    // Cubic Hermite interpolation of u(s) on [s0, s1] with slopes du/ds = 1/|Q'(u)|.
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
    // One Newton correction: u <- u - (A(u) - s) / |Q'(u)|, A(u) = s0 + G4(u0, u).
    const { dim } = this.curve;
    const f = s0 + shortSpeedIntegral(this.derivatives, dim, segment, u0, u) - s;
    steps?.push({ kind: "table", u, residual: f });
    const v = speedFromCoefficients(this.derivatives, dim, segment, u);
    if (v > 0) {
      u -= f / v;
      if (u < u0) u = u0;
      else if (u > u1) u = u1;
      steps?.push({
        kind: "correction",
        u,
        residual: s0 + shortSpeedIntegral(this.derivatives, dim, segment, u0, u) - s,
      });
    }
    out.u = u;
    return out;
  }

  private buildSegment(segment: number): void {
    const minima = speedMinima(this.derivatives, this.curve.dim, segment);
    this.minima[segment] = minima;
    const breaks = [0, ...minima, 1];
    let length = 0;
    let error = 0;
    // A segment shorter than MIN_SEGMENT_LENGTH is a point (length 0): its squared speeds are
    // subnormal, with too few significant bits for adaptive quadrature to converge.
    const resolvable =
      gaussSpeedIntegral(this.derivatives, this.curve.dim, segment, 0, 1) >= MIN_SEGMENT_LENGTH;
    for (let k = 0; resolvable && k + 1 < breaks.length; k++) {
      const piece = integrateSpeed(
        this.derivatives,
        this.curve.dim,
        segment,
        breaks[k]!,
        breaks[k + 1]!,
        this.tolerance / 1024,
      );
      length += piece.value;
      error += piece.error;
    }
    if (!Number.isFinite(length)) {
      // Coordinates or tangents so large (or knots so close) that the speed overflows.
      throw new AnimlabInputError(
        `curve segment ${segment}`,
        length,
        "of finite length (its speed overflows double precision: coordinates or tangents too large)",
      );
    }
    this.segmentLengths[segment] = length;
    this.segmentErrors[segment] = error;
    this.tables[segment] = this.buildTable(segment, length, minima);
  }

  /**
   * Subdivides [0, 1] until the cubic Hermite model of u(s) on every interval is within
   * `modelTolerance` (in length units) at the interval's quarter and mid points; intervals
   * where the speed vanishes at an end (a cusp or a stationary point) are subdivided to the
   * depth limit and then flagged for the Newton-bisection solver.
   */
  private buildTable(segment: number, length: number, minima: number[]): SegmentTable {
    const records: number[] = [];
    const exact: number[] = [];
    if (!(length > 0)) {
      records.push(0, 0, 0, 1, 0, 0);
      exact.push(0);
      return { intervals: new Float64Array(records), exact: new Uint8Array(exact) };
    }
    // The model error before the Newton step; one step squares the relative error, so 1e-6 of
    // the length leaves ~1e-11 of it after (measured in bench/arclength.bench.mjs).
    const modelTolerance = Math.max(1e-6 * this.totalLengthEstimate(), this.tolerance, 1e-9 * length);
    // Tolerance after the Newton step, never below rounding level of the segment's length.
    const newtonTolerance = Math.max(this.tolerance / 64, 64 * Number.EPSILON * length);
    const tinySpeed = 1e-9 * length;
    const refine = (
      u0: number,
      s0: number,
      v0: number,
      u1: number,
      s1: number,
      v1: number,
      depth: number,
    ) => {
      const uq1 = 0.75 * u0 + 0.25 * u1;
      const um = 0.5 * (u0 + u1);
      const uq3 = 0.25 * u0 + 0.75 * u1;
      const sq1 = s0 + this.integrate(segment, u0, uq1);
      const sm = sq1 + this.integrate(segment, uq1, um);
      const sq3 = sm + this.integrate(segment, um, uq3);
      const vm = this.speed(segment, um);
      let trusted = v0 > tinySpeed && v1 > tinySpeed && s1 > s0;
      if (trusted) {
        const h = s1 - s0;
        const m0 = 1 / v0;
        const m1 = 1 / v1;
        const model = (s: number) => {
          const x = (s - s0) / h;
          const x2 = x * x;
          const x3 = x2 * x;
          return (
            (2 * x3 - 3 * x2 + 1) * u0 +
            (x3 - 2 * x2 + x) * h * m0 +
            (-2 * x3 + 3 * x2) * u1 +
            (x3 - x2) * h * m1
          );
        };
        const vq1 = this.speed(segment, uq1);
        const vq3 = this.speed(segment, uq3);
        const du1 = Math.abs(model(sq1) - uq1);
        const du2 = Math.abs(model(sm) - um);
        const du3 = Math.abs(model(sq3) - uq3);
        const error = Math.max(du1 * vq1, du2 * vm, du3 * vq3);
        // After the query's Newton step the error in length is about |v'| du^2 / 2, with
        // v' = d|Q'|/du (Newton's quadratic error term for A(u) - s, whose second derivative is
        // v'). Both it and the model error itself must be small.
        const afterNewton =
          0.5 *
          Math.max(
            this.speedDerivative(segment, uq1) * du1 * du1,
            this.speedDerivative(segment, um) * du2 * du2,
            this.speedDerivative(segment, uq3) * du3 * du3,
          );
        // The speed must also be nearly constant across the interval (within a factor of
        // 2), so that the three check points represent it.
        const fastest = Math.max(v0, v1, vm, vq1, vq3);
        const slowest = Math.min(v0, v1, vm, vq1, vq3);
        trusted = error <= modelTolerance && afterNewton <= newtonTolerance && fastest <= 2 * slowest;
      }
      const budgetSpent = exact.length >= MAX_INTERVALS_PER_SEGMENT;
      if (trusted || depth >= MAX_TABLE_DEPTH || u1 - u0 <= MIN_TABLE_INTERVAL || budgetSpent) {
        records.push(s0, s1, u0, u1, v0 > 0 ? 1 / v0 : 0, v1 > 0 ? 1 / v1 : 0);
        exact.push(trusted ? 0 : 1);
        return;
      }
      refine(u0, s0, v0, um, sm, vm, depth + 1);
      refine(um, sm, vm, u1, s1, v1, depth + 1);
    };
    // Speed minima are forced nodes, so that no interval's 8-point rule straddles a kink.
    const breaks = [0, ...minima, 1];
    let s0 = 0;
    for (let k = 0; k + 1 < breaks.length; k++) {
      const u0 = breaks[k]!;
      const u1 = breaks[k + 1]!;
      const s1 = k + 2 === breaks.length ? length : s0 + this.integrate(segment, u0, u1);
      refine(u0, s0, this.speed(segment, u0), u1, s1, this.speed(segment, u1), 0);
      s0 = s1;
    }
    return { intervals: new Float64Array(records), exact: new Uint8Array(exact) };
  }

  private totalLengthEstimate(): number {
    return this.tolerance / 1e-9;
  }

  /** Cumulative lengths and the flat global table. */
  private finish(): void {
    const n = this.curve.segmentCount;
    let total = 0;
    let error = 0;
    let intervals = 0;
    for (let i = 0; i < n; i++) {
      this.cumulativeLengths[i] = total;
      total += this.segmentLengths[i]!;
      error += this.segmentErrors[i]!;
      intervals += this.tables[i]!.exact.length;
    }
    this.cumulativeLengths[n] = total;
    this.totalLength = total;
    this.lengthError = error;
    this.table = new Float64Array(intervals * STRIDE);
    this.tableSegment = new Int32Array(intervals);
    this.tableExact = new Uint8Array(intervals);
    this.tableStarts = new Float64Array(intervals);
    let w = 0;
    for (let i = 0; i < n; i++) {
      const { intervals: records, exact } = this.tables[i]!;
      const base = this.cumulativeLengths[i]!;
      const segmentEnd = this.cumulativeLengths[i + 1]!;
      for (let k = 0; k < exact.length; k++) {
        const o = k * STRIDE;
        const to = w * STRIDE;
        this.table[to] = base + records[o]!;
        // The last interval ends exactly where the next segment starts.
        this.table[to + 1] = k === exact.length - 1 ? segmentEnd : base + records[o + 1]!;
        this.table[to + 2] = records[o + 2]!;
        this.table[to + 3] = records[o + 3]!;
        this.table[to + 4] = records[o + 4]!;
        this.table[to + 5] = records[o + 5]!;
        this.tableSegment[w] = i;
        this.tableExact[w] = exact[k]!;
        this.tableStarts[w] = this.table[to]!;
        w++;
      }
    }
  }
}

const scratchLocation: CurveLocation = { segment: 0, u: 0 };
