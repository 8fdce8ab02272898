import { type DistanceTimeFunction, type SpeedProfileSpec, speedProfileFunction } from "@animlab/core";

/** Samples of each s(t), v(t), a(t) plot (core's speedSeries of the built motion). */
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
