import { AnimlabInputError } from "../errors.js";
import type { Dimension } from "../geometry/pointList.js";

/**
 * A piecewise cubic curve in power form: on segment i, for u in [0, 1],
 *
 *   P_i(u) = a_i u^3 + b_i u^2 + c_i u + d_i
 *
 * with one (a, b, c, d) per coordinate. Every spline in animlab (Cardinal, Catmull-Rom with
 * alpha parameterization, Kochanek-Bartels) is built once into this form; evaluation, analytic
 * derivatives, curvature and sampling are then shared.
 *
 * Storage: `coefficients[(segment * dim + axis) * 4 + j]`, j = 0..3 for a, b, c, d.
 * `segmentEnds[segment * dim + axis]` holds the exact end point of each segment (the control
 * point the segment interpolates at u = 1), so that evaluation at u = 1 returns that point bit
 * for bit instead of a + b + c + d with rounding.
 *
 * All evaluation methods write into a caller-supplied `out` array (gl-matrix style) and return
 * it; they allocate nothing.
 */
export class PiecewiseCubic {
  readonly dim: Dimension;
  readonly segmentCount: number;
  readonly closed: boolean;
  readonly coefficients: Float64Array;
  readonly segmentEnds: Float64Array;

  constructor(
    dim: Dimension,
    segmentCount: number,
    closed: boolean,
    coefficients: Float64Array,
    segmentEnds: Float64Array,
  ) {
    if (coefficients.length !== segmentCount * dim * 4) {
      throw new AnimlabInputError(
        "coefficients",
        coefficients,
        `of length segmentCount * dim * 4 = ${segmentCount * dim * 4}`,
      );
    }
    if (segmentEnds.length !== segmentCount * dim) {
      throw new AnimlabInputError(
        "segmentEnds",
        segmentEnds,
        `of length segmentCount * dim = ${segmentCount * dim}`,
      );
    }
    this.dim = dim;
    this.segmentCount = segmentCount;
    this.closed = closed;
    this.coefficients = coefficients;
    this.segmentEnds = segmentEnds;
  }

  private checkSegment(segment: number): void {
    if (!Number.isInteger(segment) || segment < 0 || segment >= this.segmentCount) {
      throw new AnimlabInputError("segment", segment, `an integer in [0, ${this.segmentCount - 1}]`);
    }
  }

  /** P_i(u), by Horner's rule ((a u + b) u + c) u + d. u = 1 returns the exact segment end. */
  pointAt(segment: number, u: number, out: Float64Array | number[]): Float64Array | number[] {
    this.checkSegment(segment);
    const { dim, coefficients: k } = this;
    if (u === 1) {
      for (let axis = 0; axis < dim; axis++) out[axis] = this.segmentEnds[segment * dim + axis]!;
      return out;
    }
    for (let axis = 0; axis < dim; axis++) {
      const o = (segment * dim + axis) * 4;
      out[axis] = ((k[o]! * u + k[o + 1]!) * u + k[o + 2]!) * u + k[o + 3]!;
    }
    return out;
  }

  /** P_i'(u) = 3a u^2 + 2b u + c (derivative with respect to the segment parameter u). */
  derivativeAt(segment: number, u: number, out: Float64Array | number[]): Float64Array | number[] {
    this.checkSegment(segment);
    const { dim, coefficients: k } = this;
    for (let axis = 0; axis < dim; axis++) {
      const o = (segment * dim + axis) * 4;
      out[axis] = (3 * k[o]! * u + 2 * k[o + 1]!) * u + k[o + 2]!;
    }
    return out;
  }

  /** P_i''(u) = 6a u + 2b. */
  secondDerivativeAt(segment: number, u: number, out: Float64Array | number[]): Float64Array | number[] {
    this.checkSegment(segment);
    const { dim, coefficients: k } = this;
    for (let axis = 0; axis < dim; axis++) {
      const o = (segment * dim + axis) * 4;
      out[axis] = 6 * k[o]! * u + 2 * k[o + 1]!;
    }
    return out;
  }

  /** |P_i'(u)|, the speed with respect to u. */
  speedAt(segment: number, u: number): number {
    this.derivativeAt(segment, u, scratchA);
    return this.dim === 2
      ? Math.hypot(scratchA[0]!, scratchA[1]!)
      : Math.hypot(scratchA[0]!, scratchA[1]!, scratchA[2]!);
  }

