import { AnimlabInputError } from "../errors.js";
import { sineInOut } from "./profiles.js";

/**
 * An easing curve as CSS defines it (CSS Easing Functions Level 1, "cubic-bezier()"): the
 * cubic Bézier from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2), x1, x2 ∈ [0, 1] so
 * that x(u) increases. The eased value at progress x is y(u) where x(u) = x: u is solved by
 * Newton's method on the cubic x(u) = 3(1−u)²u x1 + 3(1−u)u² x2 + u³ with a bisection
 * fallback, to 1e-14 in x (browsers stop at about 1e-7; WebKit's UnitBezier, the usual source,
 * uses 8 Newton steps then bisection). `ease(0) = 0` and `ease(1) = 1` exactly.
 */
export function cubicBezierEase(x1: number, y1: number, x2: number, y2: number): (x: number) => number {
  for (const [name, value] of [
    ["x1", x1],
    ["x2", x2],
  ] as const) {
    if (!(value >= 0 && value <= 1)) throw new AnimlabInputError(name, value, "a number in [0, 1]");
  }
  for (const [name, value] of [
    ["y1", y1],
    ["y2", y2],
  ] as const) {
    if (!Number.isFinite(value)) throw new AnimlabInputError(name, value, "a finite number");
  }
  // Power form: x(u) = ((ax u + bx) u + cx) u, likewise y.
  const cx = 3 * x1;
  const bx = 3 * (x2 - x1) - cx;
  const ax = 1 - cx - bx;
  const cy = 3 * y1;
  const by = 3 * (y2 - y1) - cy;
  const ay = 1 - cy - by;
  const xAt = (u: number) => ((ax * u + bx) * u + cx) * u;
  const dxAt = (u: number) => (3 * ax * u + 2 * bx) * u + cx;
  return (x: number) => {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    let u = x;
    for (let i = 0; i < 8; i++) {
      const f = xAt(u) - x;
      if (Math.abs(f) < 1e-14) return ((ay * u + by) * u + cy) * u;
      const slope = dxAt(u);
      if (Math.abs(slope) < 1e-12) break;
      u -= f / slope;
    }
    let lo = 0;
    let hi = 1;
    u = x;
    for (let i = 0; i < 80; i++) {
      const f = xAt(u) - x;
      if (Math.abs(f) < 1e-14) break;
      if (f > 0) hi = u;
      else lo = u;
      u = (lo + hi) / 2;
    }
    return ((ay * u + by) * u + cy) * u;
  };
}

/** Names of the standard eases (EASES). */
export type EaseName = "linear" | "smooth" | "ease" | "ease-in" | "ease-out" | "ease-in-out";

/** Every ease name, in menu order. */
export const EASE_NAMES: readonly EaseName[] = [
  "linear",
  "smooth",
  "ease",
  "ease-in",
  "ease-out",
  "ease-in-out",
];

/**
 * The standard eases by name: `linear`; `smooth`, the sine ease (1 − cos πx)/2 (Parent eq. 3.22;
 * what FFD deformers use); and CSS's four keywords with their cubic-bezier() control points
 * (ease 0.25, 0.1, 0.25, 1; ease-in 0.42, 0, 1, 1; ease-out 0, 0, 0.58, 1; ease-in-out 0.42, 0,
 * 0.58, 1), so a key eased here moves as the same key in a CSS animation does.
 */
export function easeByName(name: EaseName): (x: number) => number {
  switch (name) {
    case "linear":
      return (x) => (x <= 0 ? 0 : x >= 1 ? 1 : x);
    case "smooth":
      return (x) => (x <= 0 ? 0 : x >= 1 ? 1 : sineInOut(x));
    case "ease":
      return cubicBezierEase(0.25, 0.1, 0.25, 1);
    case "ease-in":
      return cubicBezierEase(0.42, 0, 1, 1);
    case "ease-out":
      return cubicBezierEase(0, 0, 0.58, 1);
    case "ease-in-out":
      return cubicBezierEase(0.42, 0, 0.58, 1);
    default:
      throw new AnimlabInputError("ease", name, EASE_NAMES.map((e) => `"${e}"`).join(", "));
  }
}
