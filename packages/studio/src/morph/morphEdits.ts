import type { MorphScene } from "@animlab/core";
import { t } from "../i18n/index.js";

/**
 * Pure edits of a morph scene's keyframe shapes; each returns a new candidate scene for core to
 * validate. With correspondence "index" (point i matches point i) every keyframe must keep the
 * same number of points, so adding or deleting a point does the same at the same index in every
 * keyframe: the other keyframes get the midpoint of their matching edge (or, appending to an
 * open shape, a point continuing the last edge). With correspondence "auto" only the edited
 * keyframe changes. Feature indices are renumbered to follow their points.
 */

type Point = [number, number];
type Keyframe = MorphScene["keyframes"][number];

function withShape(key: Keyframe, points: Point[], features: number[] | undefined): Keyframe {
  const { features: _old, ...shape } = key.shape;
  return { ...key, shape: { ...shape, points, ...(features ? { features } : {}) } };
}

export function withKeyPointMoved(scene: MorphScene, key: number, index: number, point: Point): MorphScene {
  return {
    ...scene,
    keyframes: scene.keyframes.map((k, i) =>
      i === key
        ? withShape(
            k,
            k.shape.points.map((p, j) => (j === index ? point : p)),
            k.shape.features,
          )
        : k,
    ),
  };
}

/** The point a keyframe that was not edited gets at `index` (the midpoint of its matching edge). */
function companionPoint(points: readonly Point[], index: number, closed: boolean): Point {
  const n = points.length;
  if (index > 0 && index < n) {
    const a = points[index - 1]!;
    const b = points[index]!;
    return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  }
  if (closed || n < 2) {
    const a = points[n - 1]!;
    const b = points[0]!;
    return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  }
  // Open shape, index at an end: continue the end edge by half its length.
  const [a, b] = index === 0 ? [points[1]!, points[0]!] : [points[n - 2]!, points[n - 1]!];
  return [b[0] + (b[0] - a[0]) / 2, b[1] + (b[1] - a[1]) / 2];
}

/** Inserts `point` at `index` of keyframe `key` (index = count appends). */
export function withKeyPointInserted(
  scene: MorphScene,
  key: number,
  index: number,
  point: Point,
): MorphScene {
  const everyKey = scene.morph.correspondence.mode === "index";
  const at = Math.min(index, scene.keyframes[key]!.shape.points.length);
  return withHintsRenumbered(
    {
      ...scene,
      keyframes: scene.keyframes.map((k, i) => {
        if (i !== key && !everyKey) return k;
        const points = [...k.shape.points] as Point[];
        const here = Math.min(index, points.length);
        points.splice(
          here,
          0,
          i === key ? point : companionPoint(k.shape.points as Point[], here, scene.closed),
        );
        const features = k.shape.features?.map((f) => (f >= here ? f + 1 : f));
        return withShape(k, points, features);
      }),
    },
    key,
    (p) => (p >= at ? p + 1 : p),
  );
}

export function withKeyPointDeleted(scene: MorphScene, key: number, index: number): MorphScene {
  const everyKey = scene.morph.correspondence.mode === "index";
  return withHintsRenumbered(
    {
      ...scene,
      keyframes: scene.keyframes.map((k, i) => {
        if (i !== key && !everyKey) return k;
        const points = k.shape.points.filter((_, j) => j !== index) as Point[];
        const features = k.shape.features?.filter((f) => f !== index).map((f) => (f > index ? f - 1 : f));
        return withShape(k, points, features);
      }),
    },
    key,
    (p) => (p === index ? null : p > index ? p - 1 : p),
  );
}

/**
 * Hints [i, j] follow their points when keyframe `key`'s points are renumbered (`map`, null for
 * a deleted point, whose hints go). Point i of a hint is a point of every keyframe but the last,
 * j of every keyframe but the first: with index correspondence every keyframe is renumbered alike
 * (both sides follow); with two keyframes, editing the first renumbers i and the second j. With
 * automatic correspondence and more keyframes one side names points of several keyframes, only
 * one of which changed, so the hints stay as they are.
 */
function withHintsRenumbered(scene: MorphScene, key: number, map: (p: number) => number | null): MorphScene {
  const { correspondence } = scene.morph;
  if (correspondence.hints.length === 0) return scene;
  const everyKey = correspondence.mode === "index";
  const two = scene.keyframes.length === 2;
  if (!everyKey && !two) return scene;
  const first = everyKey || key === 0;
  const second = everyKey || key === 1;
  const hints: [number, number][] = [];
  for (const [i, j] of correspondence.hints) {
    const ni = first ? map(i) : i;
    const nj = second ? map(j) : j;
    if (ni !== null && nj !== null) hints.push([ni, nj]);
  }
  return withMorph(scene, { correspondence: { ...correspondence, hints } });
}

/** The fewest points a keyframe of this scene may have. */
export function minimumMorphPoints(scene: MorphScene): number {
  return scene.closed ? 3 : 2;
}

/** The scene with `morph` settings changed. */
export function withMorph(scene: MorphScene, change: Partial<MorphScene["morph"]>): MorphScene {
  return { ...scene, morph: { ...scene.morph, ...change } };
}

export function withDisplay(scene: MorphScene, change: Partial<MorphScene["display"]>): MorphScene {
  return { ...scene, display: { ...scene.display, ...change } };
}

/**
 * Keyframe `key`'s outline replaced by imported points with their feature points (an SVG
 * shape). With correspondence "index" and a new point count the scene switches to "auto"
 * (resampled), the only way the counts can differ; hints are dropped, since their point indices
 * refer to the old outline. `notes` says what else changed.
 */
export function withKeyShapeImported(
  scene: MorphScene,
  key: number,
  points: Point[],
  features: number[],
  name: string,
): { scene: MorphScene; notes: string[] } {
  const notes: string[] = [];
  let { correspondence } = scene.morph;
  const counts = scene.keyframes.map((k, i) => (i === key ? points.length : k.shape.points.length));
  if (correspondence.mode === "index" && counts.some((c) => c !== counts[0])) {
    correspondence = { ...correspondence, mode: "auto" };
    notes.push(t("morphDraw:notes.correspondence-auto"));
  }
  if (correspondence.hints.length > 0) {
    correspondence = { ...correspondence, hints: [] };
    notes.push(t("morphDraw:notes.importHintsDropped"));
  }
  const keyframes = scene.keyframes.map((k, i) => {
    if (i !== key) return k;
    const { features: _old, name: _name, ...shape } = k.shape;
    return {
      ...k,
      shape: { ...shape, name, points, ...(features.length > 0 ? { features } : {}) },
    };
  });
  return { scene: { ...scene, keyframes, morph: { ...scene.morph, correspondence } }, notes };
}

/** The letter a placed hint is shown with: a, b, ..., z, then a2, b2, ... */
export function hintLetter(h: number): string {
  const letter = String.fromCharCode(97 + (h % 26));
  return h < 26 ? letter : `${letter}${Math.floor(h / 26) + 1}`;
}

/** The scene with hint [i, j] appended to correspondence.hints (core checks it against the outlines). */
export function withHintAdded(scene: MorphScene, hint: [number, number]): MorphScene {
  const { correspondence } = scene.morph;
  return withMorph(scene, { correspondence: { ...correspondence, hints: [...correspondence.hints, hint] } });
}

export function withHintRemoved(scene: MorphScene, index: number): MorphScene {
  const { correspondence } = scene.morph;
  return withMorph(scene, {
    correspondence: { ...correspondence, hints: correspondence.hints.filter((_, h) => h !== index) },
  });
}
