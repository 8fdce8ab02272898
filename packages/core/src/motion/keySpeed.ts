import { AnimlabInputError } from "../errors.js";
import type { DistanceTimeFunction, DistanceTimeKey } from "../timing/distanceTime.js";
import { MonotoneDistanceTime } from "../timing/monotoneDistanceTime.js";
import { VelocityCurve } from "./velocityCurve.js";

/** How a velocity curve's keys are joined: the course's Cardinal spline or Fritsch–Carlson. */
export type KeyInterpolation = "cardinal" | "monotone";

/** The distance-time function through `keys` (tension only for the Cardinal spline). */
export function keyedDistanceTime(
  keys: readonly DistanceTimeKey[],
  interpolation: KeyInterpolation,
  tension = 0.5,
): DistanceTimeFunction {
  return interpolation === "monotone" ? new MonotoneDistanceTime(keys) : new VelocityCurve(keys, tension);
}

/**
 * The normalised speed v = ds/dt at key `index` of the curve through `keys`: the curve's own
 * velocity at the key's time (at a key both curves take the slope of the key's segment start).
 */
export function keySpeed(
  keys: readonly DistanceTimeKey[],
  index: number,
  interpolation: KeyInterpolation,
  tension = 0.5,
): number {
  checkIndex(keys, index);
  return keyedDistanceTime(keys, interpolation, tension).velocity(keys[index]!.t);
}

/**
 * The intervals whose chord slopes δ_j = (s_{j+1} − s_j) / (t_{j+1} − t_j) set the speed at key
 * `index` of `keyCount` keys: both intervals beside an inner key; at the first (last) key its
 * own interval, and for the monotone interpolation the next one (previous one) too (its end
 * slope is a three-point formula).
 */
export function keySpeedIntervals(
  keyCount: number,
  index: number,
  interpolation: KeyInterpolation,
): number[] {
  const last = keyCount - 2; // the last interval
  if (index > 0 && index < keyCount - 1) return [index - 1, index];
  const reach = interpolation === "monotone" && last > 0 ? 1 : 0;
  return index === 0 ? [0, 1].slice(0, reach + 1) : [last - reach, last].slice(1 - reach);
}

/**
 * The keys with the speed at key `index` set to `speed` (normalised, ds/dt ≥ 0), keeping every
 * key's time, the first key's distance and the last's: the object still leaves and arrives
 * where and when it did, and the speed graph v(t) passes through `speed` at that key. This is
 * what dragging a key of the v(t) plot does.
 *
 * Why it is exact: at a key, both interpolations' speed is a positively homogeneous function
 * of degree 1 of the chord slopes δ_j of the intervals beside it (keySpeedIntervals), and of
 * nothing else:
 * - Cardinal V(u) through (t, s) keys with duplicated end points (the course's spline,
 *   VelocityCurve): the tangent at key k is (1 − τ)/2 (P_{k+1} − P_{k−1}), so
 *   v_k = (s_{k+1} − s_{k−1}) / (t_{k+1} − t_{k−1}), a weighted mean of δ_{k−1} and δ_k
 *   (v_0 = δ_0 and v_n = δ_{n−1} at the ends), independent of τ;
 * - Fritsch–Carlson / pchip (MonotoneDistanceTime): the weighted harmonic mean of δ_{k−1}, δ_k
 *   (0 where they differ in sign) inside, the one-sided three-point formula of δ_0, δ_1 at the
 *   ends with sign clamps (Moler, Numerical Computing with MATLAB, §3.4).
 * So multiplying those δ_j by λ = speed / v_k multiplies v_k by λ exactly. The distance the
 * other intervals cover is then scaled by μ = (S − λ L) / (S − L), S the whole distance s_n − s_0
 * and L the two intervals' share, which keeps s_n (and changes no time, so the Cardinal T(u) is
 * untouched and stays increasing). Where v_k is 0 the intervals beside the key get δ_j = speed
 * (both interpolations then give that speed). A speed above what the whole distance allows is
 * clamped to it (the other intervals stop: μ = 0); where the other intervals covered nothing
 * they share what is left in proportion to their durations.
 *
 * Under the monotone interpolation, keys with non-decreasing s give keys with non-decreasing s
 * (λ, μ ≥ 0), so the distance-time curve still never runs backwards.
 *
 * Refused (AnimlabInputError): a negative or non-finite speed, an index that is no key, and
 * keys whose every interval sets the key's speed (two keys; three under the monotone
 * interpolation, or the middle of three): there is then no other interval to take up the
 * difference and keep the arrival; add a key.
 */
