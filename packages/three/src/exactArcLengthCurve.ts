import {
  type ArcLengthOptions,
  ArcLengthParameterization,
  type CurveLocation,
  type PiecewiseCubic,
  rotationMinimizingNormals,
} from "@animlab/core";
import { Curve, Vector3 } from "three";

/**
 * A three.js `Curve<Vector3>` over an animlab spline (core's `PiecewiseCubic`, 2D or 3D; 2D
 * points get z = 0), whose arc length is exact instead of a chord table.
 *
 * three.js's `Curve` measures length with `arcLengthDivisions` (200) chords and inverts it by
 * linear interpolation, so `getPointAt`, `getSpacedPoints` and the rings of a `TubeGeometry` are
 * unevenly spaced by up to 24 % on an uneven curve (docs/performance.md). Here:
 *
 * - t ∈ [0, 1] is the spline's global parameter over its n segments: P(t) = Q_i(u) with
 *   i + u = t·n (`getPoint`, as three.js's curves use t);
 * - u ∈ [0, 1] is the fraction of the length: `getPointAt(u)` = Q(A⁻¹(u·L)), with A the arc
 *   length by adaptive Gauss–Legendre quadrature and A⁻¹ by safeguarded Newton–bisection, both
 *   to the parameterization's tolerance (1e-9 of L by default; `getUtoTmapping` is the same
 *   inversion);
 * - `getLengths(d)` are the exact lengths A(j/d) (not chord sums), `getLength()` is L;
 * - `getTangent`/`getTangentAt` are the analytic unit tangents Q′/|Q′| (three.js uses a finite
 *   difference, off by up to 0.45°);
 * - `computeFrenetFrames(segments, closed)` gives rotation-minimizing frames at equal arc lengths
 *   (core's double reflection, Wang et al. 2008), closed ones without a seam twist, with three's
 *   choice of first normal (the axis of the tangent's smallest component).
 *
 * After the spline changes, `setSpline(next)` rebuilds only the segments that changed.
 */
export class ExactArcLengthCurve extends Curve<Vector3> {
  /** The arc-length parameterization of the spline (core). */
  readonly arc: ArcLengthParameterization;
  private readonly location: CurveLocation = { segment: 0, u: 0 };
  private readonly point = [0, 0, 0];
  /** The last getLengths answer (three's own cache fields are not in its type declarations). */
  private lengths: number[] | null = null;

  constructor(spline: PiecewiseCubic, options: ArcLengthOptions = {}) {
    super();
    (this as { type: string }).type = "ExactArcLengthCurve";
    this.arc = new ArcLengthParameterization(spline, options);
  }

  /** The animlab spline the curve follows (replace it with setSpline). */
  get spline(): PiecewiseCubic {
    return this.arc.curve;
  }

  /** Replaces the spline (e.g. a control point moved); only the changed segments are rebuilt. */
  setSpline(next: PiecewiseCubic): void {
    this.arc.update(next);
    this.lengths = null;
  }

  /** P(t): t ∈ [0, 1] over the spline's global parameter. */
  override getPoint(t: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    this.locate(t);
    return this.pointAtLocation(optionalTarget);
  }

  /** The point at the fraction u of the length: Q(A⁻¹(u·L)). */
  override getPointAt(u: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    this.arc.parameterAtLength(clampUnit(u) * this.arc.totalLength, this.location);
    return this.pointAtLocation(optionalTarget);
  }

  /** The exact cumulative lengths A at t = j / divisions, j = 0 … divisions. */
  override getLengths(divisions: number = this.arcLengthDivisions): number[] {
    const cached = this.lengths;
    if (cached && cached.length === divisions + 1) return cached;
    const lengths = new Array<number>(divisions + 1);
    for (let j = 0; j <= divisions; j++) {
      this.locate(j / divisions);
      lengths[j] = this.arc.arcLengthAt(this.location.segment, this.location.u);
    }
    this.lengths = lengths;
    return lengths;
  }

  /** three's way to say the curve changed: the spline is the same object, so only the cache goes. */
  override updateArcLengths(): void {
    this.lengths = null;
  }

  override getLength(): number {
    return this.arc.totalLength;
  }

