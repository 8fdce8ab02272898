import type { FfdScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { formatNumber } from "../ui/format.js";

// The FFD lab's edits that are plain scene changes (no FFD math): loaded with the lab at start-up.
// The edits that need core's FFD evaluation are in ffdEdits.ts, loaded with the 3D view.

/** New lattice divisions; moves of points that no longer exist are dropped. */
export function withDivisions(scene: FfdScene, divisions: [number, number, number]): FfdScene {
  const [l, m, n] = divisions;
  const keyframes = scene.animation.keyframes.map((k) => ({
    ...k,
    moves: k.moves.filter((mv) => mv.point[0] <= l && mv.point[1] <= m && mv.point[2] <= n),
  }));
  return {
    ...scene,
    lattice: { ...scene.lattice, divisions },
    animation: { ...scene.animation, keyframes },
  };
}

/**
 * The lattice presets of the Lattice section (issue 15): the course's example, a lattice of
 * (l + 1)(m + 1)(n + 1) = 2 × 3 × 4 control points (l = 1, m = 2, n = 3), and the cubes of
 * 2³ … 5³ control points. Divisions l, m, n per preset.
 */
export const LATTICE_PRESETS = {
  course: [1, 2, 3],
  cube2: [1, 1, 1],
  cube3: [2, 2, 2],
  cube4: [3, 3, 3],
  cube5: [4, 4, 4],
} as const satisfies Record<string, readonly [number, number, number]>;

/** A preset's name. */
export type LatticePreset = keyof typeof LATTICE_PRESETS;

/** The preset whose divisions the scene's lattice has, or null. */
export function latticePresetOf(scene: FfdScene): LatticePreset | null {
  const [l, m, n] = scene.lattice.divisions;
  for (const [name, divisions] of Object.entries(LATTICE_PRESETS))
    if (divisions[0] === l && divisions[1] === m && divisions[2] === n) return name as LatticePreset;
  return null;
}

/**
 * Fit to the mesh: the lattice becomes the mesh's axis-aligned box grown by the fit's margin
 * (0.05 of each side unless the scene says otherwise), an explicit frame X0, S, T, U dropped.
 */
export function withLatticeFitted(scene: FfdScene): FfdScene {
  const { frame: _frame, ...lattice } = scene.lattice;
  return { ...scene, lattice: { ...lattice, fit: lattice.fit ?? { margin: 0.05 } } };
}

/** Reset lattice: no keyframes and no deformers (the rest lattice). */
export function withLatticeReset(scene: FfdScene): FfdScene {
  return { ...scene, animation: { ...scene.animation, keyframes: [], deformers: [] } };
}

/**
 * The scene with an imported mesh file (its name as mesh.path): the lattice is fitted around it
 * (an explicit frame is dropped; the fit's margin is kept, 0.05 by default); the animation is kept.
 */
export function withMeshFile(scene: FfdScene, path: string): FfdScene {
  const { frame: _frame, ...lattice } = scene.lattice;
  return {
    ...scene,
    mesh: { type: "file", path },
    lattice: { ...lattice, fit: lattice.fit ?? { margin: 0.05 } },
  };
}

// Keyframes and deformers (the Keyframes and Deformers panels). Times are written to the
// microsecond; a retimed key stays between its neighbours (KEY_GAP from each), so a drag never
// reorders keys.

type Animation = FfdScene["animation"];
type Keyframe = Animation["keyframes"][number];
type Deformer = Animation["deformers"][number];
type DeformerKey = NonNullable<Deformer["keys"]>[number];
/** An ease name of the scene format (core's EASE_NAMES). */
export type KeyEase = NonNullable<Keyframe["ease"]>;
export type DeformerType = Deformer["type"];
export type DeformerAxis = Deformer["axis"];

/** Closest two keys may come by retiming or duplicating (seconds). */
export const KEY_GAP = 0.01;

function roundTime(time: number): number {
  return Math.round(time * 1e6) / 1e6;
}

function withAnimation(scene: FfdScene, change: Partial<Animation>): FfdScene {
  return { ...scene, animation: { ...scene.animation, ...change } };
}

/** `time` clamped between key `index`'s neighbours in `times` (KEY_GAP from each) and to [0, duration]. */
function retimed(times: readonly number[], index: number, time: number, duration: number): number {
  const lo = index > 0 ? times[index - 1]! + KEY_GAP : 0;
  const hi = index < times.length - 1 ? times[index + 1]! - KEY_GAP : duration;
  return roundTime(Math.min(Math.max(time, lo), Math.max(lo, hi)));
}

/** Lattice key `index` moved to `time` (clamped between its neighbours). */
export function withKeyRetimed(scene: FfdScene, index: number, time: number): FfdScene {
  const keys = scene.animation.keyframes;
  const next = retimed(
    keys.map((k) => k.time),
    index,
    time,
    scene.animation.duration,
  );
  return withAnimation(scene, { keyframes: keys.map((k, i) => (i === index ? { ...k, time: next } : k)) });
}

/** Lattice key `index` removed. */
export function withKeyDeleted(scene: FfdScene, index: number): FfdScene {
  return withAnimation(scene, { keyframes: scene.animation.keyframes.filter((_, i) => i !== index) });
}

/**
 * Where a copy of key `index` of `times` goes: `time` (the playhead) when no key is within
 * KEY_GAP of it, else halfway to the next key (or to the end). Null when there is no room.
 */
function duplicateTime(
  times: readonly number[],
  index: number,
  time: number,
  duration: number,
): number | null {
  if (time >= 0 && time <= duration && times.every((t) => Math.abs(t - time) >= KEY_GAP))
    return roundTime(time);
  const from = times[index]!;
  const to = index < times.length - 1 ? times[index + 1]! : duration;
  if (to - from < 2 * KEY_GAP) return null;
  return roundTime((from + to) / 2);
}

/**
 * A copy of lattice key `index` (moves and ease) at the playhead `time`, or halfway to the next
 * key when a key is there. Throws when there is no room.
 */
export function withKeyDuplicated(scene: FfdScene, index: number, time: number): FfdScene {
  const keys = scene.animation.keyframes;
  const at = duplicateTime(
    keys.map((k) => k.time),
    index,
    time,
    scene.animation.duration,
  );
  if (at === null)
    throw new Error(t("ffd:edits.noRoomForCopy", { time: formatNumber(keys[index]!.time, 6) }));
  const copy = { ...keys[index]!, time: at };
  const keyframes = [...keys.filter((k) => k.time < at), copy, ...keys.filter((k) => k.time > at)];
  return withAnimation(scene, { keyframes });
}

/** The ease of the interval that starts at lattice key `index`. */
export function withKeyEase(scene: FfdScene, index: number, ease: KeyEase): FfdScene {
  return withAnimation(scene, {
    keyframes: scene.animation.keyframes.map((k, i) => (i === index ? { ...k, ease } : k)),
  });
}

/** The keyframes' timing between states: linear or the C1 spline. */
export function withTiming(scene: FfdScene, timing: Animation["timing"]): FfdScene {
  return withAnimation(scene, { timing });
}

/** The identity amount of each deformer type (twist and bend 0 rad, taper and squash 1). */
export function identityAmount(type: DeformerType): number {
  return type === "twist" || type === "bend" ? 0 : 1;
}

/** A first amount at the end for a new deformer: a quarter turn, a 0.5 taper, a 0.6 squash. */
const NEW_AMOUNT: Record<DeformerType, number> = {
  twist: Math.PI / 2,
  bend: Math.PI / 2,
  taper: 0.5,
  squash: 0.6,
};

/** A new deformer of `type` along T, from its identity amount to NEW_AMOUNT, appended. */
export function withDeformerAdded(scene: FfdScene, type: DeformerType): FfdScene {
  const deformer: Deformer = { type, axis: "t", from: identityAmount(type), to: roundTime(NEW_AMOUNT[type]) };
  return withAnimation(scene, { deformers: [...scene.animation.deformers, deformer] });
}

export function withDeformerRemoved(scene: FfdScene, index: number): FfdScene {
  return withAnimation(scene, { deformers: scene.animation.deformers.filter((_, i) => i !== index) });
}

/** Deformer `index` swapped with its neighbour `index + step` (step -1: up, +1: down; the order they apply in). */
export function withDeformerMoved(scene: FfdScene, index: number, step: -1 | 1): FfdScene {
  const deformers = [...scene.animation.deformers];
  const other = index + step;
  if (other < 0 || other >= deformers.length) return scene;
  [deformers[index], deformers[other]] = [deformers[other]!, deformers[index]!];
  return withAnimation(scene, { deformers });
}

function withDeformer(scene: FfdScene, index: number, change: (d: Deformer) => Deformer): FfdScene {
  return withAnimation(scene, {
    deformers: scene.animation.deformers.map((d, i) => (i === index ? change(d) : d)),
  });
}

/**
 * Deformer `index`'s type; its amounts go to the new type's (identity → identity, the end to
 * NEW_AMOUNT) since a twist's radians mean nothing as a taper's factor.
 */
export function withDeformerType(scene: FfdScene, index: number, type: DeformerType): FfdScene {
  return withDeformer(scene, index, (d) => {
    if (d.type === type) return d;
    const { keys: _keys, ...rest } = d;
    return { ...rest, type, from: identityAmount(type), to: roundTime(NEW_AMOUNT[type]) };
  });
}

export function withDeformerAxis(scene: FfdScene, index: number, axis: DeformerAxis): FfdScene {
  return withDeformer(scene, index, (d) => ({ ...d, axis }));
}

/** Deformer `index`'s `from` or `to` (its amount without keys). */
export function withDeformerEnd(
  scene: FfdScene,
  index: number,
  end: "from" | "to",
  amount: number,
): FfdScene {
  return withDeformer(scene, index, (d) => ({ ...d, [end]: amount }));
}

/** The keys of a deformer, from/to written as the two keys (0, from), (duration, to) when it has none. */
function keysOf(d: Deformer, duration: number): DeformerKey[] {
  if (d.keys) return [...d.keys];
  return [
    { time: 0, amount: d.from },
    { time: duration, amount: d.to ?? identityAmount(d.type) },
  ];
}

function withKeys(d: Deformer, keys: DeformerKey[]): Deformer {
  const { to: _to, keys: _keys, ...rest } = d;
  return { ...rest, from: identityAmount(d.type), keys };
}

/**
 * Key deformer `index`'s amount at `time` with `amount` (the amount shown there: nothing moves).
 * A deformer without keys first gets its from/to as keys (0, from), (duration, to): the same
 * animation (both use the sine ease). A key already at `time` (within 1e-6 s) is kept.
 */
export function withDeformerKeyAdded(scene: FfdScene, index: number, time: number, amount: number): FfdScene {
  const duration = scene.animation.duration;
  return withDeformer(scene, index, (d) => {
    const keys = keysOf(d, duration);
    const at = roundTime(Math.min(Math.max(time, 0), duration));
    if (keys.some((k) => Math.abs(k.time - at) < 1e-6)) return withKeys(d, keys);
    const ease = keys.filter((k) => k.time < at).at(-1)?.ease;
    const inserted = { time: at, amount, ...(ease ? { ease } : {}) };
    return withKeys(d, [...keys.filter((k) => k.time < at), inserted, ...keys.filter((k) => k.time > at)]);
  });
}

/** Deformer `index`'s key `key` changed (time clamped between its neighbours, amount, ease). */
export function withDeformerKey(
  scene: FfdScene,
  index: number,
  key: number,
  change: { time?: number; amount?: number; ease?: KeyEase },
): FfdScene {
  const duration = scene.animation.duration;
  return withDeformer(scene, index, (d) => {
    const keys = keysOf(d, duration);
    const time =
      change.time === undefined
        ? keys[key]!.time
        : retimed(
            keys.map((k) => k.time),
            key,
            change.time,
            duration,
          );
    return withKeys(
      d,
      keys.map((k, i) => (i === key ? { ...k, ...change, time } : k)),
    );
  });
}

/** Deformer `index`'s key `key` removed; the last key removed turns the deformer back to from/to at its amount. */
export function withDeformerKeyDeleted(scene: FfdScene, index: number, key: number): FfdScene {
  const duration = scene.animation.duration;
  return withDeformer(scene, index, (d) => {
    const keys = keysOf(d, duration);
    const left = keys.filter((_, i) => i !== key);
    if (left.length > 0) return withKeys(d, left);
    const { keys: _keys, ...rest } = d;
    return { ...rest, from: keys[0]!.amount, to: keys[0]!.amount };
  });
}
