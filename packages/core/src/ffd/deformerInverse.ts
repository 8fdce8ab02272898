import { AnimlabInputError } from "../errors.js";
import { deformerAmountAt } from "./deformerAmount.js";
import { applyDeformer, type DeformerSpec } from "./deformers.js";
import type { FfdAnimationOptions } from "./ffdAnimationSpec.js";
import type { Lattice } from "./lattice.js";

export { deformerProgress } from "./deformerAmount.js";

/**
 * The deformers of an FFD animation at `time` with their amounts, as LatticeAnimation applies
 * them (in order): each deformer's keys, or from + (to - from) · deformerProgress(duration, time)
 * (deformerAmountAt).
 */
export function deformersAt(animation: FfdAnimationOptions, time: number): DeformerSpec[] {
  return animation.deformers.map((d) => ({
    type: d.type,
    axis: d.axis,
    amount: deformerAmountAt(d, animation.duration, time),
  }));
}

const MAX_ITERATIONS = 40;

/**
 * Control points before the deformers: for each point, the x with D(x) = target, where D is the
 * chain of `deformers` (applyDeformer in order). Each deformer moves every control point on its
 * own, so the solve is per point: Newton's method from `guess` (e.g. the current points before
 * the deformers), with the 3 x 3 Jacobian of D by central differences (step 1e-6 of the
 * lattice's size) and Cramer's rule, until |D(x) - target| <= 1e-12 of the lattice's size.
 * This is how a drag made on the deformed lattice is stored as keyframe offsets (which the
 * deformers then act on). Throws AnimlabInputError naming the point where D is singular there
 * (a squash or bend folding the lattice) or the solve does not converge.
 */
export function controlPointsBeforeDeformers(
  lattice: Lattice,
  deformers: readonly DeformerSpec[],
  target: ArrayLike<number>,
  guess: ArrayLike<number>,
): Float64Array {
  if (target.length !== guess.length || target.length % 3 !== 0)
    throw new AnimlabInputError(
      "target",
      target.length,
      `${guess.length} numbers (x, y, z per control point)`,
    );
  const size = Math.hypot(...[0, 1, 2].map((a) => lattice.s[a]! + lattice.t[a]! + lattice.u[a]!));
  const tolerance = 1e-12 * size;
  const h = 1e-6 * size;
  const x = Float64Array.from(guess);
  const one = new Float64Array(3);
  const a = new Float64Array(3);
  const b = new Float64Array(3);
  const jacobian = new Float64Array(9);
  const apply = (point: ArrayLike<number>, out: Float64Array) => {
    out[0] = point[0]!;
    out[1] = point[1]!;
    out[2] = point[2]!;
    for (const deformer of deformers) {
      applyDeformer(lattice, deformer, out, b);
      out.set(b);
    }
  };
  const p = new Float64Array(3);
  for (let c = 0; c < x.length; c += 3) {
    let converged = false;
    for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
      p.set(x.subarray(c, c + 3));
      apply(p, one);
      const fx = one[0]! - target[c]!;
      const fy = one[1]! - target[c + 1]!;
      const fz = one[2]! - target[c + 2]!;
      if (Math.hypot(fx, fy, fz) <= tolerance) {
        converged = true;
        break;
      }
      for (let k = 0; k < 3; k++) {
        p.set(x.subarray(c, c + 3));
        p[k] = p[k]! + h;
        apply(p, a);
        p[k] = p[k]! - 2 * h;
        apply(p, one);
        for (let r = 0; r < 3; r++) jacobian[3 * r + k] = (a[r]! - one[r]!) / (2 * h);
      }
      const [j00, j01, j02, j10, j11, j12, j20, j21, j22] = jacobian as unknown as number[];
      const det =
        j00! * (j11! * j22! - j12! * j21!) -
        j01! * (j10! * j22! - j12! * j20!) +
        j02! * (j10! * j21! - j11! * j20!);
      if (!(Math.abs(det) > 1e-14)) {
        throw new AnimlabInputError(
          `controlPoints[${c / 3}]`,
          Array.from(target).slice(c, c + 3),
          "a point the deformers reach without folding (their Jacobian is singular here)",
        );
      }
      // dx = -J^-1 F by Cramer's rule.
      const dx =
        -(
          fx * (j11! * j22! - j12! * j21!) -
          j01! * (fy * j22! - j12! * fz) +
          j02! * (fy * j21! - j11! * fz)
        ) / det;
      const dy =
        -(
          j00! * (fy * j22! - j12! * fz) -
          fx * (j10! * j22! - j12! * j20!) +
          j02! * (j10! * fz - fy * j20!)
        ) / det;
      const dz =
        -(
          j00! * (j11! * fz - fy * j21!) -
          j01! * (j10! * fz - fy * j20!) +
          fx * (j10! * j21! - j11! * j20!)
        ) / det;
      x[c] = x[c]! + dx;
      x[c + 1] = x[c + 1]! + dy;
      x[c + 2] = x[c + 2]! + dz;
    }
    if (!converged)
      throw new AnimlabInputError(
        `controlPoints[${c / 3}]`,
        Array.from(target).slice(c, c + 3),
        `a point the deformers reach (no convergence in ${MAX_ITERATIONS} Newton steps)`,
      );
  }
  return x;
}
