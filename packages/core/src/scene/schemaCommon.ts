/**
 * What every kind of scene shares: finite numbers, coordinates within MAX_COORDINATE, units,
 * colours, key times and eases (the scene format: scene/schema.ts).
 */
import { z } from "zod";
import { EASE_NAMES } from "../timing/cubicBezierEase.js";

/** The scene format's version (scene/schema.ts; older versions open through scene/migrations.ts). */
export const SCENE_FORMAT_VERSION = 2;

// No code generation: zod's JIT compiles object parsers with `new Function`, which a strict
// Content-Security-Policy (the studio's: script-src 'self') refuses and reports as a violation.
// Scenes are small, so the interpreted parser costs nothing noticeable.
z.config({ jitless: true });

export const finite = z.number().refine(Number.isFinite, { message: "expected a finite number" });
/**
 * Largest coordinate magnitude in a scene. Spline coefficients, speeds (squared) and curvatures
 * (cubed speeds) of larger coordinates overflow double precision (docs/reliability.md).
 */
export const MAX_COORDINATE = 1e12;
export const coordinate = finite
  .min(-MAX_COORDINATE, { message: "expected a coordinate in [-1e12, 1e12]" })
  .max(MAX_COORDINATE, { message: "expected a coordinate in [-1e12, 1e12]" });
export const unit = (description: string) => finite.min(0).max(1).describe(description);
export const signedUnit = (description: string) => finite.min(-1).max(1).describe(description);
export const color = z
  .string()
  .regex(/^#[0-9a-fA-F]{6}$/, { message: 'expected a colour like "#1f77b4"' })
  .describe("A colour as #rrggbb.");

/** Smallest time between two keyframes (rates of change divide by it; docs/reliability.md). */
export const MIN_KEYFRAME_GAP = 1e-9;

export const positiveSeconds = finite.gt(0, { message: "expected a positive number of seconds" });

export const vector3 = z.tuple([coordinate, coordinate, coordinate]);

export const keyEase = z.enum(EASE_NAMES as [EaseNameOf, ...EaseNameOf[]]);
export type EaseNameOf = (typeof EASE_NAMES)[number];

/** Keys with increasing times, at least MIN_KEYFRAME_GAP apart: an issue per key that is not. */
export function checkKeyTimes(
  keys: readonly { time: number }[],
  path: readonly (string | number)[],
  context: z.RefinementCtx,
): void {
  keys.forEach((key, k) => {
    const previous = keys[k - 1];
    if (previous && !(key.time > previous.time)) {
      context.addIssue({
        code: "custom",
        path: [...path, k, "time"],
        message: `times must increase: ${key.time} follows ${previous.time}`,
        input: key.time,
      });
    } else if (previous && key.time - previous.time < MIN_KEYFRAME_GAP) {
      context.addIssue({
        code: "custom",
        path: [...path, k, "time"],
        message: `keyframes must be at least ${MIN_KEYFRAME_GAP} apart (the timing divides by the gap): ${key.time} follows ${previous.time}`,
        input: key.time,
      });
    }
  });
}
