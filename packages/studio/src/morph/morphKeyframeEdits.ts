import { type MorphScene, SCENE_FORMAT_VERSION } from "@animlab/core";

/**
 * Pure edits of a morph scene's keyframe list (the Morph lab's drawing tools and timeline): a
 * new scene from drawn shapes, a keyframe added (drawn or duplicated), deleted, moved in the
 * order, retimed, or its outline drawn anew. Each returns a candidate scene that core validates;
 * what changed besides the asked edit is listed in `notes` (codes the lab words).
 */

type Point = [number, number];
type Keyframe = MorphScene["keyframes"][number];
type Shape = Keyframe["shape"];

/** Keyframe times are kept to this many seconds (the timeline's time and a dragged mark are rounded to it). */
export const KEYFRAME_TIME_STEP = 1e-3;

/** What an edit changed besides what was asked. */
export type KeyframeNote = "correspondence-auto" | "hints-dropped";

/** A candidate scene and what else changed. */
export interface KeyframeEdit {
  scene: MorphScene;
  /** The index of the keyframe the edit is about (the new one, the moved one). */
  key: number;
  notes: KeyframeNote[];
}

/** `time` rounded to a whole number of KEYFRAME_TIME_STEPs (written with at most 3 decimals; never −0). */
export function roundKeyTime(time: number): number {
  return Number((Math.round(time / KEYFRAME_TIME_STEP) * KEYFRAME_TIME_STEP).toFixed(3)) || 0;
}

/**
 * The time a keyframe added while the timeline is at `time` gets: that time (rounded) when it
 * lies strictly between the first and the last keyframe and at least KEYFRAME_TIME_STEP from
 * every keyframe; otherwise (the timeline on a keyframe, at either end) one interval after the
 * last keyframe, the interval being the last one's (t_n − t_{n−1}).
 */
export function newKeyframeTime(scene: MorphScene, time: number): number {
  const times = scene.keyframes.map((k) => k.time);
  const first = times[0]!;
  const last = times[times.length - 1]!;
  const at = roundKeyTime(time);
  const clear = times.every((t) => Math.abs(t - at) >= KEYFRAME_TIME_STEP - 1e-12);
  if (at > first && at < last && clear) return at;
  return roundKeyTime(last + (last - times[times.length - 2]!));
}

/**
 * Hints [i, j] pair point i of every keyframe but the last with point j of every keyframe but
 * the first (core's matchOutlines); a hint naming a point some keyframe no longer has is dropped.
 */
function withValidHints(scene: MorphScene, notes: KeyframeNote[]): MorphScene {
  const { correspondence } = scene.morph;
  const counts = scene.keyframes.map((k) => k.shape.points.length);
  const firstSide = Math.min(...counts.slice(0, -1));
  const secondSide = Math.min(...counts.slice(1));
  const hints = correspondence.hints.filter(([i, j]) => i < firstSide && j < secondSide);
  if (hints.length === correspondence.hints.length) return scene;
  notes.push("hints-dropped");
  return { ...scene, morph: { ...scene.morph, correspondence: { ...correspondence, hints } } };
}

/** Index correspondence needs equal point counts: with unequal ones the scene switches to "auto" (resampled). */
function withCountsMatched(scene: MorphScene, notes: KeyframeNote[]): MorphScene {
  const { correspondence } = scene.morph;
  const counts = scene.keyframes.map((k) => k.shape.points.length);
  if (correspondence.mode !== "index" || counts.every((c) => c === counts[0])) return scene;
  notes.push("correspondence-auto");
  return { ...scene, morph: { ...scene.morph, correspondence: { ...correspondence, mode: "auto" } } };
}

function settled(scene: MorphScene, key: number): KeyframeEdit {
  const notes: KeyframeNote[] = [];
  const matched = withValidHints(withCountsMatched(scene, notes), notes);
  return { scene: matched, key, notes };
}

/**
 * A new morph scene (the "New" action's result once its shapes are drawn): `shapes` as keyframes
 * at t = 0, 1, 2, …, closed outlines, core's default settings (vector method, M = 9) with index
 * correspondence when the counts agree and "auto" otherwise. The display keeps `base`'s size
 * (the view the shapes were drawn in maps to it) and core's default colours.
 */
export function newMorphScene(
  shapes: readonly (readonly Point[])[],
  title: string,
  base: MorphScene,
): MorphScene {
  const counts = shapes.map((s) => s.length);
  const equal = counts.every((c) => c === counts[0]);
  return {
    version: SCENE_FORMAT_VERSION,
    kind: "morph",
    title,
    closed: true,
    keyframes: shapes.map((points, k) => ({ time: k, shape: { points: points.map((p) => [p[0], p[1]]) } })),
    morph: {
      method: "vector",
      anchor: "first",
      turn: "auto",
      timing: "linear",
      steps: 9,
      fps: base.morph.fps,
      correspondence: { mode: equal ? "index" : "auto", hints: [] },
      spline: { tension: 0.5, grain: 12 },
    },
    display: {
      width: base.display.width,
      height: base.display.height,
      background: "#ffffff",
      startColor: "#e377c2",
      endColor: "#1f77b4",
      middleColor: "#9467bd",
      inbetweenColor: "#8c8c8c",
      showPoints: true,
      showCorrespondence: false,
      showVertexPaths: false,
    },
  } as MorphScene;
}

