import { MAX_COORDINATE, type PathScene } from "@animlab/core";

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

/** The same own keys, and every value the same object except the one named `except`. */
function sameExcept(a: Record<string, unknown>, b: Record<string, unknown>, except: string): boolean {
  const keys = Object.keys(b);
  if (keys.length !== Object.keys(a).length) return false;
  return keys.every((key) => key === except || (Object.hasOwn(a, key) && a[key] === b[key]));
}

/** A point core's schema accepts in place of `old`: as many coordinates, finite, within ±MAX_COORDINATE. */
function isSchemaPointLike(value: unknown, old: readonly number[]): boolean {
  if (!Array.isArray(value) || value.length !== old.length) return false;
  return value.every((c) => typeof c === "number" && Number.isFinite(c) && Math.abs(c) <= MAX_COORDINATE);
}

/**
 * Whether `candidate` is `accepted` (a path scene core's parseSceneOfKind returned) with nothing
 * changed but the coordinates of some control points: the same objects everywhere else (the
 * lab's edits share what they do not change, sceneEdits.ts), the same point count, and every
 * new point with the coordinates count of the one it replaces (the path's dimension), each
 * finite and within ±MAX_COORDINATE (core's schema.ts pathSchema). No rule of the path schema
 * relates a point's coordinates to anything else, so such a candidate is valid, and a drag need
 * not run core's full parse of a 1,000-point path on every pointer move. Anything else answers
 * false and the caller parses (the morph lab's movedPoints.ts does the same for keyframes).
 */
export function onlyPathPointsMoved(accepted: PathScene, candidate: unknown): candidate is PathScene {
  if (!isRecord(candidate) || !sameExcept(accepted as unknown as Record<string, unknown>, candidate, "path"))
    return false;
  const path = candidate.path;
  if (!isRecord(path) || !sameExcept(accepted.path as unknown as Record<string, unknown>, path, "points"))
    return false;
  const points = path.points;
  const old = accepted.path.points;
  if (!Array.isArray(points) || points.length !== old.length) return false;
  for (let i = 0; i < points.length; i++)
    if (points[i] !== old[i] && !isSchemaPointLike(points[i], old[i]!)) return false;
  return true;
}
