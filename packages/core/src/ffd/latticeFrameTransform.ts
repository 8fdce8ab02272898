import { AnimlabInputError } from "../errors.js";
import { type Lattice, localFrame, type Vec3 } from "./lattice.js";

/**
 * Affine maps of 3D space for placing an FFD lattice and transforming a selection of its
 * control points about their centre (the studio's gizmo and its G/R/S keys): a 3 × 3 linear
 * part L (row-major) and a translation d, X ↦ L X + d.
 *
 * - about a centre c: X ↦ c + L (X − c) + d  (rotation, scale and shear about the centre);
 * - rotation about a unit axis a by θ (Rodrigues): R = cos θ I + sin θ [a]× + (1 − cos θ) a aᵀ;
 * - a parallelepiped X0 + sS + tT + uU mapped by (L, d) is (c + L(X0 − c) + d, LS, LT, LU): its
 *   points keep their lattice coordinates (s, t, u);
 * - the linear map from frame (S, T, U) to (S', T', U') is L = [S' T' U'] [S T U]⁻¹, whose
 *   inverse's rows are the course's Cramer rows (T × U)/((T × U)·S), … (lattice.ts localFrame).
 */

/** A 3 × 3 matrix, row-major: [m00, m01, m02, m10, …, m22]. */
export type Mat3 = readonly [number, number, number, number, number, number, number, number, number];

/** The identity 3 × 3 matrix. */
export const IDENTITY_MAT3: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** An explicit lattice frame: X0 and the axes S, T, U (the scene's lattice.frame). */
export interface LatticeFrame {
  readonly origin: Vec3;
  readonly s: Vec3;
  readonly t: Vec3;
  readonly u: Vec3;
}

/** L v. */
export function applyMat3(m: Mat3, v: ArrayLike<number>): [number, number, number] {
  const x = v[0]!;
  const y = v[1]!;
  const z = v[2]!;
  return [m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z, m[6] * x + m[7] * y + m[8] * z];
}

/** The product A B (apply B first). */
export function multiplyMat3(a: Mat3, b: Mat3): Mat3 {
  const out = new Array<number>(9);
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++)
      out[3 * r + c] = a[3 * r]! * b[c]! + a[3 * r + 1]! * b[3 + c]! + a[3 * r + 2]! * b[6 + c]!;
  return out as unknown as Mat3;
}

/**
 * The rotation by `angle` radians about `axis` (any non-zero vector; right-handed), by
 * Rodrigues' formula R = cos θ I + sin θ [a]× + (1 − cos θ) a aᵀ with a the unit axis.
 * Throws AnimlabInputError for a zero or non-finite axis or angle.
 */
export function rotationMat3(axis: Vec3, angle: number): Mat3 {
  const length = Math.hypot(axis[0], axis[1], axis[2]);
  if (!(length > 0) || !Number.isFinite(length))
    throw new AnimlabInputError("axis", axis, "a non-zero finite vector [x, y, z]");
  if (!Number.isFinite(angle)) throw new AnimlabInputError("angle", angle, "a finite number of radians");
  const [x, y, z] = [axis[0] / length, axis[1] / length, axis[2] / length];
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const k = 1 - c;
  return [
    c + k * x * x,
    k * x * y - s * z,
    k * x * z + s * y,
    k * y * x + s * z,
    c + k * y * y,
    k * y * z - s * x,
    k * z * x - s * y,
    k * z * y + s * x,
    c + k * z * z,
  ];
}

/** The scale diag(sx, sy, sz). Throws AnimlabInputError for a non-finite factor. */
export function scaleMat3(sx: number, sy: number, sz: number): Mat3 {
  for (const [name, v] of [
    ["sx", sx],
    ["sy", sy],
    ["sz", sz],
  ] as const)
    if (!Number.isFinite(v)) throw new AnimlabInputError(name, v, "a finite scale factor");
  return [sx, 0, 0, 0, sy, 0, 0, 0, sz];
}

/**
 * The shear that adds `factor` times coordinate `by` to coordinate `of` (0 = x, 1 = y, 2 = z,
 * `of` ≠ `by`): I + factor e_of e_byᵀ. Its determinant is 1 (volume kept).
 */
export function shearMat3(of: 0 | 1 | 2, by: 0 | 1 | 2, factor: number): Mat3 {
  if (of === by) throw new AnimlabInputError("by", by, "an axis other than the sheared one");
  if (!Number.isFinite(factor)) throw new AnimlabInputError("factor", factor, "a finite number");
  const m = [...IDENTITY_MAT3];
  m[3 * of + by] = factor;
  return m as unknown as Mat3;
}

