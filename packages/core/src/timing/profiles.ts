import { AnimlabInputError, requireNumberInRange } from "../errors.js";
import type { DistanceTimeFunction } from "./distanceTime.js";

/**
 * Speed profiles of the course's lab 4 and of Parent, Computer Animation (3rd ed.), section
 * 3.2.3, "Speed control", as normalised distance-time functions (see DistanceTimeFunction).
 * Every profile gives s(0) = 0 and s(1) = 1 exactly.
 */

/** Constant speed: s = t. */
export function constantSpeed(): DistanceTimeFunction {
  return { distance: (t) => t, velocity: () => 1, acceleration: () => 0 };
}

/**
 * The sine ease-in/ease-out curve itself (Parent eq. 3.22): (1 - cos(pi x)) / 2 for x in [0, 1];
 * 0 at 0, 1 at 1 (cos(pi) is exactly -1 in double precision), zero slope at both ends. The one
 * definition used by the motion profile below and by the FFD deformers' amounts.
 */
export function sineInOut(x: number): number {
  return (1 - Math.cos(Math.PI * x)) / 2;
}

/**
 * Sine ease-in/ease-out (Parent eq. 3.22): s = (1 - cos(pi t)) / 2, starting and ending at rest
 * with v(1/2) = pi/2.
 */
export function sineEase(): DistanceTimeFunction {
  return {
    distance: (t) => (t >= 1 ? 1 : sineInOut(t)),
    velocity: (t) => (Math.PI / 2) * Math.sin(Math.PI * t),
    acceleration: (t) => ((Math.PI * Math.PI) / 2) * Math.cos(Math.PI * t),
  };
}

/**
 * Shortest ease phase, as a fraction of the duration. A phase of length p has accelerations of
 * order 1/p; below this (1e-320, say) they overflow to infinity, and no frame could show such a
 * phase anyway (3600 s at 240 fps is 1.2e-6 of the duration per frame). Scene files refuse
 * shorter phases (scene/schema.ts); these functions accept them, with accelerations that may
 * overflow to infinity.
 */
export const MIN_PHASE = 1e-9;

/**
 * Sine ease with a constant-speed middle (Parent eqs. 3.23-3.24): a quarter sine wave of
 * acceleration on [0, k1], constant speed on [k1, k2], a quarter sine wave of deceleration on
 * [k2, 1], normalised by the total distance f = 2 k1 / pi + (k2 - k1) + 2 (1 - k2) / pi:
 *
 *   t < k1:        s = k1 (2/pi) (sin((t/k1)(pi/2) - pi/2) + 1) / f
 *   k1 <= t <= k2: s = (2 k1 / pi + t - k1) / f
 *   t > k2:        s = (2 k1 / pi + k2 - k1 + (1 - k2)(2/pi) sin(((t - k2)/(1 - k2))(pi/2))) / f
 *
 * The speed rises from 0 to 1/f, stays there, and falls to 0: continuous (C1 distance).
 * Requires 0 <= k1 <= k2 <= 1; k1 = 0 starts at full speed, k2 = 1 ends at full speed.
 */
export function sineEaseWithCruise(k1: number, k2: number): DistanceTimeFunction {
  requireNumberInRange("easeIn", k1, 0, 1);
  requireNumberInRange("easeOut", k2, 0, 1);
  if (k1 > k2) throw new AnimlabInputError("easeOut", k2, `at least easeIn (${k1})`);
  const f = (2 * k1) / Math.PI + (k2 - k1) + (2 * (1 - k2)) / Math.PI;
  const halfPi = Math.PI / 2;
  return {
    distance(t) {
      if (t <= 0) return 0;
      if (t >= 1) return 1;
      if (t < k1) return (k1 * (2 / Math.PI) * (Math.sin((t / k1) * halfPi - halfPi) + 1)) / f;
      if (t <= k2) return ((2 * k1) / Math.PI + t - k1) / f;
      return (
        ((2 * k1) / Math.PI + k2 - k1 + (1 - k2) * (2 / Math.PI) * Math.sin(((t - k2) / (1 - k2)) * halfPi)) /
        f
      );
    },
    velocity(t) {
      if (t < 0 || t > 1) return 0;
      if (t < k1) return Math.sin((t / k1) * halfPi) / f;
      if (t <= k2) return 1 / f;
      return Math.cos(((t - k2) / (1 - k2)) * halfPi) / f;
    },
    acceleration(t) {
      if (t < 0 || t > 1) return 0;
      if (t < k1) return ((halfPi / k1) * Math.cos((t / k1) * halfPi)) / f;
      if (t <= k2) return 0;
      return (-(halfPi / (1 - k2)) * Math.sin(((t - k2) / (1 - k2)) * halfPi)) / f;
    },
  };
}

/**
 * Accelerate from rest to a cruise speed, cruise, decelerate to rest, each with constant
 * acceleration (Parent eqs. 3.25-3.27, "parabolic ease"): with t1 the end of the acceleration
 * and t2 the start of the deceleration (0 <= t1 <= t2 <= 1), the cruise speed is
 * v0 = 2 / (t2 - t1 + 1) and
 *
 *   t < t1:        s = v0 t^2 / (2 t1)
 *   t1 <= t <= t2: s = v0 t1 / 2 + v0 (t - t1)
 *   t > t2:        s = v0 t1 / 2 + v0 (t2 - t1) + (v0 - v0 (t - t2) / (2 (1 - t2))) (t - t2)
 *
 * so s(1) = v0 (t2 - t1 + 1) / 2 = 1 exactly: the object stops at the end of the path at the
 * end time. The speed is continuous; the acceleration jumps (v0/t1, 0, -v0/(1 - t2)).
 */
export function accelerateCruiseDecelerate(t1: number, t2: number): DistanceTimeFunction {
  requireNumberInRange("accelerateUntil", t1, 0, 1);
  requireNumberInRange("decelerateFrom", t2, 0, 1);
  if (t1 > t2) throw new AnimlabInputError("decelerateFrom", t2, `at least accelerateUntil (${t1})`);
  const v0 = 2 / (t2 - t1 + 1);
  return {
    distance(t) {
      if (t <= 0) return 0;
      if (t >= 1) return 1;
      if (t < t1) return (v0 * t * t) / (2 * t1);
      if (t <= t2) return (v0 * t1) / 2 + v0 * (t - t1);
      const d = t - t2;
      return (v0 * t1) / 2 + v0 * (t2 - t1) + (v0 - (v0 * d) / (2 * (1 - t2))) * d;
    },
    velocity(t) {
      if (t < 0 || t > 1) return 0;
      if (t < t1) return (v0 * t) / t1;
      if (t <= t2) return v0;
      return (v0 * (1 - t)) / (1 - t2);
    },
    acceleration(t) {
      if (t < 0 || t > 1) return 0;
      if (t < t1) return v0 / t1;
      if (t <= t2) return 0;
      return -v0 / (1 - t2);
    },
  };
}

/** The cruise speed v0 = 2 / (t2 - t1 + 1) of {@link accelerateCruiseDecelerate}, normalised. */
export function cruiseSpeed(t1: number, t2: number): number {
  return 2 / (t2 - t1 + 1);
}
