import type {
  DistanceTimeKey,
  MotionDisplay,
  MotionScene,
  MotionSpec,
  SpeedProfileSpec,
} from "@animlab/core";

/**
 * Edits of a motion scene's motion and markers. Like the path edits (state/sceneEdits.ts),
 * each returns a new candidate scene for the store to validate with core, and never mutates
 * its input.
 */

type VelocityCurveSpec = Extract<SpeedProfileSpec, { type: "velocity-curve" }>;

export function withMotion(scene: MotionScene, changes: Partial<MotionSpec>): MotionScene {
  return { ...scene, motion: { ...scene.motion, ...changes } };
}

export function withProfile(scene: MotionScene, profile: SpeedProfileSpec): MotionScene {
  return withMotion(scene, { profile });
}

export function withOrientation(
  scene: MotionScene,
  changes: Partial<MotionSpec["orientation"]>,
): MotionScene {
  return withMotion(scene, { orientation: { ...scene.motion.orientation, ...changes } });
}

export function withObject(scene: MotionScene, changes: Partial<MotionSpec["object"]>): MotionScene {
  return withMotion(scene, { object: { ...scene.motion.object, ...changes } });
}

export function withMotionDisplay(scene: MotionScene, changes: Partial<MotionDisplay>): MotionScene {
  return { ...scene, display: { ...scene.display, ...changes } };
}

/** The velocity-curve profile, or undefined when the scene uses another profile. */
export function velocityCurveOf(scene: MotionScene): VelocityCurveSpec | undefined {
  const { profile } = scene.motion;
  return profile.type === "velocity-curve" ? profile : undefined;
}

/** The velocity curve with `keys` (other profiles: the scene unchanged). */
export function withKeys(scene: MotionScene, keys: DistanceTimeKey[]): MotionScene {
  const curve = velocityCurveOf(scene);
  if (!curve) return scene;
  return withProfile(scene, { ...curve, keys });
}

/** Key `index` moved to `key` (no clamping: a key past its neighbours is for core to refuse). */
export function withKeyMoved(scene: MotionScene, index: number, key: DistanceTimeKey): MotionScene {
  const curve = velocityCurveOf(scene);
  if (!curve) return scene;
  return withKeys(
    scene,
    curve.keys.map((k, i) => (i === index ? { t: key.t, s: key.s } : k)),
  );
}

/** Where a key at time `t` goes among `keys` (sorted by time): the index it is inserted at. */
export function keyInsertionIndex(keys: readonly DistanceTimeKey[], t: number): number {
  const after = keys.findIndex((k) => k.t > t);
  return after < 0 ? keys.length : after;
}

/** A new key at its place in time. */
export function withKeyInserted(scene: MotionScene, key: DistanceTimeKey): MotionScene {
  const curve = velocityCurveOf(scene);
  if (!curve) return scene;
  const keys = [...curve.keys];
  keys.splice(keyInsertionIndex(keys, key.t), 0, { t: key.t, s: key.s });
  return withKeys(scene, keys);
}

export function withKeyDeleted(scene: MotionScene, index: number): MotionScene {
  const curve = velocityCurveOf(scene);
  if (!curve) return scene;
  return withKeys(
    scene,
    curve.keys.filter((_, i) => i !== index),
  );
}

/** The first and last keys hold the curve to t = 0 and t = 1 (core's rule): they are not deleted. */
export function isEndKey(keys: readonly DistanceTimeKey[], index: number): boolean {
  return index === 0 || index === keys.length - 1;
}
