import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { AnimlabInputError } from "../errors.js";
import {
  type ArcLengthOptions,
  type CurveLocation,
  INVERSION_MODES,
  type InversionMode,
  type OutOfRangePolicy,
} from "./arcLengthOptions.js";
import {
  adaptiveSpeedIntegral,
  gaussSpeedIntegral,
  integrateAcrossMinima,
  lastIntegralError,
} from "./integrateSpeed.js";
import type { InversionStep } from "./inversionTrace.js";
import { invertByBisection, invertByNewton, type SegmentArcLength } from "./invertArcLength.js";
import { derivativeCoefficients, speedFromCoefficients } from "./segmentSpeed.js";
import { buildSegmentTable, STRIDE, TablePool } from "./segmentTable.js";
import { EXACT, SEGMENT_STRIDE } from "./segmentTableQuery.js";
import { speedMinima } from "./speedMinima.js";
import { invertInTable } from "./tableInversion.js";

export {
  type ArcLengthOptions,
  type CurveLocation,
  INVERSION_MODES,
  type InversionMode,
  type OutOfRangePolicy,
} from "./arcLengthOptions.js";

/**
 * Shortest segment measured; shorter ones have length 0. Below it the squared speed is
 * subnormal (2.2e-308 is the smallest normal double): see docs/reliability.md.
 */
const MIN_SEGMENT_LENGTH = 1e-150;