  /** t of the point at the fraction u of the length (or at `distance` when given). */
  override getUtoTmapping(u: number, distance: number | null = null): number {
    const length = this.arc.totalLength;
    const s = distance === null ? clampUnit(u) * length : Math.min(Math.max(distance, 0), length);
    this.arc.parameterAtLength(s, this.location);
    return (this.location.segment + this.location.u) / this.spline.segmentCount;
  }

  /** The unit tangent Q′/|Q′| at t (analytic). */
  override getTangent(t: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    this.locate(t);
    return this.tangentAtLocation(optionalTarget);
  }

  /** The unit tangent at the fraction u of the length (analytic). */
  override getTangentAt(u: number, optionalTarget: Vector3 = new Vector3()): Vector3 {
    this.arc.parameterAtLength(clampUnit(u) * this.arc.totalLength, this.location);
    return this.tangentAtLocation(optionalTarget);
  }

  /**
   * Rotation-minimizing frames at u = i / segments (equal arc lengths, where TubeGeometry and
   * ExtrudeGeometry place their rings), i = 0 … segments.
   */
  override computeFrenetFrames(
    segments: number,
    closed = false,
  ): { tangents: Vector3[]; normals: Vector3[]; binormals: Vector3[] } {
    const count = segments + 1;
    const points = new Float64Array(count * 3);
    const tangents = new Float64Array(count * 3);
    const fractions = new Float64Array(count);
    const scratch = new Vector3();
    for (let i = 0; i < count; i++) {
      const u = i / segments;
      fractions[i] = u;
      this.getPointAt(u, scratch);
      scratch.toArray(points, i * 3);
      this.getTangentAt(u, scratch);
      scratch.toArray(tangents, i * 3);
    }
    // three.js's first normal: perpendicular to t0, towards the axis of t0's smallest component.
    const t0 = new Vector3(tangents[0], tangents[1], tangents[2]);
    const ax = Math.abs(t0.x);
    const ay = Math.abs(t0.y);
    const az = Math.abs(t0.z);
    const axis =
      ax <= ay && ax <= az ? new Vector3(1, 0, 0) : ay <= az ? new Vector3(0, 1, 0) : new Vector3(0, 0, 1);
    const side = new Vector3().crossVectors(t0, axis).normalize();
    const first = new Vector3().crossVectors(t0, side);
    const normals = rotationMinimizingNormals(
      points,
      tangents,
      [first.x, first.y, first.z],
      closed,
      fractions,
    );
    const frames = { tangents: [] as Vector3[], normals: [] as Vector3[], binormals: [] as Vector3[] };
    for (let i = 0; i < count; i++) {
      const tangent = new Vector3(tangents[i * 3], tangents[i * 3 + 1], tangents[i * 3 + 2]);
      const normal = new Vector3(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]);
      frames.tangents.push(tangent);
      frames.normals.push(normal);
      frames.binormals.push(new Vector3().crossVectors(tangent, normal));
    }
    return frames;
  }

  override copy(source: ExactArcLengthCurve): this {
    super.copy(source);
    this.setSpline(source.spline);
    return this;
  }

  override clone(): this {
    return new ExactArcLengthCurve(this.spline, { tolerance: this.arc.tolerance }) as this;
  }

  /** (segment, u) of the global t ∈ [0, 1] into `this.location`. */
  private locate(t: number): void {
    this.spline.locate(clampUnit(t) * this.spline.segmentCount, this.location);
  }

  private pointAtLocation(target: Vector3): Vector3 {
    const spline = this.spline;
    const point = this.point;
    point[2] = 0;
    spline.pointAt(this.location.segment, this.location.u, point);
    return target.set(point[0]!, point[1]!, spline.dim === 3 ? point[2]! : 0);
  }

  private tangentAtLocation(target: Vector3): Vector3 {
    const spline = this.spline;
    const tangent = this.point;
    tangent[2] = 0;
    spline.unitTangentAt(this.location.segment, this.location.u, tangent);
    return target.set(tangent[0]!, tangent[1]!, spline.dim === 3 ? tangent[2]! : 0);
  }
}

function clampUnit(value: number): number {
  return value <= 0 ? 0 : value >= 1 ? 1 : value;
}
