import type { MorphScene } from "@animlab/core";

/**
 * Feature points of a morph scene's keyframes (shape.features: indices of the outline's points):
 * marking and unmarking them, and (core's rule, re-exported) whether the feature-spline method
 * can use them. The course's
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
 * Whether the feature-spline method can use a scene's feature points is core's rule
 * (featureSplineProblem: the same number on every keyframe, at least 3 on closed outlines and 2
 * on open ones; core's buildSceneMorph refuses a scene that breaks it, so `animlab render` and
 * `sample` say the same); the lab reads it from there.
 */
export { effectiveFeatureCount, type FeatureSplineProblem, featureSplineProblem } from "@animlab/core";
