import {
  type DistanceTimeFunction,
  type SceneMotion,
  type SpeedProfileSpec,
  speedProfileFunction,
} from "@animlab/core";

/** Samples of a motion's distance, speed and acceleration over its duration, for the plots. */
export interface SpeedSeries {
  duration: number;
  times: Float64Array;
  /** Arc length from the path's start (scene length units). */
  distance: Float64Array;
  /** Length units per second. */
  speed: Float64Array;
  /** Length units per second squared. */
  acceleration: Float64Array;
}

export const SERIES_SAMPLES = 241;

const functions = new WeakMap<SpeedProfileSpec, DistanceTimeFunction>();

/** core's distance-time function of a profile, once per profile object (scenes are immutable). */
export function profileFunction(profile: SpeedProfileSpec): DistanceTimeFunction {
  let fn = functions.get(profile);
  if (!fn) {
    fn = speedProfileFunction(profile);
    functions.set(profile, fn);
  }
  return fn;
}

/**
 * s(t), v(t), a(t) of a built motion from core's normalised profile f, in real units as core's
 * DistanceTimeFunction defines them for a motion of duration T over D = to − from:
 * s = from + D f(t/T), v = D f′(t/T) / T, a = D f″(t/T) / T².
 */
export function speedSeries(
  profile: SpeedProfileSpec,
  built: SceneMotion,
  samples = SERIES_SAMPLES,
): SpeedSeries {
  const fn = profileFunction(profile);
  const { duration, fromLength, toLength } = built.motion;
  const span = toLength - fromLength;
  const times = new Float64Array(samples);
  const distance = new Float64Array(samples);
  const speed = new Float64Array(samples);
  const acceleration = new Float64Array(samples);
  for (let i = 0; i < samples; i++) {
    const x = i / (samples - 1);
    times[i] = x * duration;
    distance[i] = fromLength + span * fn.distance(x);
    speed[i] = (span / duration) * fn.velocity(x);
    acceleration[i] = (span / (duration * duration)) * fn.acceleration(x);
  }
  return { duration, times, distance, speed, acceleration };
}
