import { edgeCount, edgePolar } from "../morph/polygon.js";

/**
 * How a student's vector (polar) interpolation may treat the edge angles θ = atan2(dy, dx):
 * - `atan2`: θ interpolated as atan2 gives it, in (−π, π], with no unwrapping, so an edge whose
 *   angle crosses the ±π cut turns the long way round;
 * - `degrees-as-radians`: θ converted to degrees (θ·180/π), interpolated, and given to cos/sin,
 *   which take radians;
 * - `radians-as-degrees`: θ from atan2 (radians) converted again with θ·π/180 before cos/sin, as if it
 *   were in degrees.
 */
export type AngleHandling = "atan2" | "degrees-as-radians" | "radians-as-degrees";

/**
 * The course's vector in-between at t of two outlines (flat xy, the same point count), written
 * as a student's program computes it (the guide, section 3.2.2): each edge P(i+1) − P(i) in polar
 * form (r, θ), r and θ interpolated linearly, r_t = (1 − t) r0 + t r1, θ_t = (1 − t) θ0 + t θ1,
 * and the edges chained head to tail from the first point, itself interpolated linearly. This
 * is a model of a student's possible mistakes (see {@link AngleHandling}), not animlab's vector
 * method (morph/methods.ts), which unwraps the angles by the mean rotation.
 */
export function vectorInbetween(
  start: ArrayLike<number>,
  end: ArrayLike<number>,
  closed: boolean,
  t: number,
  angles: AngleHandling,
  out: Float64Array,
): Float64Array {
  const n = start.length / 2;
  const m = edgeCount(n, closed);
  const r0 = new Float64Array(m);
  const a0 = new Float64Array(m);
  const r1 = new Float64Array(m);
  const a1 = new Float64Array(m);
  edgePolar(start, closed, r0, a0);
  edgePolar(end, closed, r1, a1);
  const toDegrees = 180 / Math.PI;
  out[0] = (1 - t) * start[0]! + t * end[0]!;
  out[1] = (1 - t) * start[1]! + t * end[1]!;
  for (let i = 0; i + 1 < n; i++) {
    const r = (1 - t) * r0[i]! + t * r1[i]!;
    let theta: number;
    if (angles === "degrees-as-radians") theta = (1 - t) * a0[i]! * toDegrees + t * a1[i]! * toDegrees;
    else if (angles === "radians-as-degrees") theta = (((1 - t) * a0[i]! + t * a1[i]!) * Math.PI) / 180;
    else theta = (1 - t) * a0[i]! + t * a1[i]!;
    out[2 * i + 2] = out[2 * i]! + r * Math.cos(theta);
    out[2 * i + 3] = out[2 * i + 1]! + r * Math.sin(theta);
  }
  return out;
}
