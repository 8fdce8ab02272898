import { MAX_COORDINATE, type MorphScene } from "@animlab/core";

type Keyframe = MorphScene["keyframes"][number];

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

/** The same own keys, and every value the same object except those named in `except`. */
function sameExcept(a: Record<string, unknown>, b: Record<string, unknown>, except: string): boolean {
  const keys = Object.keys(b);
  if (keys.length !== Object.keys(a).length) return false;
  return keys.every((key) => key === except || (Object.hasOwn(a, key) && a[key] === b[key]));
}

/** A point core's schema accepts: [x, y], finite, within ±MAX_COORDINATE (schema.ts's point2). */
function isSchemaPoint(value: unknown): boolean {
  if (!Array.isArray(value) || value.length !== 2) return false;
  return value.every((c) => typeof c === "number" && Number.isFinite(c) && Math.abs(c) <= MAX_COORDINATE);
}

function keyframeWithMovedPoints(before: Keyframe, after: unknown): boolean {
  if (after === before) return true;
  if (!isRecord(after) || !sameExcept(before, after, "shape")) return false;
  const shape = after.shape;
  if (!isRecord(shape) || !sameExcept(before.shape, shape, "points")) return false;
  const points = shape.points;
  const old = before.shape.points;
  if (!Array.isArray(points) || points.length !== old.length) return false;
  for (let i = 0; i < points.length; i++) if (points[i] !== old[i] && !isSchemaPoint(points[i])) return false;
  return true;
}

/**
 * Whether `candidate` is `accepted` (a scene core's parseSceneOfKind returned) with nothing
 * changed but the coordinates of some keyframe points: the same objects everywhere else (the
 * lab's edits share what they do not change), the same point counts, and every new point one
 * that core's schema accepts. Then the candidate is valid too (no schema rule relates a point's
 * coordinates to anything else), and a drag need not revalidate the whole scene on every
 * pointer move: core's full parse of two 1,000-point keyframes is most of a frame. Anything else
 * (other fields, a new point count, a bad coordinate) answers false, and the caller parses.
 */
export function onlyPointsMoved(accepted: MorphScene, candidate: unknown): candidate is MorphScene {
  if (
    !isRecord(candidate) ||
    !sameExcept(accepted as unknown as Record<string, unknown>, candidate, "keyframes")
  )
    return false;
  const keyframes = candidate.keyframes;
  if (!Array.isArray(keyframes) || keyframes.length !== accepted.keyframes.length) return false;
  return keyframes.every((key, k) => keyframeWithMovedPoints(accepted.keyframes[k]!, key));
}
