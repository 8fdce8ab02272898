import { AnimlabInputError } from "../errors.js";
import { EASE_NAMES, type EaseName, easeByName } from "./cubicBezierEase.js";
import type { DistanceTimeFunction } from "./distanceTime.js";

/**
 * The standard eases (timing/cubicBezierEase.ts, `easeByName`) as distance-time functions: the
 * value y(x) is easeByName's, and the derivatives are exact.
 *
 * - linear: y = x, y' = 1, y'' = 0.
 * - smooth (Parent eq. 3.22): y = (1 − cos πx)/2, y' = (π/2) sin πx, y'' = (π²/2) cos πx.
 * - CSS cubic-bezier(x1, y1, x2, y2): the curve (X(u), Y(u)) with
 *   X(u) = 3(1−u)²u x1 + 3(1−u)u² x2 + u³ (likewise Y). With u solved from X(u) = x:
 *     dy/dx = Y′(u) / X′(u),   d²y/dx² = (Y″ X′ − Y′ X″) / X′³.
 *   Where X′(u) = 0 (u = 0 when x1 = 0, u = 1 when x2 = 1) the limits are taken by l'Hôpital:
 *     dy/dx = Y″ / X″ (both first derivatives vanish there, since y1 = 0 with x1 = 0 and
 *     y2 = 1 with x2 = 1 for the four CSS keywords), and d²y/dx² is evaluated just inside,
 *     at u ± 1e-6 (it is continuous in u).
 *
 * Outside [0, 1] the ease holds: y = 0 before, 1 after, with zero derivatives.
 */
export function easeCurve(name: EaseName): DistanceTimeFunction {
  const value = easeByName(name);
  switch (name) {
    case "linear":
      return { distance: value, velocity: (x) => (x < 0 || x > 1 ? 0 : 1), acceleration: () => 0 };
    case "smooth":
      return {
        distance: value,
        velocity: (x) => (x < 0 || x > 1 ? 0 : (Math.PI / 2) * Math.sin(Math.PI * x)),
        acceleration: (x) => (x < 0 || x > 1 ? 0 : ((Math.PI * Math.PI) / 2) * Math.cos(Math.PI * x)),
      };
    case "ease":
      return bezierCurve(value, 0.25, 0.1, 0.25, 1);
    case "ease-in":
      return bezierCurve(value, 0.42, 0, 1, 1);
    case "ease-out":
      return bezierCurve(value, 0, 0, 0.58, 1);
    case "ease-in-out":
      return bezierCurve(value, 0.42, 0, 0.58, 1);
    default:
      throw new AnimlabInputError("ease", name, EASE_NAMES.map((e) => `"${e}"`).join(", "));
  }
}

/** The cubic-bezier ease with control points (x1, y1), (x2, y2) and its exact derivatives. */
function bezierCurve(
  value: (x: number) => number,
  x1: number,
  y1: number,
  x2: number,
  y2: number,
): DistanceTimeFunction {
  // Power form X(u) = ((ax u + bx) u + cx) u, likewise Y (as in cubicBezierEase).
  const cx = 3 * x1;
  const bx = 3 * (x2 - x1) - cx;
  const ax = 1 - cx - bx;
  const cy = 3 * y1;
  const by = 3 * (y2 - y1) - cy;
  const ay = 1 - cy - by;
  const X = (u: number) => ((ax * u + bx) * u + cx) * u;
  const dX = (u: number) => (3 * ax * u + 2 * bx) * u + cx;
  const dY = (u: number) => (3 * ay * u + 2 * by) * u + cy;
  const ddX = (u: number) => 6 * ax * u + 2 * bx;
  const ddY = (u: number) => 6 * ay * u + 2 * by;
  /** u with X(u) = x: Newton from u = x, safeguarded by bisection on [0, 1] (X increases). */
  const solve = (x: number) => {
    let lo = 0;
    let hi = 1;
    let u = x;
    for (let i = 0; i < 100; i++) {
      const f = X(u) - x;
      if (Math.abs(f) < 1e-15) break;
      if (f > 0) hi = u;
      else lo = u;
      const slope = dX(u);
      let next = slope > 0 ? u - f / slope : (lo + hi) / 2;
      if (!(next > lo && next < hi)) next = (lo + hi) / 2;
      if (next === u) break;
      u = next;
    }
    return u;
  };
  const FLAT = 1e-9;
  const slopeAt = (u: number) => {
    const d = dX(u);
    return Math.abs(d) > FLAT ? dY(u) / d : ddY(u) / ddX(u);
  };
  const curvatureAt = (u: number): number => {
    const d = dX(u);
    if (Math.abs(d) <= FLAT) return curvatureAt(u < 0.5 ? u + 1e-6 : u - 1e-6);
    return (ddY(u) * d - dY(u) * ddX(u)) / (d * d * d);
  };
  return {
    distance: value,
    velocity: (x) => (x < 0 || x > 1 ? 0 : slopeAt(x === 0 ? 0 : x === 1 ? 1 : solve(x))),
    acceleration: (x) => (x < 0 || x > 1 ? 0 : curvatureAt(x === 0 ? 0 : x === 1 ? 1 : solve(x))),
  };
}
