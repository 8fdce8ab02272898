/**
 * A distance-time function on normalised time and distance: s(t) for t in [0, 1] with
 * s(0) = 0 and s(1) = 1, and its analytic derivatives v(t) = s'(t) and a(t) = s''(t). A motion
 * of duration T over a distance D moves s(t/T) D, at speed v(t/T) D / T and acceleration
 * a(t/T) D / T^2.
 */
export interface DistanceTimeFunction {
  /** Normalised distance travelled at normalised time t. */
  distance(t: number): number;
  /** ds/dt. */
  velocity(t: number): number;
  /** d^2s/dt^2. */
  acceleration(t: number): number;
}

/**
 * A key of a keyed distance-time function (the velocity curve, `motion/velocityCurve.ts`, and
 * the monotone interpolant, `timing/monotoneDistanceTime.ts`): normalised time and distance,
 * both in [0, 1].
 */
export interface DistanceTimeKey {
  t: number;
  s: number;
}