/** det L (the volume factor of the map). */
export function determinantMat3(m: Mat3): number {
  return (
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6])
  );
}

/** The centroid (mean) of points `indices` of flat xyz `points` (all of them when omitted). */
export function pointsCentre(
  points: ArrayLike<number>,
  indices?: readonly number[],
): [number, number, number] {
  const chosen = indices ?? Array.from({ length: Math.floor(points.length / 3) }, (_, i) => i);
  if (chosen.length === 0) throw new AnimlabInputError("indices", indices, "at least one point");
  const sum = [0, 0, 0];
  for (const i of chosen) for (let a = 0; a < 3; a++) sum[a] = sum[a]! + points[3 * i + a]!;
  return [sum[0]! / chosen.length, sum[1]! / chosen.length, sum[2]! / chosen.length];
}

/**
 * X ↦ c + L (X − c) + d of one point, computed as X + (L − I)(X − c) + d: the same map, but
 * the identity (L = I, d = 0) gives X back bit for bit and a small change loses no digits of X.
 */
export function transformAbout(
  x: ArrayLike<number>,
  centre: ArrayLike<number>,
  linear: Mat3,
  translation: ArrayLike<number> = [0, 0, 0],
): [number, number, number] {
  const r = [x[0]! - centre[0]!, x[1]! - centre[1]!, x[2]! - centre[2]!];
  const out: [number, number, number] = [0, 0, 0];
  for (let a = 0; a < 3; a++) {
    const change =
      (linear[3 * a]! - (a === 0 ? 1 : 0)) * r[0]! +
      (linear[3 * a + 1]! - (a === 1 ? 1 : 0)) * r[1]! +
      (linear[3 * a + 2]! - (a === 2 ? 1 : 0)) * r[2]!;
    out[a] = x[a]! + change + translation[a]!;
  }
  return out;
}

/**
 * Points `indices` of flat xyz `points` mapped by X ↦ c + L (X − c) + d (the others copied):
 * a selection of control points moved, rotated, scaled or sheared about its centre c. Returns
 * a new array.
 */
export function transformPointsAbout(
  points: ArrayLike<number>,
  indices: readonly number[],
  centre: ArrayLike<number>,
  linear: Mat3,
  translation: ArrayLike<number> = [0, 0, 0],
): Float64Array {
  const out = Float64Array.from(points);
  for (const i of indices) {
    const p = transformAbout(
      [points[3 * i]!, points[3 * i + 1]!, points[3 * i + 2]!],
      centre,
      linear,
      translation,
    );
    out.set(p, 3 * i);
  }
  return out;
}

/** The centre of a frame's parallelepiped, X0 + (S + T + U) / 2. */
export function latticeFrameCentre(frame: LatticeFrame): [number, number, number] {
  const { origin: o, s, t, u } = frame;
  return [0, 1, 2].map((a) => o[a]! + 0.5 * (s[a]! + t[a]! + u[a]!)) as [number, number, number];
}

/**
 * The frame mapped by X ↦ c + L (X − c) + d: origin c + L (X0 − c) + d and axes L S, L T, L U.
 * A point X0 + sS + tT + uU goes to the new frame's point of the same (s, t, u).
 */
export function transformLatticeFrame(
  frame: LatticeFrame,
  centre: ArrayLike<number>,
  linear: Mat3,
  translation: ArrayLike<number> = [0, 0, 0],
): LatticeFrame {
  return {
    origin: transformAbout(frame.origin, centre, linear, translation),
    s: applyMat3(linear, frame.s),
    t: applyMat3(linear, frame.t),
    u: applyMat3(linear, frame.u),
  };
}

/**
 * The linear part of the affine map that takes frame `from` onto frame `to`:
 * L = [S' T' U'] [S T U]⁻¹, where the rows of [S T U]⁻¹ are the course's
 * (T × U)/((T × U)·S), (S × U)/((S × U)·T), (S × T)/((S × T)·U) (localFrame). A vector
 * aS + bT + cU goes to aS' + bT' + cU'. Throws AnimlabInputError when `from`'s axes do not
 * span space.
 */
export function frameLinearMap(from: LatticeFrame, to: LatticeFrame): Mat3 {
  const rows = localFrame({ ...from, l: 1, m: 1, n: 1 } satisfies Lattice);
  const inverse = [rows.sRow, rows.tRow, rows.uRow];
  const out = new Array<number>(9);
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++)
      out[3 * r + c] = to.s[r]! * inverse[0]![c]! + to.t[r]! * inverse[1]![c]! + to.u[r]! * inverse[2]![c]!;
  return out as unknown as Mat3;
}
