import { AnimlabInputError } from "../errors.js";
import { cross3, dot3 } from "../geometry/vec3.js";
import { type BasisKind, basisAbscissae } from "./basis.js";

/** A 3D point or vector [x, y, z] in world units. */
export type Vec3 = readonly [number, number, number];

/**
 * The parallelepiped of a free-form deformation (Sederberg and Parry, "Free-form deformation of
 * solid geometric models", SIGGRAPH 1986): X(s, t, u) = X0 + s S + t T + u U, with the local
 * coordinates of a point X (the course guide, section 3.3.2)
 *
 *   s = (T x U) · (X - X0) / ((T x U) · S)
 *   t = (S x U) · (X - X0) / ((S x U) · T)
 *   u = (S x T) · (X - X0) / ((S x T) · U)
 *
 * and (l + 1)(m + 1)(n + 1) control points, initially P_ijk = X0 + (i/l) S + (j/m) T + (k/n) U.
 * The axes need not be orthogonal or of equal length, but must span space: coplanar or zero
 * axes ((T x U) · S = 0) are refused.
 */
export interface Lattice {
  readonly origin: Vec3;
  readonly s: Vec3;
  readonly t: Vec3;
  readonly u: Vec3;
  /** Divisions along S, T, U: l, m, n >= 1 (so l + 1 planes of control points along S). */
  readonly l: number;
  readonly m: number;
  readonly n: number;
}

/** Precomputed (T x U) / ((T x U) · S) etc.: local coordinates are then three dot products. */
export interface LocalFrame {
  readonly origin: Vec3;
  readonly sRow: Vec3;
  readonly tRow: Vec3;
  readonly uRow: Vec3;
}

/** Validates a lattice; throws AnimlabInputError naming the bad field. */
export function validateLattice(lattice: Lattice, field = "lattice"): Lattice {
  for (const key of ["origin", "s", "t", "u"] as const) {
    const v = lattice[key];
    if (!Array.isArray(v) || v.length !== 3 || !v.every((c) => typeof c === "number" && Number.isFinite(c))) {
      throw new AnimlabInputError(`${field}.${key}`, v, "a vector [x, y, z] of finite numbers");
    }
  }
  for (const key of ["l", "m", "n"] as const) {
    const d = lattice[key];
    if (!Number.isInteger(d) || d < 1 || d > 64)
      throw new AnimlabInputError(`${field}.${key}`, d, "an integer in [1, 64]");
  }
  const volume = dot3(cross3(lattice.t, lattice.u), lattice.s);
  const scale = Math.hypot(...lattice.s) * Math.hypot(...lattice.t) * Math.hypot(...lattice.u);
  if (!(Math.abs(volume) > 1e-12 * scale) || scale === 0) {
    throw new AnimlabInputError(
      `${field}.s/t/u`,
      [lattice.s, lattice.t, lattice.u],
      "three axes that span space (not zero, not coplanar: (T x U) · S must not be 0)",
    );
  }
  return lattice;
}

/** The rows of the inverse of [S T U], from the course's formulas. */
export function localFrame(lattice: Lattice): LocalFrame {
  validateLattice(lattice);
  const tu = cross3(lattice.t, lattice.u);
  const su = cross3(lattice.s, lattice.u);
  const st = cross3(lattice.s, lattice.t);
  const ds = dot3(tu, lattice.s);
  const dt = dot3(su, lattice.t);
  const du = dot3(st, lattice.u);
  const frame: LocalFrame = {
    origin: lattice.origin,
    sRow: [tu[0] / ds, tu[1] / ds, tu[2] / ds],
    tRow: [su[0] / dt, su[1] / dt, su[2] / dt],
    uRow: [st[0] / du, st[1] / du, st[2] / du],
  };
  // Axes of wildly different sizes (5e-324 beside 1e12) pass the relative volume test but
  // their inverse overflows: refused like a flat frame.
  if (![...frame.sRow, ...frame.tRow, ...frame.uRow].every(Number.isFinite)) {
    throw new AnimlabInputError(
      "lattice.s/t/u",
      [lattice.s, lattice.t, lattice.u],
      "three axes that span space with an invertible frame (axis lengths too far apart)",
    );
  }
  return frame;
}

