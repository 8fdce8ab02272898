import { keysWithKeySpeed, type MotionScene } from "@animlab/core";
import { velocityCurveOf, withKeys } from "./motionEdits.js";

/**
 * The velocity curve with the normalised speed ds/dt at key `index` set to `speed` (core's
 * keysWithKeySpeed: key times and both ends kept, the other intervals take up the change).
 * Throws core's AnimlabInputError where no other interval can (two keys). Other profiles: the
 * scene unchanged.
 */
export function withKeySpeed(scene: MotionScene, index: number, speed: number): MotionScene {
  const curve = velocityCurveOf(scene);
  if (!curve) return scene;
  const interpolation = curve.interpolation === "monotone" ? "monotone" : "cardinal";
  return withKeys(scene, keysWithKeySpeed(curve.keys, index, speed, interpolation, curve.tension));
}
