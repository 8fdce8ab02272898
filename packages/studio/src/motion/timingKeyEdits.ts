import type { EaseName, MotionScene, SceneMotion, SpeedProfileSpec } from "@animlab/core";
import { withProfile } from "./motionEdits.js";

/**
 * Edits of a motion's timing keys tied to the path (the `path-keys` profile: "at time t be at
 * control point i, or at a distance"). Like the other scene edits each returns a new candidate
 * scene for the store to validate with core, and never mutates its input.
 */

export type PathKeysProfile = Extract<SpeedProfileSpec, { type: "path-keys" }>;
export type TimingKey = PathKeysProfile["keys"][number];

/** The ease a new key gets (the interval it starts): ease in and out, as animators start. */
export const NEW_KEY_EASE: EaseName = "ease-in-out";

/** The timing keys, or undefined when the scene uses another profile. */
export function timingKeysOf(scene: MotionScene): readonly TimingKey[] | undefined {
  const { profile } = scene.motion;
  return profile.type === "path-keys" ? profile.keys : undefined;
}

/** Times as the panel writes them: milliseconds (a frame time like 2.0000000001 is 2). */
export const roundTime = (time: number): number => Math.round(time * 1000) / 1000;

/** The control point nearest (Euclidean) to `position`. */
export function nearestControlPoint(
  points: readonly (readonly number[])[],
  position: readonly number[],
): number {
  let best = 0;
  let bestDistance = Number.POSITIVE_INFINITY;
  points.forEach((point, i) => {
    const d = Math.hypot(...point.map((value, k) => value - (position[k] ?? 0)));
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  });
  return best;
}

/** A distance along the path in the scene's unit of distance (fraction of L, or a length). */
function distanceInUnit(scene: MotionScene, length: number, total: number): number {
  if (scene.motion.distance.unit === "absolute") return length;
  return total > 0 ? Math.min(1, Math.max(0, length / total)) : 0;
}

/**
 * Keys that reproduce where the motion starts and ends today: at t = 0 where it is at 0, at
 * t = duration where it is at the end (as distances; a place that is a control point is kept
 * as that point). What a scene switching to timing keys starts from.
 */
export function seedTimingKeys(scene: MotionScene, built: SceneMotion): TimingKey[] {
  const { motion, arc } = built;
  const total = arc.totalLength;
  const place = (length: number): Pick<TimingKey, "point" | "distance"> => {
    if (!scene.path.closed && length === total) return { point: scene.path.points.length - 1 };
    if (length === 0) return { point: 0 };
    return { distance: distanceInUnit(scene, length, total) };
  };
  return [
    { time: 0, ...place(motion.fromLength), ease: NEW_KEY_EASE },
    { time: motion.duration, ...place(motion.toLength), ease: NEW_KEY_EASE },
  ];
}

/** The scene with timing keys `keys` (switching the profile to path keys). */
export function withTimingKeys(scene: MotionScene, keys: TimingKey[]): MotionScene {
  return withProfile(scene, { type: "path-keys", keys });
}

/** Where a key at time `time` goes: the index it is inserted at (keys sorted by time). */
export function timingKeyInsertionIndex(keys: readonly TimingKey[], time: number): number {
  const after = keys.findIndex((k) => k.time > time);
  return after < 0 ? keys.length : after;
}

/**
 * A key at `time` at control point `point`, inserted at its place in time (a scene with
 * another profile switches to timing keys, seeded with its start and end). A key already at
 * that time is moved to the point instead. Returns the scene and the new key's index.
 */
export function withTimingKeyAdded(
  scene: MotionScene,
  built: SceneMotion,
  time: number,
  point: number,
): { scene: MotionScene; index: number } {
  const current = timingKeysOf(scene);
  const keys = current ? [...current] : seedTimingKeys(scene, built);
  const same = keys.findIndex((k) => k.time === time);
  if (same >= 0) {
    keys[same] = { time, point, ease: keys[same]!.ease ?? NEW_KEY_EASE };
    return { scene: withTimingKeys(scene, keys), index: same };
  }
  const index = timingKeyInsertionIndex(keys, time);
  keys.splice(index, 0, { time, point, ease: NEW_KEY_EASE });
  return { scene: withTimingKeys(scene, keys), index };
}

/** Key `index` with `changes` (no reordering: a time past a neighbour is for core to refuse). */
export function withTimingKeyChanged(
  scene: MotionScene,
  index: number,
  changes: Partial<TimingKey>,
): MotionScene {
  const keys = timingKeysOf(scene);
  if (!keys?.[index]) return scene;
  return withTimingKeys(
    scene,
    keys.map((key, i) => (i === index ? { ...key, ...changes } : key)),
  );
}

/** Key `index` placed at control point `point` (its distance dropped). */
export function withTimingKeyAtPoint(scene: MotionScene, index: number, point: number): MotionScene {
  const keys = timingKeysOf(scene);
  const key = keys?.[index];
  if (!keys || !key) return scene;
  const { distance: _dropped, ...rest } = key;
  return withTimingKeys(
    scene,
    keys.map((k, i) => (i === index ? { ...rest, point } : k)),
  );
}

/** Key `index` placed at `distance` (in the scene's unit; its control point dropped). */
export function withTimingKeyAtDistance(scene: MotionScene, index: number, distance: number): MotionScene {
  const keys = timingKeysOf(scene);
  const key = keys?.[index];
  if (!keys || !key) return scene;
  const { point: _dropped, ...rest } = key;
  return withTimingKeys(
    scene,
    keys.map((k, i) => (i === index ? { ...rest, distance } : k)),
  );
}

/** Key `index` removed (the last key stays: a path-keys profile has at least one). */
export function withTimingKeyDeleted(scene: MotionScene, index: number): MotionScene {
  const keys = timingKeysOf(scene);
  if (!keys || keys.length <= 1) return scene;
  return withTimingKeys(
    scene,
    keys.filter((_, i) => i !== index),
  );
}

/** A key's place as a distance in the scene's unit (for a key at a point, that point's). */
export function keyDistanceInUnit(
  scene: MotionScene,
  built: SceneMotion,
  key: TimingKey,
  length: number,
): number {
  if (key.distance !== undefined) return key.distance;
  return distanceInUnit(scene, length, built.arc.totalLength);
}