/**
 * A keyframe with outline `shape` inserted at `time` (before the first keyframe later than it).
 * A point count unlike the others switches index correspondence to "auto"; hints the new
 * outline cannot hold are dropped.
 */
export function withKeyframeInserted(
  scene: MorphScene,
  time: number,
  shape: Shape,
  penAndBrush: Omit<Keyframe, "time" | "shape"> = {},
): KeyframeEdit {
  const later = scene.keyframes.findIndex((k) => k.time > time);
  const key = later < 0 ? scene.keyframes.length : later;
  const keyframes = [...scene.keyframes];
  keyframes.splice(key, 0, { ...penAndBrush, time, shape });
  return settled({ ...scene, keyframes }, key);
}

/**
 * A copy of keyframe `key` as a new keyframe at `time`: its outline (points, feature points and
 * name) and its pen and brush (stroke, strokeWidth, fill).
 */
export function withKeyframeDuplicated(scene: MorphScene, key: number, time: number): KeyframeEdit {
  const { shape, time: _time, ...penAndBrush } = scene.keyframes[key]!;
  const copy: Shape = {
    ...shape,
    points: shape.points.map((p) => [p[0], p[1]]),
    ...(shape.features ? { features: [...shape.features] } : {}),
  };
  return withKeyframeInserted(scene, time, copy, penAndBrush);
}

/** Keyframe `key` removed (the caller keeps at least two); hints that named its points only stay if still valid. */
export function withKeyframeDeleted(scene: MorphScene, key: number): KeyframeEdit {
  const keyframes = scene.keyframes.filter((_, k) => k !== key);
  return settled({ ...scene, keyframes }, Math.min(key, keyframes.length - 1));
}

/**
 * Keyframe `key`'s outline moved `by` places in the order (−1 earlier, +1 later): the outlines
 * of the two keyframes swap and the times stay where they are (times must increase).
 */
export function withKeyframeMoved(scene: MorphScene, key: number, by: -1 | 1): KeyframeEdit {
  const other = key + by;
  if (other < 0 || other >= scene.keyframes.length) return { scene, key, notes: [] };
  // Everything but the time goes with the outline: its pen and brush too.
  const keyframes = scene.keyframes.map((k, i) =>
    i === key
      ? { ...scene.keyframes[other]!, time: k.time }
      : i === other
        ? { ...scene.keyframes[key]!, time: k.time }
        : k,
  );
  return settled({ ...scene, keyframes }, other);
}

/**
 * The range keyframe `key` may be retimed in: strictly between its neighbours, at least
 * KEYFRAME_TIME_STEP from each (the first and the last keyframe are free on their outer side).
 */
export function retimeRange(scene: MorphScene, key: number): { min: number; max: number } {
  const previous = scene.keyframes[key - 1]?.time;
  const next = scene.keyframes[key + 1]?.time;
  return {
    min: previous === undefined ? Number.NEGATIVE_INFINITY : previous + KEYFRAME_TIME_STEP,
    max: next === undefined ? Number.POSITIVE_INFINITY : next - KEYFRAME_TIME_STEP,
  };
}

/**
 * Keyframe `key` at `time` rounded to KEYFRAME_TIME_STEP and clamped to the whole steps inside
 * retimeRange; the scene itself when that is its time already, or when its neighbours leave no
 * whole step between them.
 */
export function withKeyframeRetimed(scene: MorphScene, key: number, time: number): MorphScene {
  const { min, max } = retimeRange(scene, key);
  const lower = Number.isFinite(min)
    ? roundKeyTime(Math.ceil(min / KEYFRAME_TIME_STEP - 1e-9) * KEYFRAME_TIME_STEP)
    : min;
  const upper = Number.isFinite(max)
    ? roundKeyTime(Math.floor(max / KEYFRAME_TIME_STEP + 1e-9) * KEYFRAME_TIME_STEP)
    : max;
  if (!(lower <= upper)) return scene;
  const at = Math.min(upper, Math.max(lower, roundKeyTime(time)));
  if (at === scene.keyframes[key]!.time) return scene;
  return {
    ...scene,
    keyframes: scene.keyframes.map((k, i) => (i === key ? { ...k, time: at } : k)),
  };
}

/**
 * Keyframe `key`'s outline drawn anew (the pen, freehand): its points replaced, its feature
 * points and name dropped (they named the old outline).
 */
export function withKeyShapeDrawn(scene: MorphScene, key: number, points: readonly Point[]): KeyframeEdit {
  const keyframes = scene.keyframes.map((k, i) =>
    i === key ? { ...k, shape: { points: points.map((p): Point => [p[0], p[1]]) } } : k,
  );
  return settled({ ...scene, keyframes }, key);
}
