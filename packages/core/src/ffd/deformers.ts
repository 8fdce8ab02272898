import { AnimlabInputError } from "../errors.js";
import type { Lattice, Vec3 } from "./lattice.js";

/**
 * Procedural deformers expressed as control-point motion (Barr, "Global and local deformations
 * of solid primitives", SIGGRAPH 1984, applied to the lattice instead of the object): each maps
 * control points (flat xyz) to new ones, in world space, relative to the lattice's long axis
 * L (S, T or U) and its centre line C(a) = X0 + a L + (P + Q)/2, where P, Q are the other two
 * axes and a the coordinate along L of the point's projection.
 *
 * - twist(angle): rotate X - C(a) about L by angle * a;
 * - taper(scale): scale X - C(a) by 1 + (scale - 1) a (the far end scaled by `scale`);
 * - squash(factor): scale along L by factor about the base, across by 1 / sqrt(factor) (volume kept);
 * - bend(angle): bend the axis into a circular arc of total angle `angle` towards P (radius |L| / angle).
 */
export type DeformerKind = "twist" | "taper" | "squash" | "bend";
/** A lattice axis by its local coordinate: `s` along S, `t` along T, `u` along U. */
export type LatticeAxis = "s" | "t" | "u";

/**
 * One procedural deformer (see DeformerKind for the formulas): its kind, the lattice axis L it acts
 * along, and its amount.
 */
export interface DeformerSpec {
  type: DeformerKind;
  axis: LatticeAxis;
  /**
   * twist and bend: the angle in radians reached at the far end (a = 1); taper: the far end's scale
   * (1 = none); squash: the factor along L, > 0 (1 = none).
   */
  amount: number;
}

function unit(v: Vec3): [number, number, number] {
  const length = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / length, v[1] / length, v[2] / length];
}

/**
 * Applies `spec` to `points` (flat xyz control points in world space, typically the lattice's)
 * using `lattice`'s axes and centre line, and writes the moved points into `out` (a new array by
 * default; may be `points` itself). Returns `out`. Throws AnimlabInputError for a non-finite amount
 * or a squash factor that is not positive.
 */
export function applyDeformer(
  lattice: Lattice,
  spec: DeformerSpec,
  points: Float64Array,
  out: Float64Array = new Float64Array(points.length),
): Float64Array {
  const { type, axis, amount } = spec;
  if (!Number.isFinite(amount)) throw new AnimlabInputError("amount", amount, "a finite number");
  if (type === "squash" && !(amount > 0))
    throw new AnimlabInputError("amount", amount, "a positive factor for squash");
  const axes = { s: lattice.s, t: lattice.t, u: lattice.u };
  const others = (["s", "t", "u"] as const).filter((a) => a !== axis);
  const long = axes[axis];
  const p = axes[others[0]!];
  const q = axes[others[1]!];
  const length = Math.hypot(...long);
  const lHat = unit(long);
  // P's component perpendicular to L, for the bend direction.
  const pDot = p[0] * lHat[0] + p[1] * lHat[1] + p[2] * lHat[2];
  const pHat = unit([p[0] - pDot * lHat[0], p[1] - pDot * lHat[1], p[2] - pDot * lHat[2]]);
  const base = [0, 1, 2].map((k) => lattice.origin[k]! + 0.5 * (p[k]! + q[k]!));
  for (let c = 0; c < points.length; c += 3) {
    const rel = [points[c]! - base[0]!, points[c + 1]! - base[1]!, points[c + 2]! - base[2]!];
    const along = rel[0]! * lHat[0] + rel[1]! * lHat[1] + rel[2]! * lHat[2];
    const a = along / length;
    const r = [rel[0]! - along * lHat[0], rel[1]! - along * lHat[1], rel[2]! - along * lHat[2]];
    let result: number[];
    if (type === "twist") {
      const angle = amount * a;
      const cos = Math.cos(angle);
      const sin = Math.sin(angle);
      const cross = [
        lHat[1] * r[2]! - lHat[2] * r[1]!,
        lHat[2] * r[0]! - lHat[0] * r[2]!,
        lHat[0] * r[1]! - lHat[1] * r[0]!,
      ];
      result = [0, 1, 2].map((k) => along * lHat[k]! + r[k]! * cos + cross[k]! * sin);
    } else if (type === "taper") {
      const scale = 1 + (amount - 1) * a;
      result = [0, 1, 2].map((k) => along * lHat[k]! + scale * r[k]!);
    } else if (type === "squash") {
      const across = 1 / Math.sqrt(amount);
      result = [0, 1, 2].map((k) => amount * along * lHat[k]! + across * r[k]!);
    } else {
      if (Math.abs(amount) < 1e-12) {
        result = rel;
      } else {
        const radius = length / amount;
        const y = r[0]! * pHat[0] + r[1]! * pHat[1] + r[2]! * pHat[2];
        const rest = [r[0]! - y * pHat[0], r[1]! - y * pHat[1], r[2]! - y * pHat[2]];
        const phi = amount * a;
        const cos = Math.cos(phi);
        const sin = Math.sin(phi);
        const half = Math.sin(phi / 2);
        // Centre of curvature at radius * pHat; a point y towards it sits at radius - y:
        //   radius pHat + (radius - y)(-cos pHat + sin lHat)
        //   = (radius (1 - cos) + y cos) pHat + (radius sin - y sin) lHat,
        // with 1 - cos = 2 sin^2(phi / 2), so that no two large terms cancel when the bend is
        // slight (radius = length / amount is then huge: at amount 1e-12 the first form lost
        // 2e-4 of the lattice's size and made the inverse's Jacobian singular).
        const towardsCentre = radius * 2 * half * half + y * cos;
        const along = radius * sin - y * sin;
        result = [0, 1, 2].map((k) => towardsCentre * pHat[k]! + along * lHat[k]! + rest[k]!);
      }
    }
    out[c] = base[0]! + result[0]!;
    out[c + 1] = base[1]! + result[1]!;
    out[c + 2] = base[2]! + result[2]!;
  }
  return out;
}