export function keysWithKeySpeed(
  keys: readonly DistanceTimeKey[],
  index: number,
  speed: number,
  interpolation: KeyInterpolation,
  tension = 0.5,
): DistanceTimeKey[] {
  checkIndex(keys, index);
  if (typeof speed !== "number" || !Number.isFinite(speed) || speed < 0)
    throw new AnimlabInputError("speed", speed, "a finite speed ≥ 0 (ds/dt of the normalised curve)");
  const n = keys.length;
  const local = keySpeedIntervals(n, index, interpolation);
  if (local.length === n - 1)
    throw new AnimlabInputError(
      "index",
      index,
      "a key with an interval beside it that is not its own: add a key, so the others can take up the change and the object still arrives on time",
    );
  const current = keySpeed(keys, index, interpolation, tension);
  const h = (j: number) => keys[j + 1]!.t - keys[j]!.t;
  const delta = keys.slice(0, -1).map((key, j) => keys[j + 1]!.s - key.s);
  const S = keys[n - 1]!.s - keys[0]!.s;
  const isLocal = (j: number) => local.includes(j);
  // Scaled where the key moves; where it stands (v = 0, or no distance beside it) set anew.
  const scalable = current > 0 && local.some((j) => delta[j]! > 0);
  let next = local.map((j) => (scalable ? speed * (delta[j]! / current) : speed * h(j)));
  let localSum = next.reduce((sum, d) => sum + d, 0);
  if (localSum > S) {
    // The fastest the whole distance allows: the two intervals cover all of it.
    next = next.map((d) => (d * S) / localSum);
    localSum = S;
  }
  // The others' share, summed (not S − L, which leaves a rounding remainder where it is 0).
  const rest = delta.reduce((sum, d, j) => (isLocal(j) ? sum : sum + d), 0);
  const restTime = delta.reduce((sum, _, j) => (isLocal(j) ? sum : sum + h(j)), 0);
  const left = S - localSum;
  const out = delta.map((d, j) => {
    const k = local.indexOf(j);
    if (k >= 0) return next[k]!;
    return rest !== 0 ? (d * left) / rest : (left * h(j)) / restTime;
  });
  const result: DistanceTimeKey[] = [{ t: keys[0]!.t, s: keys[0]!.s }];
  // Non-decreasing steps stay within [s_0, s_n] (a sum may round past s_n in its last bit).
  const forward = out.every((d) => d >= 0);
  const top = forward ? keys[n - 1]!.s : 1;
  let s = keys[0]!.s;
  for (let j = 0; j < n - 1; j++) {
    s += out[j]!;
    result.push({ t: keys[j + 1]!.t, s: Math.min(top, Math.max(0, s)) });
  }
  // The arrival is kept exactly (the sum above may round in its last bit).
  result[n - 1] = { t: keys[n - 1]!.t, s: keys[n - 1]!.s };
  return result;
}

function checkIndex(keys: readonly DistanceTimeKey[], index: number): void {
  if (!Array.isArray(keys) || keys.length < 2)
    throw new AnimlabInputError("keys", keys, "an array of at least 2 (t, s) keys");
  if (!Number.isInteger(index) || index < 0 || index >= keys.length)
    throw new AnimlabInputError("index", index, `a key index from 0 to ${keys.length - 1}`);
}
