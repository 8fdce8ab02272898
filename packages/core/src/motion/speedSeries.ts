import { requireIntegerInRange } from "../errors.js";
import type { Motion } from "./motion.js";

/** Samples of a motion's distance, speed and acceleration over its duration, for the plots. */
export interface SpeedSeries {
  duration: number;
  /** t_i = T i / (samples − 1): the first is 0, the last exactly T. */
  times: Float64Array;
  /** Arc length from the path's start (scene length units). */
  distance: Float64Array;
  /** Length units per second. */
  speed: Float64Array;
  /** Length units per second squared. */
  acceleration: Float64Array;
}

/** Most samples of one series. */
export const MAX_SERIES_SAMPLES = 100_000;

/**
 * s(t), v(t), a(t) of a motion at `samples` evenly spaced times over [0, T], each from
 * {@link Motion.kinematicsAt} (the distance, speed and acceleration the object has at that time).
 */
export function speedSeries(motion: Motion, samples: number): SpeedSeries {
  requireIntegerInRange("samples", samples, 2, MAX_SERIES_SAMPLES);
  const { duration } = motion;
  const times = new Float64Array(samples);
  const distance = new Float64Array(samples);
  const speed = new Float64Array(samples);
  const acceleration = new Float64Array(samples);
  for (let i = 0; i < samples; i++) {
    const at = motion.kinematicsAt(i === samples - 1 ? duration : (duration * i) / (samples - 1));
    times[i] = at.time;
    distance[i] = at.s;
    speed[i] = at.speed;
    acceleration[i] = at.acceleration;
  }
  return { duration, times, distance, speed, acceleration };
}
