import { AnimlabInputError } from "../errors.js";
import { type EaseName, easeByName } from "../timing/cubicBezierEase.js";
import { sineInOut } from "../timing/profiles.js";
import type { AnimatedDeformerSpec, DeformerKeySpec } from "./ffdAnimationSpec.js";

/** easeByName's functions, made once per name (a cubic-bezier ease is a closure over its coefficients). */
const EASES = new Map<EaseName, (x: number) => number>();

/** The ease `name` (easeByName), shared: no allocation per call. */
export function sharedEase(name: EaseName): (x: number) => number {
  let ease = EASES.get(name);
  if (!ease) {
    ease = easeByName(name);
    EASES.set(name, ease);
  }
  return ease;
}

/**
 * How far a deformer without keys has gone from `from` to `to` at `time`: the sine ease
 * (1 - cos(pi x)) / 2 of x = time / duration clamped to [0, 1] (1 for a zero duration).
 */
export function deformerProgress(duration: number, time: number): number {
  const x = duration > 0 ? Math.min(1, Math.max(0, time / duration)) : 1;
  return sineInOut(x);
}

/**
 * The amount of a keyed track at `time`: before the first key its amount, after the last key
 * its amount; in [t_k, t_(k+1)),
 *   amount = a_k + (a_(k+1) - a_k) · ease_k((t - t_k) / (t_(k+1) - t_k)),
 * ease_k being key k's ease ("smooth", the sine ease, when it has none). At a key's time this is
 * the key's amount exactly (every ease gives 0 at 0). Keys must have increasing times.
 */
export function keyedAmountAt(keys: readonly DeformerKeySpec[], time: number): number {
  const count = keys.length;
  if (count === 0) throw new AnimlabInputError("keys", count, "at least one key");
  const first = keys[0]!;
  if (count === 1 || !(time > first.time)) return first.amount;
  const last = keys[count - 1]!;
  if (time >= last.time) return last.amount;
  let k = 0;
  while (keys[k + 1]!.time <= time) k++;
  const a = keys[k]!;
  const b = keys[k + 1]!;
  const x = (time - a.time) / (b.time - a.time);
  const eased = sharedEase(a.ease ?? "smooth")(x);
  return a.amount + (b.amount - a.amount) * eased;
}

/**
 * A deformer's amount at `time` (seconds): its keys (keyedAmountAt) when it has any, else
 * from + (to - from) · deformerProgress(duration, time). Throws AnimlabInputError when it has
 * neither keys nor `to`.
 */
export function deformerAmountAt(deformer: AnimatedDeformerSpec, duration: number, time: number): number {
  const { keys } = deformer;
  if (keys && keys.length > 0) return keyedAmountAt(keys, time);
  if (deformer.to === undefined)
    throw new AnimlabInputError("to", deformer.to, "a finite number (or keys for the amount)");
  return deformer.from + (deformer.to - deformer.from) * deformerProgress(duration, time);
}
