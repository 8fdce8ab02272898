import { AnimlabInputError } from "../errors.js";
import { EASE_NAMES, type EaseName } from "./cubicBezierEase.js";
import type { DistanceTimeFunction } from "./distanceTime.js";
import { easeCurve } from "./easeCurves.js";

/**
 * A timing key in real units: at `time` seconds be at arc length `length`, and leave it towards
 * the next key with `ease` (the ease of the interval from this key to the next).
 */
export interface LengthKey {
  time: number;
  length: number;
  ease: EaseName;
}

/**
 * Distance along a path as a function of time, in real units (seconds → lengths), with exact
 * derivatives: what a motion follows when its timing is given by keys at places on the path.
 */
export interface LengthTimeFunction {
  /** Arc length at time t (seconds). */
  distance(t: number): number;
  /** ds/dt, lengths per second. */
  velocity(t: number): number;
  /** d²s/dt². */
  acceleration(t: number): number;
  /** +1 where the object moves (or last moved) towards the path's end, −1 where it goes back. */
  direction(t: number): 1 | -1;
}

/**
 * The distance–time function of timing keys tied to the path (an animator's "at 2 s be at
 * control point 3, ease in-out"): keys (t_k, s_k, e_k) with increasing times, and between key k
 * and key k + 1
 *
 *   x = (t − t_k) / (t_{k+1} − t_k),   s(t) = s_k + (s_{k+1} − s_k) e_k(x),
 *   v(t) = (s_{k+1} − s_k) e_k′(x) / (t_{k+1} − t_k),
 *   a(t) = (s_{k+1} − s_k) e_k″(x) / (t_{k+1} − t_k)²,
 *
 * e_k the key's ease (timing/easeCurves.ts; e(0) = 0 and e(1) = 1 exactly). Before the first
 * key the object waits at s_0, after the last at s_n (v = a = 0). At a key time t_k the
 * distance is s_k exactly (x = 0 and e(0) = 0 add nothing), so a key's place is where the
 * object is, with no rounding of the interpolation. Distances may go back (s_{k+1} < s_k: the
 * object reverses) or repeat (a hold); each ease is monotone on [0, 1] (the six standard eases
 * are), so between two keys the object never overshoots either key.
 */
export class KeyedLengthTime implements LengthTimeFunction {
  readonly keys: readonly LengthKey[];
  private readonly eases: DistanceTimeFunction[];

  constructor(keys: readonly LengthKey[]) {
    if (!Array.isArray(keys) || keys.length < 1)
      throw new AnimlabInputError("keys", keys, "an array of at least one timing key");
    keys.forEach((key, i) => {
      for (const name of ["time", "length"] as const) {
        const value = key?.[name];
        if (typeof value !== "number" || !Number.isFinite(value))
          throw new AnimlabInputError(`keys[${i}].${name}`, value, "a finite number");
      }
      if (!EASE_NAMES.includes(key.ease))
        throw new AnimlabInputError(`keys[${i}].ease`, key.ease, EASE_NAMES.map((e) => `"${e}"`).join(", "));
      const previous = keys[i - 1];
      if (previous && !(key.time > previous.time))
        throw new AnimlabInputError(
          `keys[${i}].time`,
          key.time,
          `greater than keys[${i - 1}].time (${previous.time})`,
        );
    });
    this.keys = keys.map((k) => ({ time: k.time, length: k.length, ease: k.ease }));
    this.eases = this.keys.map((k) => easeCurve(k.ease));
  }

  distance(t: number): number {
    const k = this.interval(t);
    const keys = this.keys;
    if (k < 0) return keys[0]!.length;
    if (k >= keys.length - 1) return keys[keys.length - 1]!.length;
    const a = keys[k]!;
    const b = keys[k + 1]!;
    const x = (t - a.time) / (b.time - a.time);
    return a.length + (b.length - a.length) * this.eases[k]!.distance(x);
  }

  velocity(t: number): number {
    const k = this.interval(t);
    const keys = this.keys;
    if (k < 0 || k >= keys.length - 1) return 0;
    const a = keys[k]!;
    const b = keys[k + 1]!;
    const h = b.time - a.time;
    return ((b.length - a.length) * this.eases[k]!.velocity((t - a.time) / h)) / h;
  }

  acceleration(t: number): number {
    const k = this.interval(t);
    const keys = this.keys;
    if (k < 0 || k >= keys.length - 1) return 0;
    const a = keys[k]!;
    const b = keys[k + 1]!;
    const h = b.time - a.time;
    return ((b.length - a.length) * this.eases[k]!.acceleration((t - a.time) / h)) / (h * h);
  }

  direction(t: number): 1 | -1 {
    // The interval t is in, or (waiting, or on a hold) the last interval before it that moved.
    const keys = this.keys;
    for (let k = Math.min(this.interval(t), keys.length - 2); k >= 0; k--) {
      const delta = keys[k + 1]!.length - keys[k]!.length;
      if (delta !== 0) return delta > 0 ? 1 : -1;
    }
    return 1;
  }

  /** The last k with t_k ≤ t (−1 before the first key); binary search. */
  private interval(t: number): number {
    const keys = this.keys;
    if (!(t >= keys[0]!.time)) return -1;
    let lo = 0;
    let hi = keys.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (keys[mid]!.time <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }
}
