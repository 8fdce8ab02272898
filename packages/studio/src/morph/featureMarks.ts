import type { MorphScene } from "@animlab/core";

/**
 * Feature points of a morph scene's keyframes (shape.features: indices of the outline's points):
 * marking and unmarking them, and whether the feature-spline method can use them. The course's
 * feature-point + spline method interpolates only the feature points, the i-th feature of one
 * keyframe with the i-th of the next, so every keyframe needs the same number of them.
 */

/**
 * Point `index` of keyframe `key` marked as a feature point, or unmarked if it was one. The
 * indices stay sorted and unique (feature i of a keyframe is its i-th marked point along the
 * outline); unmarking the last one removes the field.
 */
export function withFeatureToggled(scene: MorphScene, key: number, index: number): MorphScene {
  return {
    ...scene,
    keyframes: scene.keyframes.map((k, i) => {
      if (i !== key) return k;
      const marked = new Set(k.shape.features ?? []);
      if (marked.has(index)) marked.delete(index);
      else marked.add(index);
      const { features: _old, ...shape } = k.shape;
      const features = [...marked].sort((a, b) => a - b);
      return { ...k, shape: features.length > 0 ? { ...shape, features } : shape };
    }),
  };
}

/** Keyframe `key`'s feature points all unmarked. */
export function withFeaturesCleared(scene: MorphScene, key: number): MorphScene {
  return {
    ...scene,
    keyframes: scene.keyframes.map((k, i) => {
      if (i !== key || !k.shape.features) return k;
      const { features: _old, ...shape } = k.shape;
      return { ...k, shape };
    }),
  };
}

/**
 * The features keyframe `key` gives the feature-spline method, as core counts them: its marked
 * points (unique, within the outline) and, for an open outline resampled by automatic
 * correspondence, both ends too (core's resampleOutline keeps the ends of an open polyline).
 */
export function effectiveFeatureCount(scene: MorphScene, key: number): number {
  const { shape } = scene.keyframes[key]!;
  const n = shape.points.length;
  const marked = new Set((shape.features ?? []).filter((f) => f >= 0 && f < n));
  if (!scene.closed && scene.morph.correspondence.mode === "auto" && marked.size > 0) {
    marked.add(0);
    marked.add(n - 1);
  }
  return marked.size;
}

/** Why the feature-spline method cannot morph a scene's keyframes as marked. */
export type FeatureSplineProblem =
  /** No keyframe has feature points (core would interpolate every point, silently). */
  | { kind: "none"; minimum: number }
  /** Some keyframes have fewer than `minimum` (numbers from 1). */
  | { kind: "few"; keys: number[]; minimum: number }
  /** The keyframes' counts differ (`counts[k]` for keyframe k). */
  | { kind: "mismatch"; counts: number[]; minimum: number };

/**
 * What stops a feature-spline scene from morphing by its feature points, or null when every
 * keyframe has the same number of them, at least 3 on closed outlines (a closed spline through
 * fewer is no outline) and 2 on open ones; null too for every other method.
 */
export function featureSplineProblem(scene: MorphScene): FeatureSplineProblem | null {
  if (scene.morph.method !== "feature-spline") return null;
  const minimum = scene.closed ? 3 : 2;
  const counts = scene.keyframes.map((_, k) => effectiveFeatureCount(scene, k));
  if (counts.every((c) => c === 0)) return { kind: "none", minimum };
  const few = counts.flatMap((c, k) => (c < minimum ? [k + 1] : []));
  if (few.length > 0) return { kind: "few", keys: few, minimum };
  if (counts.some((c) => c !== counts[0])) return { kind: "mismatch", counts, minimum };
  return null;
}
