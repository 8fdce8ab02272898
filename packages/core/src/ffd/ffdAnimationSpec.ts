import type { EaseName } from "../timing/cubicBezierEase.js";
import type { BasisKind } from "./basis.js";
import type { DeformerKind, LatticeAxis } from "./deformers.js";
import type { OutsidePolicy } from "./ffdBinding.js";

/**
 * The plain options of an animated FFD (what LatticeAnimation reads), declared here so that the
 * FFD math does not depend on the scene model: a scene file's `FfdScene` (scene/schema.ts) has
 * exactly these fields and is passed as it is; other callers can build one by hand.
 */

/** Three numbers: a lattice index (i, j, k), an offset (x, y, z) or the divisions (l, m, n). */
export type Triple = readonly [number, number, number];

/** One lattice keyframe: control-point offsets from rest at `time` (seconds). */
export interface LatticeKeyframeSpec {
  readonly time: number;
  readonly moves: readonly { readonly point: Triple; readonly offset: Triple }[];
  /**
   * The ease of the interval that starts at this key (as a CSS keyframe's timing function): the
   * interval's local time x = (t - t_k) / (t_(k+1) - t_k) becomes ease(x) before the animation's
   * timing (linear or the C1 spline) interpolates. Absent or "linear": x itself. Ignored on the
   * last key (no interval starts there).
   */
  readonly ease?: EaseName | undefined;
}

/** One key of a deformer's amount: `amount` at `time` (seconds). */
export interface DeformerKeySpec {
  readonly time: number;
  readonly amount: number;
  /**
   * The ease of the interval that starts at this key; absent: "smooth", the sine ease
   * (1 - cos(pi x)) / 2 that a deformer's from/to has always used. Ignored on the last key.
   */
  readonly ease?: EaseName | undefined;
}

/**
 * An animated deformer: its kind, axis, and its amount over time, either keyed (`keys`, one or
 * more, times increasing: the amount is held before the first and after the last key) or, without
 * keys, from `from` at t = 0 to `to` at the duration with the sine ease — the same as the keys
 * (0, from, "smooth"), (duration, to).
 */
export interface AnimatedDeformerSpec {
  readonly type: DeformerKind;
  readonly axis: LatticeAxis;
  readonly from: number;
  readonly to?: number | undefined;
  readonly keys?: readonly DeformerKeySpec[] | undefined;
}

/** The lattice: divisions l, m, n, basis, outside policy, and an explicit frame or a fit. */
export interface FfdLatticeOptions {
  readonly divisions: Triple;
  readonly basis: BasisKind;
  readonly outside: OutsidePolicy;
  readonly falloff: number;
  readonly fit?: { readonly margin: number } | undefined;
  readonly frame?:
    | { readonly origin: Triple; readonly s: Triple; readonly t: Triple; readonly u: Triple }
    | undefined;
}

/** The animation: duration, the keyframes' timing, keyframes (times increasing) and deformers in order. */
export interface FfdAnimationOptions {
  readonly duration: number;
  readonly timing: "linear" | "smooth";
  readonly keyframes: readonly LatticeKeyframeSpec[];
  readonly deformers: readonly AnimatedDeformerSpec[];
}

/** Everything LatticeAnimation needs: the lattice and its animation (an FfdScene is one). */
export interface FfdAnimationSpec {
  readonly lattice: FfdLatticeOptions;
  readonly animation: FfdAnimationOptions;
}
