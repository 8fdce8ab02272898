import { wrapAngle } from "./polygon.js";

/**
 * The rule that makes vector interpolation turn a shape as one piece.
 *
 * Interpolating each edge's angle on its own, by the shorter way round, tears a shape apart
 * when it turns by about half a turn: some edges go clockwise, others counter-clockwise (the
 * course's pencil facing the other way). Instead the whole shape first gets one rotation, the
 * length-weighted mean of its edges' rotations,
 *
 *   phi = arg sum_i L_Ai L_Bi e^(i (theta_Bi - theta_Ai)),
 *
 * and each edge turns by phi plus its own deviation from phi taken the short way:
 *
 *   delta_i = phi + wrap(theta_Bi - theta_Ai - phi),   wrap into [-pi, pi].
 *
 * A rigid rotation then turns every edge by exactly the same angle. A half turn (|phi| within
 * 1e-9 of pi) goes counter-clockwise (phi = +pi). `flip` sends the mean rotation the other way
 * round (phi - 2 pi for phi > 0, phi + 2 pi otherwise): the user's choice of turning direction.
 */
export function meanRotation(
  lengthsA: ArrayLike<number>,
  anglesA: ArrayLike<number>,
  lengthsB: ArrayLike<number>,
  anglesB: ArrayLike<number>,
  flip: boolean,
): number {
  let re = 0;
  let im = 0;
  for (let i = 0; i < anglesA.length; i++) {
    const w = lengthsA[i]! * lengthsB[i]!;
    const d = anglesB[i]! - anglesA[i]!;
    re += w * Math.cos(d);
    im += w * Math.sin(d);
  }
  let phi = re === 0 && im === 0 ? 0 : Math.atan2(im, re);
  if (Math.abs(Math.abs(phi) - Math.PI) <= 1e-9) phi = Math.PI;
  if (flip) phi = phi > 0 ? phi - 2 * Math.PI : phi + 2 * Math.PI;
  return phi;
}

/** theta_Bi rewritten as theta_Ai + delta_i (see meanRotation), so that lerping angles turns by delta_i. */
export function unwrapTowards(
  anglesA: ArrayLike<number>,
  anglesB: ArrayLike<number>,
  phi: number,
  out: Float64Array,
): Float64Array {
  for (let i = 0; i < anglesA.length; i++) {
    out[i] = anglesA[i]! + phi + wrapAngle(anglesB[i]! - anglesA[i]! - phi);
  }
  return out;
}
