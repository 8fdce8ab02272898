import { cardinalSpline } from "../curves/cardinal.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { AnimlabInputError } from "../errors.js";
import type { DistanceTimeFunction, DistanceTimeKey } from "../timing/distanceTime.js";

/**
 * The course's velocity curve V(u) = (T(u), s(u)): a planar parametric curve in (time,
 * distance) space through keys the user edits, here a Cardinal spline (tau, default 0.5) with
 * duplicated end points. For a frame at time t the curve is solved for T(u) = t and s = s(u) is
 * the distance; v = ds/dt = s'(u) / T'(u) and a = (s'' T' - s' T'') / T'^3.
 *
 * T must increase along the curve (time cannot go back): every segment's T'(u), a quadratic,
 * is checked to be positive on [0, 1] (at both ends and at its vertex), and a curve that fails
 * is rejected with an error naming the keys of the failing segment. Keys must start at t = 0
 * and end at t = 1 with strictly increasing t. Distances may go back (an object may reverse).
 */
export class VelocityCurve implements DistanceTimeFunction {
  readonly keys: readonly DistanceTimeKey[];
  readonly curve: PiecewiseCubic;
  private readonly scratch = new Float64Array(2);
  private readonly location = { segment: 0, u: 0 };

  constructor(keys: readonly DistanceTimeKey[], tension = 0.5) {
    if (!Array.isArray(keys) || keys.length < 2) {
      throw new AnimlabInputError("keys", keys, "an array of at least 2 (t, s) keys");
    }
    keys.forEach((key, i) => {
      for (const name of ["t", "s"] as const) {
        const value = key?.[name];
        if (typeof value !== "number" || !Number.isFinite(value) || value < 0 || value > 1) {
          throw new AnimlabInputError(`keys[${i}].${name}`, value, "a finite number in [0, 1]");
        }
      }
      if (i > 0 && !(key.t > keys[i - 1]!.t)) {
        throw new AnimlabInputError(
          `keys[${i}].t`,
          key.t,
          `greater than keys[${i - 1}].t (${keys[i - 1]!.t})`,
        );
      }
    });
    if (keys[0]!.t !== 0)
      throw new AnimlabInputError("keys[0].t", keys[0]!.t, "0 (the curve starts at time 0)");
    const last = keys.length - 1;
    if (keys[last]!.t !== 1)
      throw new AnimlabInputError(`keys[${last}].t`, keys[last]!.t, "1 (the curve ends at the end time)");
    this.keys = keys.map((k) => ({ t: k.t, s: k.s }));
    this.curve = cardinalSpline(
      keys.map((k) => [k.t, k.s]),
      { tension },
    );
    for (let segment = 0; segment < this.curve.segmentCount; segment++) {
      const [a, b, c] = this.curve.segmentCoefficients(segment, 0);
      // T'(u) = 3a u^2 + 2b u + c; its minimum on [0, 1] is at an end or at u* = -b / (3a).
      const derivative = (u: number) => (3 * a * u + 2 * b) * u + c;
      let minimum = Math.min(derivative(0), derivative(1));
      if (a > 0) {
        const vertex = -b / (3 * a);
        if (vertex > 0 && vertex < 1) minimum = Math.min(minimum, derivative(vertex));
      }
      if (!(minimum > 0)) {
        throw new AnimlabInputError(
          `keys[${segment}..${segment + 1}]`,
          [keys[segment]!.t, keys[segment + 1]!.t],
          "keys whose spline keeps time increasing (T'(u) > 0); move the keys apart in time or lower the tension",
          ["keys", segment],
        );
      }
    }
  }

  /**
   * Segments on which the distance decreases somewhere (s'(u) < 0): the object moves backwards
   * there. A Cardinal spline through increasing distances can still dip between unevenly
   * spaced keys; the studio warns about these segments instead of hiding the dip.
   */
  backwardSegments(): number[] {
    const out: number[] = [];
    for (let segment = 0; segment < this.curve.segmentCount; segment++) {
      const [a, b, c] = this.curve.segmentCoefficients(segment, 1);
      const derivative = (u: number) => (3 * a * u + 2 * b) * u + c;
      let minimum = Math.min(derivative(0), derivative(1));
      if (a > 0) {
        const vertex = -b / (3 * a);
        if (vertex > 0 && vertex < 1) minimum = Math.min(minimum, derivative(vertex));
      }
      if (minimum < 0) out.push(segment);
    }
    return out;
  }

  /** The (segment, u) where T(u) = t, by safeguarded Newton-bisection on the monotone cubic. */
  private solve(t: number): { segment: number; u: number } {
    const keys = this.keys;
    const x = t <= 0 ? 0 : t >= 1 ? 1 : t;
    let segment = 0;
    while (segment < keys.length - 2 && keys[segment + 1]!.t <= x) segment++;
    const [a, b, c, d] = this.curve.segmentCoefficients(segment, 0);
    const t0 = keys[segment]!.t;
    const t1 = keys[segment + 1]!.t;
    let lo = 0;
    let hi = 1;
    let u = (x - t0) / (t1 - t0);
    for (let iteration = 0; iteration < 60; iteration++) {
      const f = ((a * u + b) * u + c) * u + d - x;
      if (f === 0) break;
      if (f < 0) lo = u;
      else hi = u;
      if (hi - lo <= 2 * Number.EPSILON) break;
      const derivative = (3 * a * u + 2 * b) * u + c;
      let next = u - f / derivative;
      if (!(next > lo && next < hi)) next = (lo + hi) / 2;
      if (Math.abs(next - u) <= Number.EPSILON) {
        u = next;
        break;
      }
      u = next;
    }
    this.location.segment = segment;
    this.location.u = x === 1 ? 1 : x === 0 ? 0 : u;
    return this.location;
  }

  distance(t: number): number {
    const { segment, u } = this.solve(t);
    return this.curve.pointAt(segment, u, this.scratch)[1]!;
  }

  velocity(t: number): number {
    const { segment, u } = this.solve(t);
    const d = this.curve.derivativeAt(segment, u, this.scratch);
    return d[1]! / d[0]!;
  }

  acceleration(t: number): number {
    const { segment, u } = this.solve(t);
    const d1 = this.curve.derivativeAt(segment, u, this.scratch);
    const tp = d1[0]!;
    const sp = d1[1]!;
    const d2 = this.curve.secondDerivativeAt(segment, u, this.scratch);
    const acceleration = (d2[1]! * tp - sp * d2[0]!) / (tp * tp * tp);
    // Where T'(u) is so small (a tension near 5e-324) that T'^3 underflows, 0/0 or x/0: the
    // acceleration is 0 by convention there, like curvature at zero speed (docs/reliability.md).
    return Number.isFinite(acceleration) ? acceleration : 0;
  }
}