/**
 * Arc-length parameterization of a piecewise cubic Q(u) (the course's lab 4; Parent,
 * Computer Animation, section 3.2):
 *
 *   A(u) = integral from 0 to u of |Q'(v)| dv,   and its inverse u = A^-1(s).
 *
 * Lengths are per segment (adaptive Gauss-Legendre, see {@link integrateSpeed}); the global
 * length at (segment i, u) is the sum of the lengths of segments 0..i-1 plus A_i(u).
 * s = 0 maps exactly to the start and s = L exactly to the end. The constructor measures every
 * segment's length; the real-time table of a segment is built on the first query (or
 * arcLengthAt) that needs it, so a long path costs only what is used, and the table is a pure
 * function of the segment's coefficients and the tolerance (the same whenever it is built). Segments of zero length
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
  /** The segments' real-time tables, each built when a query first needs it. */
  private pool: TablePool;
  /** Interior speed minima of each segment (see speedMinima.ts). */
  private minima: number[][];
  /** A grid of equal cells of s over [0, L] for {@link segmentAt} (see finish()). */
  private segmentGrid = new Int32Array(0);
  private segmentGridScale = 0;

  constructor(curve: PiecewiseCubic, options: ArcLengthOptions = {}) {
    this.curve = curve;
    this.derivatives = derivativeCoefficients(curve);
    const n = curve.segmentCount;
    this.segmentLengths = new Float64Array(n);
    this.segmentErrors = new Float64Array(n);
    this.cumulativeLengths = new Float64Array(n + 1);
    this.pool = new TablePool(n);
    this.minima = new Array<number[]>(n);
    // One 8-point rule per segment: the default tolerance's estimate of L, and each segment's
    // first estimate (see buildSegment).
    const estimates = new Float64Array(n);
    for (let i = 0; i < n; i++) estimates[i] = gaussSpeedIntegral(this.derivatives, curve.dim, i, 0, 1);
    if (options.tolerance !== undefined) {
      const t = options.tolerance;
      if (typeof t !== "number" || !(t > 0) || !Number.isFinite(t)) {
        throw new AnimlabInputError("tolerance", t, "a positive finite length");
      }
      this.tolerance = t;
    } else {
      // A first estimate of L (one 8-point rule per segment) sets the default tolerance.
      let estimate = 0;
      for (let i = 0; i < n; i++) estimate += estimates[i]!;
      this.tolerance = estimate > 0 ? 1e-9 * estimate : 1e-12;
    }
    for (let i = 0; i < n; i++) this.buildSegment(i, estimates[i]!);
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
    const oldLengths = this.segmentLengths;
    const oldErrors = this.segmentErrors;
    const oldMinima = this.minima;
    this.curve = next;
    this.derivatives = derivativeCoefficients(next);
    if (!sameShape) {
      this.segmentLengths = new Float64Array(n);
      this.segmentErrors = new Float64Array(n);
      this.cumulativeLengths = new Float64Array(n + 1);
      this.pool = new TablePool(n);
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
        this.segmentLengths[i] = oldLengths[i]!;
        this.segmentErrors[i] = oldErrors[i]!;
        this.minima[i] = oldMinima[i]!;
      } else {
        this.buildSegment(i, gaussSpeedIntegral(this.derivatives, next.dim, i, 0, 1));
        this.pool.drop(i);
        rebuilt++;
      }
    }
    // Unused records of rebuilt tables are dropped once they are half the pool.
    const pool = this.pool;
    if (pool.recordCount > 2 * pool.liveRecords + 256) {
      this.pool = pool.rebuilt(n, (i) => pool.isBuilt(i));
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
        ? invertByNewton(
            this.arcOf(segment),
            local,
            0,
            1,
            0,
            this.segmentLengths[segment]!,
            this.tolerance / 8,
            steps,
          )
        : // Bisection gains one bit per step; stop well inside the tolerance.
          invertByBisection(this.arcOf(segment), local, this.tolerance / 1000, steps);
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

  /**
   * Number of intervals in the real-time tables of all segments (a measure of their memory:
   * STRIDE = 22 doubles each). Builds the tables not built yet.
   */
  get tableSize(): number {
    let count = 0;
    for (let i = 0; i < this.curve.segmentCount; i++) {
      this.tableOf(i);
      count += this.pool.countOf(i);
    }
    return count;
  }

  /** Number of segments whose real-time table has been built (tables are built on first use). */
  get builtTables(): number {
    let count = 0;
    for (let i = 0; i < this.curve.segmentCount; i++) if (this.pool.isBuilt(i)) count++;
    return count;
  }

  // ---------------------------------------------------------------------------------------

  /** The one reusable A(u) of the solvers (invertArcLength.ts), pointed at `segment`. */
  private readonly segmentArc = {
    owner: this as ArcLengthParameterization,
    segment: 0,
    speed(u: number): number {
      return speedFromCoefficients(this.owner.derivatives, this.owner.curve.dim, this.segment, u);
    },
    integral(u0: number, u1: number): number {
      return this.owner.integrate(this.segment, u0, u1);
    },
  };

  private arcOf(segment: number): SegmentArcLength {
    this.segmentArc.segment = segment;
    return this.segmentArc;
  }

  /** A_i over [u0, u1] by adaptive quadrature, split at the segment's speed minima (kinks). */
  private integrate(segment: number, u0: number, u1: number): number {
    return integrateAcrossMinima(
      this.derivatives,
      this.curve.dim,
      segment,
      this.minima[segment]!,
      u0,
      u1,
      this.tolerance / 1024,
    );
  }

  /** Builds the segment's real-time table if this is its first use. */
  private tableOf(segment: number): void {
    if (this.pool.isBuilt(segment)) return;
    buildSegmentTable(
      this.derivatives,
      this.curve.dim,
      segment,
      this.segmentLengths[segment]!,
      this.minima[segment]!,
      this.tolerance,
      this.totalLengthEstimate(),
      this.pool,
    );
  }

  /**
   * A_i(u) within the segment: the table interval's exact start length plus the integral from
   * there to u (adaptive quadrature in a leaf interval, else the fixed 8-point rule).
   */
  private localLength(segment: number, u: number): number {
    this.tableOf(segment);
    const pool = this.pool;
    const intervals = pool.records;
    let lo = pool.segments[segment * SEGMENT_STRIDE]!;
    let hi = lo + pool.segments[segment * SEGMENT_STRIDE + 1]! - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (intervals[mid * STRIDE + 2]! <= u) lo = mid;
      else hi = mid - 1;
    }
    const o = lo * STRIDE;
    const u0 = intervals[o + 2]!;
    const partial =
      intervals[o + EXACT] === 1
        ? this.integrate(segment, u0, u)
        : gaussSpeedIntegral(this.derivatives, this.curve.dim, segment, u0, u);
    return intervals[o]! + partial;
  }

  private segmentAt(s: number): number {
    const cumulative = this.cumulativeLengths;
    const n = this.curve.segmentCount;
    // The grid of equal cells of s narrows the search (see finish()).
    const grid = this.segmentGrid;
    const cells = grid.length - 1;
    // (s >= 0 here; `| 0` truncates like floor and is cheaper; cells < 2^31.)
    let c = (s * this.segmentGridScale) | 0;
    if (c >= cells) c = cells - 1;
    let lo = grid[c]!;
    let hi = grid[c + 1]!;
    // Rounding of s * scale may put s just outside its cell.
    while (lo > 0 && cumulative[lo]! > s) lo--;
    while (hi < n - 1 && cumulative[hi + 1]! <= s) hi++;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (cumulative[mid]! <= s) lo = mid;
      else hi = mid - 1;
    }
    // Skip zero-length segments (s at their start belongs to the next segment with length).
    while (lo < n - 1 && this.segmentLengths[lo] === 0) lo++;
    return lo;
  }

  private invertByTable(s: number, out: CurveLocation, steps?: InversionStep[]): CurveLocation {
    const segment = this.segmentAt(s);
    out.segment = segment;
    this.tableOf(segment);
    const local = s - this.cumulativeLengths[segment]!;
    out.u = invertInTable(this.pool, segment, local, this.arcOf(segment), this.tolerance / 8, steps);
    return out;
  }

  /** The length of one segment, exact to the tolerance (its table is built on first use). */
  private buildSegment(segment: number, estimate: number): void {
    const { dim } = this.curve;
    const minima = speedMinima(this.derivatives, dim, segment);
    this.minima[segment] = minima;
    let length = 0;
    let error = 0;
    // A segment shorter than MIN_SEGMENT_LENGTH is a point (length 0): its squared speeds are
    // subnormal, with too few significant bits for adaptive quadrature to converge.
    // `estimate` is the segment's 8-point rule over [0, 1].
    if (estimate >= MIN_SEGMENT_LENGTH) {
      let start = 0;
      for (let k = 0; k <= minima.length; k++) {
        const end = k < minima.length ? minima[k]! : 1;
        length += adaptiveSpeedIntegral(this.derivatives, dim, segment, start, end, this.tolerance / 1024);
        error += lastIntegralError();
        start = end;
      }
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
  }

  private totalLengthEstimate(): number {
    return this.tolerance / 1e-9;
  }

  /** Cumulative lengths, L, its error estimate and the segment grid. */
  private finish(): void {
    const n = this.curve.segmentCount;
    let total = 0;
    let error = 0;
    for (let i = 0; i < n; i++) {
      this.cumulativeLengths[i] = total;
      total += this.segmentLengths[i]!;
      error += this.segmentErrors[i]!;
    }
    this.cumulativeLengths[n] = total;
    this.totalLength = total;
    this.lengthError = error;
    // Four cells of s per segment: grid[c] = the last i with cumulative[i] <= the cell's start,
    // grid[cells] = n - 1.
    const cells = 4 * n;
    if (this.segmentGrid.length !== cells + 1) this.segmentGrid = new Int32Array(cells + 1);
    const grid = this.segmentGrid;
    this.segmentGridScale = total > 0 ? cells / total : 0;
    let i = 0;
    for (let c = 0; c < cells; c++) {
      const start = total > 0 ? c / this.segmentGridScale : 0;
      while (i + 1 < n && this.cumulativeLengths[i + 1]! <= start) i++;
      grid[c] = i;
    }
    grid[cells] = n - 1;
  }
}

const scratchLocation: CurveLocation = { segment: 0, u: 0 };
