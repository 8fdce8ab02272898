import { AnimlabInputError } from "../errors.js";

/**
 * Rotation-minimizing frames by the double reflection method (Wang, Juttler, Zheng, Liu,
 * "Computation of rotation minimizing frames", ACM TOG 27(1), 2008, algorithm 1).
 *
 * Given points x_i with unit tangents t_i and a unit normal r_0 perpendicular to t_0, each
 * next normal is the current one reflected twice: first in the plane bisecting x_i x_{i+1},
 *   v1 = x_{i+1} - x_i,  r_L = r_i - (2/c1)(v1 · r_i) v1,  t_L = t_i - (2/c1)(v1 · t_i) v1,
 * then in the plane that maps t_L onto t_{i+1},
 *   v2 = t_{i+1} - t_L,  r_{i+1} = r_L - (2/c2)(v2 · r_L) v2,
 * with c1 = v1 · v1 and c2 = v2 · v2 (a reflection is skipped when its c is 0: coincident
 * points, or a tangent already in place). The error is O(h^4) per step (fourth order) and the
 * frame never twists about the tangent more than the curve forces it to.
 *
 * `closed`: the frames of a closed curve are propagated once around (the last sample is the
 * first point again); the angle phi about the tangent from the last propagated normal to the
 * first is then spread along the curve, rotating normal i by phi * (arc fraction of i), so the
 * frames join without a seam twist.
 *
 * Inputs and outputs are flat 3D arrays (count * 3). Returns the normals; binormals are
 * t x r.
 */
export function rotationMinimizingNormals(
  points: Float64Array,
  tangents: Float64Array,
  initialNormal: ArrayLike<number>,
  closed: boolean,
  arcFractions?: Float64Array,
): Float64Array {
  const count = points.length / 3;
  if (!Number.isInteger(count) || tangents.length !== points.length || count < 1) {
    throw new AnimlabInputError("points", points, "flat 3D points with one tangent each");
  }
  const normals = new Float64Array(points.length);
  // r_0: the initial normal made perpendicular to t_0 and unit.
  let rx = initialNormal[0]!;
  let ry = initialNormal[1]!;
  let rz = initialNormal[2]!;
  const dot0 = rx * tangents[0]! + ry * tangents[1]! + rz * tangents[2]!;
  rx -= dot0 * tangents[0]!;
  ry -= dot0 * tangents[1]!;
  rz -= dot0 * tangents[2]!;
  let length = Math.hypot(rx, ry, rz);
  if (!(length > 1e-12)) {
    throw new AnimlabInputError(
      "initialNormal",
      Array.from(initialNormal),
      "a vector not parallel to the first tangent",
    );
  }
  rx /= length;
  ry /= length;
  rz /= length;
  normals[0] = rx;
  normals[1] = ry;
  normals[2] = rz;
  for (let i = 0; i + 1 < count; i++) {
    const o = i * 3;
    const n = o + 3;
    const v1x = points[n]! - points[o]!;
    const v1y = points[n + 1]! - points[o + 1]!;
    const v1z = points[n + 2]! - points[o + 2]!;
    const c1 = v1x * v1x + v1y * v1y + v1z * v1z;
    let lx = rx;
    let ly = ry;
    let lz = rz;
    let tlx = tangents[o]!;
    let tly = tangents[o + 1]!;
    let tlz = tangents[o + 2]!;
    if (c1 > 0) {
      const kr = (2 / c1) * (v1x * rx + v1y * ry + v1z * rz);
      lx -= kr * v1x;
      ly -= kr * v1y;
      lz -= kr * v1z;
      const kt = (2 / c1) * (v1x * tlx + v1y * tly + v1z * tlz);
      tlx -= kt * v1x;
      tly -= kt * v1y;
      tlz -= kt * v1z;
    }
    const v2x = tangents[n]! - tlx;
    const v2y = tangents[n + 1]! - tly;
    const v2z = tangents[n + 2]! - tlz;
    const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
    if (c2 > 0) {
      const k = (2 / c2) * (v2x * lx + v2y * ly + v2z * lz);
      lx -= k * v2x;
      ly -= k * v2y;
      lz -= k * v2z;
    }
    // Re-orthonormalise against the tangent (removes rounding drift over many steps).
    const d = lx * tangents[n]! + ly * tangents[n + 1]! + lz * tangents[n + 2]!;
    lx -= d * tangents[n]!;
    ly -= d * tangents[n + 1]!;
    lz -= d * tangents[n + 2]!;
    length = Math.hypot(lx, ly, lz);
    if (length > 0) {
      rx = lx / length;
      ry = ly / length;
      rz = lz / length;
    }
    normals[n] = rx;
    normals[n + 1] = ry;
    normals[n + 2] = rz;
  }
  if (closed && count > 1) removeSeamTwist(normals, tangents, arcFractions);
  return normals;
}

/**
 * The signed angle about t that takes normal a to normal b (both perpendicular to t):
 * atan2((a x b) · t, a · b).
 */
export function angleAbout(a: ArrayLike<number>, b: ArrayLike<number>, t: ArrayLike<number>): number {
  const cx = a[1]! * b[2]! - a[2]! * b[1]!;
  const cy = a[2]! * b[0]! - a[0]! * b[2]!;
  const cz = a[0]! * b[1]! - a[1]! * b[0]!;
  return Math.atan2(cx * t[0]! + cy * t[1]! + cz * t[2]!, a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!);
}

/** Rotates v (perpendicular to unit t) about t by angle, in place at offset o. */
export function rotateAbout(
  v: Float64Array,
  o: number,
  t: ArrayLike<number>,
  to: number,
  angle: number,
): void {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const vx = v[o]!;
  const vy = v[o + 1]!;
  const vz = v[o + 2]!;
  const tx = t[to]!;
  const ty = t[to + 1]!;
  const tz = t[to + 2]!;
  // Rodrigues with v perpendicular to t: v cos + (t x v) sin.
  v[o] = vx * c + (ty * vz - tz * vy) * s;
  v[o + 1] = vy * c + (tz * vx - tx * vz) * s;
  v[o + 2] = vz * c + (tx * vy - ty * vx) * s;
}

/**
 * The frames list the closed curve's start twice (first and last sample at the same point);
 * the last normal should equal the first. Rotates normal i by phi * f_i, f_i the arc fraction
 * (i / (count - 1) when not given), which makes them equal and spreads the correction evenly.
 */
function removeSeamTwist(normals: Float64Array, tangents: Float64Array, arcFractions?: Float64Array): void {
  const count = normals.length / 3;
  const last = (count - 1) * 3;
  const phi = angleAbout(normals.subarray(last, last + 3), normals.subarray(0, 3), tangents.subarray(0, 3));
  for (let i = 1; i < count; i++) {
    const fraction = arcFractions ? arcFractions[i]! : i / (count - 1);
    rotateAbout(normals, i * 3, tangents, i * 3, phi * fraction);
  }
}
