import { ArcLengthParameterization } from "../arclength/arcLengthParameterization.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { AnimlabInputError } from "../errors.js";
import { Motion } from "../motion/motion.js";
import { VelocityCurve } from "../motion/velocityCurve.js";
import type { MotionScene, SpeedProfileSpec } from "../scene/schema.js";
import type { DistanceTimeFunction } from "../timing/distanceTime.js";
import {
  accelerateCruiseDecelerate,
  constantSpeed,
  sineEase,
  sineEaseWithCruise,
} from "../timing/profiles.js";
import { buildPathCurve } from "./pathCurve.js";

/** The distance-time function a scene's speed profile describes. */
export function speedProfileFunction(spec: SpeedProfileSpec): DistanceTimeFunction {
  switch (spec.type) {
    case "constant":
      return constantSpeed();
    case "sine":
      return sineEase();
    case "sine-cruise":
      return sineEaseWithCruise(spec.easeIn, spec.easeOut);
    case "accelerate-cruise-decelerate":
      return accelerateCruiseDecelerate(spec.accelerateUntil, spec.decelerateFrom);
    case "velocity-curve":
      return new VelocityCurve(spec.keys, spec.tension);
  }
}

/**
 * What buildSceneMotion makes of a motion scene: the path's curve, its arc-length parameterization
 * and the Motion along it.
 */
export interface SceneMotion {
  curve: PiecewiseCubic;
  arc: ArcLengthParameterization;
  motion: Motion;
}

/**
 * Builds the path, its arc-length parameterization (updating `arc` when given) and the motion
 * of a motion scene.
 * Absolute distances beyond the path's length are refused with the field named.
 */
export function buildSceneMotion(scene: MotionScene, arc?: ArcLengthParameterization): SceneMotion {
  const curve = buildPathCurve(scene.path);
  // A previous parameterization is updated in place: only the segments whose coefficients
  // changed are integrated again (a dragged control point touches at most four).
  let parameterization: ArcLengthParameterization;
  if (arc) {
    arc.update(curve);
    parameterization = arc;
  } else parameterization = new ArcLengthParameterization(curve);
  const L = parameterization.totalLength;
  const { distance } = scene.motion;
  let from = distance.from;
  let to = distance.to ?? (distance.unit === "fraction" ? 1 : L);
  if (distance.unit === "fraction") {
    from *= L;
    to *= L;
  } else {
    for (const [key, value] of [
      ["from", from],
      ["to", to],
    ] as const) {
      if (value > L)
        throw new AnimlabInputError(
          `motion.distance.${key}`,
          value,
          `a length in [0, ${L}] (the path's length)`,
        );
    }
  }
  const { orientation } = scene.motion;
  const motion = new Motion(
    curve,
    {
      duration: scene.motion.duration,
      profile: speedProfileFunction(scene.motion.profile),
      fromLength: from,
      toLength: to,
      inversion: scene.motion.inversion,
      orientation: orientation.mode,
      up: orientation.up,
      banking: orientation.banking,
    },
    parameterization,
  );
  return { curve, arc: parameterization, motion };
}