/** (s, t, u) of point X. */
export function localCoordinates(
  frame: LocalFrame,
  x: number,
  y: number,
  z: number,
  out: number[] | Float64Array = [0, 0, 0],
): number[] | Float64Array {
  const dx = x - frame.origin[0];
  const dy = y - frame.origin[1];
  const dz = z - frame.origin[2];
  out[0] = frame.sRow[0] * dx + frame.sRow[1] * dy + frame.sRow[2] * dz;
  out[1] = frame.tRow[0] * dx + frame.tRow[1] * dy + frame.tRow[2] * dz;
  out[2] = frame.uRow[0] * dx + frame.uRow[1] * dy + frame.uRow[2] * dz;
  return out;
}

/** Number of control points, (l + 1)(m + 1)(n + 1). */
export function controlPointCount(lattice: Lattice): number {
  return (lattice.l + 1) * (lattice.m + 1) * (lattice.n + 1);
}

/** Index of P_ijk in the flat control-point array: ((i (m + 1)) + j)(n + 1) + k. */
export function controlIndex(lattice: Lattice, i: number, j: number, k: number): number {
  return (i * (lattice.m + 1) + j) * (lattice.n + 1) + k;
}

/**
 * The undeformed control points, flat xyz: P_ijk = X0 + (i/l) S + (j/m) T + (k/n) U for the
 * Bernstein basis (the course), and at the Greville abscissae of each axis for B-splines.
 */
export function initialControlPoints(lattice: Lattice, basis: BasisKind = "bernstein"): Float64Array {
  validateLattice(lattice);
  const { origin, s, t, u, l, m, n } = lattice;
  const gs = basisAbscissae(basis, l);
  const gt = basisAbscissae(basis, m);
  const gu = basisAbscissae(basis, n);
  const out = new Float64Array(controlPointCount(lattice) * 3);
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        const o = controlIndex(lattice, i, j, k) * 3;
        for (let a = 0; a < 3; a++)
          out[o + a] = origin[a]! + gs[i]! * s[a]! + gt[j]! * t[a]! + gu[k]! * u[a]!;
      }
    }
  }
  return out;
}

/**
 * An axis-aligned lattice around a point set's bounding box, grown by `margin` (a fraction of
 * each side; a flat side gets the margin of the largest side), with l, m, n divisions.
 */
export function fitLattice(
  positions: ArrayLike<number>,
  divisions: Vec3 = [2, 2, 2],
  margin = 0.05,
): Lattice {
  const count = Math.floor(positions.length / 3);
  if (count < 1) throw new AnimlabInputError("positions", positions, "at least one point [x, y, z]");
  if (!(margin >= 0) || !Number.isFinite(margin))
    throw new AnimlabInputError("margin", margin, "a finite number >= 0");
  const lo = [Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY];
  const hi = [Number.NEGATIVE_INFINITY, Number.NEGATIVE_INFINITY, Number.NEGATIVE_INFINITY];
  for (let v = 0; v < count; v++) {
    for (let a = 0; a < 3; a++) {
      const c = positions[3 * v + a]!;
      if (!Number.isFinite(c)) throw new AnimlabInputError(`positions[${3 * v + a}]`, c, "a finite number");
      if (c < lo[a]!) lo[a] = c;
      if (c > hi[a]!) hi[a] = c;
    }
  }
  const sides = [0, 1, 2].map((a) => hi[a]! - lo[a]!);
  const largest = Math.max(...sides) || 1;
  const grow = sides.map((side) => (side > 0 ? side * margin : largest * Math.max(margin, 0.05)));
  const origin: Vec3 = [lo[0]! - grow[0]!, lo[1]! - grow[1]!, lo[2]! - grow[2]!];
  const size = sides.map((side, a) => side + 2 * grow[a]!);
  return {
    origin,
    s: [size[0]!, 0, 0],
    t: [0, size[1]!, 0],
    u: [0, 0, size[2]!],
    l: divisions[0],
    m: divisions[1],
    n: divisions[2],
  };
}
