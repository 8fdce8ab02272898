/**
 * The Morph lab's New scene being drawn, kept across a reload. A morph needs two keyframes, so
 * New scene makes the scene only when its second outline is drawn (drawActions.ts); until then
 * the outlines drawn are lab state, not in the scene, and the scene's autosave cannot hold them.
 * They are kept here instead, under a key of their own beside the autosaved scene, and given
 * back to the lab when it starts again (issue 15: a New scene with one outline drawn survives a
 * reload). The key is removed when the draft ends (scene made, drawing cancelled, a scene
 * loaded).
 */

type Point = [number, number];

/** Storage key of the New scene's outlines drawn so far. */
export const DRAFT_STORAGE_KEY = "animlab.studio.morphDraft.v1";

/** The most outlines a draft holds: the second one makes the scene. */
const MAX_DRAFT_SHAPES = 1;
/** The most points of one outline (the freehand budget's and the SVG import's caps are lower). */
const MAX_DRAFT_POINTS = 100_000;

function isPoint(value: unknown): value is Point {
  return (
    Array.isArray(value) &&
    value.length === 2 &&
    value.every((v) => typeof v === "number" && Number.isFinite(v))
  );
}

/**
 * The outlines `text` holds (a JSON object `{ shapes: [[x, y], …][] }`), or null when it is not a
 * draft this lab wrote: every outline a closed one of 3 or more finite points (a new scene is
 * closed), at most one of them.
 */
export function parseDraft(text: string | null): Point[][] | null {
  if (text === null) return null;
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return null;
  }
  const shapes = (value as { shapes?: unknown } | null)?.shapes;
  if (!Array.isArray(shapes) || shapes.length > MAX_DRAFT_SHAPES) return null;
  const valid = shapes.every(
    (shape) =>
      Array.isArray(shape) && shape.length >= 3 && shape.length <= MAX_DRAFT_POINTS && shape.every(isPoint),
  );
  return valid ? shapes.map((shape: Point[]) => shape.map(([x, y]): Point => [x, y])) : null;
}

/** The saved draft's outlines, or null when there is none (or it cannot be read). */
export function readSavedDraft(storage: Storage): Point[][] | null {
  try {
    return parseDraft(storage.getItem(DRAFT_STORAGE_KEY));
  } catch {
    return null;
  }
}

/**
 * Keeps the draft's outlines (`null`: no draft, the key removed). Returns whether storage took
 * it; a failure leaves the draft in memory only (storage refusals are the autosave's to report).
 */
export function writeSavedDraft(storage: Storage, shapes: readonly (readonly Point[])[] | null): boolean {
  try {
    if (shapes === null) storage.removeItem(DRAFT_STORAGE_KEY);
    else storage.setItem(DRAFT_STORAGE_KEY, JSON.stringify({ shapes }));
    return true;
  } catch {
    return false;
  }
}
