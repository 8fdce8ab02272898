import { ArcLengthParameterization } from "../arclength/arcLengthParameterization.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { AnimlabInputError } from "../errors.js";
import { Motion } from "../motion/motion.js";
import { VelocityCurve } from "../motion/velocityCurve.js";
import type { MotionScene, SpeedProfileSpec } from "../scene/schema.js";
import type { DistanceTimeFunction } from "../timing/distanceTime.js";
import { easeCurve } from "../timing/easeCurves.js";
import { KeyedLengthTime, type LengthKey } from "../timing/keyedLengthTime.js";
import { MonotoneDistanceTime } from "../timing/monotoneDistanceTime.js";
import {
  accelerateCruiseDecelerate,
  constantSpeed,
  sineEase,
  sineEaseWithCruise,
} from "../timing/profiles.js";
import { buildPathCurve } from "./pathCurve.js";

type PathKeysSpec = Extract<SpeedProfileSpec, { type: "path-keys" }>;

/**
 * The normalised distance-time function a scene's speed profile describes. Path keys are tied
 * to the path and have no function of their own: their motion's `normalisedProfile` is it
 * (buildSceneMotion); asking here for one is refused.
 */
export function speedProfileFunction(spec: SpeedProfileSpec): DistanceTimeFunction {
  switch (spec.type) {
    case "ease":
      return easeCurve(spec.ease);
    case "path-keys":
      throw new AnimlabInputError(
        "profile.type",
        spec.type,
        "a profile that is not tied to the path (path keys are built with their path: buildSceneMotion)",
      );
    case "constant":
      return constantSpeed();
    case "sine":
      return sineEase();
    case "sine-cruise":
      return sineEaseWithCruise(spec.easeIn, spec.easeOut);
    case "accelerate-cruise-decelerate":
      return accelerateCruiseDecelerate(spec.accelerateUntil, spec.decelerateFrom);
    case "velocity-curve":
      return spec.interpolation === "monotone"
        ? new MonotoneDistanceTime(spec.keys)
        : new VelocityCurve(spec.keys, spec.tension);
  }
}

/**
 * The arc length of control point `point` of a path: the curve passes through point i at the
 * start of segment i (u = 0), and through the last point of an open path at the end of its
 * last segment; A there is the parameterization's cumulative length (exact to its 1e-10 L).
 */
export function controlPointLength(arc: ArcLengthParameterization, point: number): number {
  const segments = arc.curve.segmentCount;
  return point >= segments ? arc.arcLengthAt(segments - 1, 1) : arc.arcLengthAt(point, 0);
}

/**
 * Path timing keys in real units: each key's place (a control point's arc length, or a
 * distance as a fraction of L or a length, per `motion.distance.unit`) and its ease (absent:
 * linear). A length beyond the path's is refused naming the key.
 */
export function pathKeyLengths(
  profile: PathKeysSpec,
  arc: ArcLengthParameterization,
  unitOfDistance: "fraction" | "absolute",
): LengthKey[] {
  const L = arc.totalLength;
  return profile.keys.map((key, k) => {
    let length: number;
    if (key.point !== undefined) length = controlPointLength(arc, key.point);
    else {
      const distance = key.distance ?? 0;
      if (unitOfDistance === "absolute" && distance > L)
        throw new AnimlabInputError(
          `motion.profile.keys[${k}].distance`,
          distance,
          `a length in [0, ${L}] (the path's length)`,
        );
      // A fraction of exactly 1 is the end of the path exactly.
      length = unitOfDistance === "fraction" ? (distance === 1 ? L : distance * L) : distance;
    }
    return { time: key.time, length, ease: key.ease ?? "linear" };
  });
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
  const { orientation, profile } = scene.motion;
  const track =
    profile.type === "path-keys"
      ? new KeyedLengthTime(pathKeyLengths(profile, parameterization, distance.unit))
      : undefined;
  const motion = new Motion(
    curve,
    {
      duration: scene.motion.duration,
      ...(track ? { track } : { profile: speedProfileFunction(profile) }),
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