  /**
   * Unit tangent. Where the speed |P'| is zero (a cusp, or a segment between coincident
   * points) the direction is the limit of P'/|P'|, which is the direction of the first
   * non-vanishing higher derivative: P'' and then P''' = 6a. A segment that is a single
   * point (all derivatives zero) has the zero vector as its tangent.
   */
  unitTangentAt(segment: number, u: number, out: Float64Array | number[]): Float64Array | number[] {
    const { dim } = this;
    this.derivativeAt(segment, u, out);
    if (normalizeInPlace(out, dim)) return out;
    this.secondDerivativeAt(segment, u, out);
    if (normalizeInPlace(out, dim)) return out;
    const k = this.coefficients;
    for (let axis = 0; axis < dim; axis++) out[axis] = 6 * k[(segment * dim + axis) * 4]!;
    if (normalizeInPlace(out, dim)) return out;
    for (let axis = 0; axis < dim; axis++) out[axis] = 0;
    return out;
  }

  /**
   * Curvature. In 2D the signed curvature (x'y'' - y'x'') / |P'|^3 (positive turning
   * counter-clockwise); in 3D the unsigned |P' x P''| / |P'|^3. Computed as
   * (T x P'') / |P'|^2 with the unit tangent T = P'/|P'|, which avoids underflow of |P'|^3.
   * Where |P'| = 0, or is so small that the value overflows, the curvature is undefined and 0
   * is returned (documented convention: never NaN or infinity).
   */
  curvatureAt(segment: number, u: number): number {
    const d1 = this.derivativeAt(segment, u, scratchA);
    const d2 = this.secondDerivativeAt(segment, u, scratchB);
    if (this.dim === 2) {
      const speed = Math.hypot(d1[0]!, d1[1]!);
      if (speed === 0) return 0;
      const cross = (d1[0]! / speed) * d2[1]! - (d1[1]! / speed) * d2[0]!;
      return finiteOrZero(cross / speed / speed);
    }
    const speed = Math.hypot(d1[0]!, d1[1]!, d1[2]!);
    if (speed === 0) return 0;
    const tx = d1[0]! / speed;
    const ty = d1[1]! / speed;
    const tz = d1[2]! / speed;
    const cx = ty * d2[2]! - tz * d2[1]!;
    const cy = tz * d2[0]! - tx * d2[2]!;
    const cz = tx * d2[1]! - ty * d2[0]!;
    return finiteOrZero(Math.hypot(cx, cy, cz) / speed / speed);
  }

  /**
   * Maps a global parameter t in [0, segmentCount] to (segment, u): segment = floor(t),
   * u = t - segment, with t = segmentCount mapping to the end of the last segment (u = 1).
   * Values outside the range are clamped.
   */
  locate(t: number, out: { segment: number; u: number }): { segment: number; u: number } {
    if (!(t > 0)) {
      out.segment = 0;
      out.u = 0;
    } else if (t >= this.segmentCount) {
      out.segment = this.segmentCount - 1;
      out.u = 1;
    } else {
      const segment = Math.floor(t);
      out.segment = segment;
      out.u = t - segment;
    }
    return out;
  }

  /** The point at a global parameter t in [0, segmentCount] (see {@link locate}). */
  pointAtParameter(t: number, out: Float64Array | number[]): Float64Array | number[] {
    this.locate(t, scratchLocation);
    return this.pointAt(scratchLocation.segment, scratchLocation.u, out);
  }

  /** The four power-form coefficients (a, b, c, d) of one axis of one segment. */
  segmentCoefficients(segment: number, axis: number): [number, number, number, number] {
    this.checkSegment(segment);
    const o = (segment * this.dim + axis) * 4;
    const k = this.coefficients;
    return [k[o]!, k[o + 1]!, k[o + 2]!, k[o + 3]!];
  }
}

// Module-level scratch storage (never escapes a call).
const scratchA = new Float64Array(3);
const scratchB = new Float64Array(3);
const scratchLocation = { segment: 0, u: 0 };

function finiteOrZero(value: number): number {
  return Number.isFinite(value) ? value : 0;
}

function normalizeInPlace(v: Float64Array | number[], dim: number): boolean {
  const length = dim === 2 ? Math.hypot(v[0]!, v[1]!) : Math.hypot(v[0]!, v[1]!, v[2]!);
  if (!(length > 0) || !Number.isFinite(length)) return false;
  for (let axis = 0; axis < dim; axis++) v[axis] = v[axis]! / length;
  return true;
}
