import { AnimlabInputError } from "../errors.js";
import type { MorphScene } from "../scene/schema.js";

/**
 * The rule of the course's feature-point + spline method (`morph.method: "feature-spline"`) on a
 * scene's keyframes: the method interpolates only the feature points (`keyframes[k].shape.features`),
 * the i-th feature of one keyframe with the i-th of the next, and draws a Cardinal spline through
 * them. So every keyframe needs the same number of them, at least 3 on closed outlines (a closed
 * spline through fewer is no outline) and 2 on open ones. A scene that asks for the method with no
 * feature point marked is refused, not morphed point by point in silence (issue 15).
 *
 * One rule for every front end: buildSceneMorph refuses such a scene (so `animlab render`,
 * `sample`, `export` and `check` say why), and the studio's Morph lab reads featureSplineProblem
 * to tell the student what to mark while the keyframes alone are shown.
 */

/** Why the feature-spline method cannot morph a scene's keyframes as marked. */
export type FeatureSplineProblem =
  /** No keyframe has feature points. */
  | { kind: "none"; minimum: number }
  /** Keyframes `keys` (indices from 0) have fewer than `minimum`. */
  | { kind: "few"; keys: number[]; minimum: number }
  /** The keyframes' counts differ (`counts[k]` for keyframe k). */
  | { kind: "mismatch"; counts: number[]; minimum: number };

/**
 * The features keyframe `key` gives the feature-spline method, as the Morph counts them: its
 * marked points (unique, within the outline) and, for an open outline resampled by automatic
 * correspondence, both ends too (resampleOutline keeps the ends of an open polyline).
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

/**
 * What stops a feature-spline scene from morphing by its feature points, or null when every
 * keyframe has the same number of them, at least 3 on closed outlines and 2 on open ones; null
 * too for every other method.
 */
export function featureSplineProblem(scene: MorphScene): FeatureSplineProblem | null {
  if (scene.morph.method !== "feature-spline") return null;
  const minimum = scene.closed ? 3 : 2;
  const counts = scene.keyframes.map((_, k) => effectiveFeatureCount(scene, k));
  if (counts.every((c) => c === 0)) return { kind: "none", minimum };
  const few = counts.flatMap((c, k) => (c < minimum ? [k] : []));
  if (few.length > 0) return { kind: "few", keys: few, minimum };
  if (counts.some((c) => c !== counts[0])) return { kind: "mismatch", counts, minimum };
  return null;
}

/**
 * The refusal of a feature-spline scene whose feature points do not allow the method, naming the
 * first keyframe's `shape.features` that must change (path ["keyframes", k, "shape", "features"]).
 */
export function featureSplineError(scene: MorphScene, problem: FeatureSplineProblem): AnimlabInputError {
  const key =
    problem.kind === "none"
      ? 0
      : problem.kind === "few"
        ? problem.keys[0]!
        : problem.counts.findIndex((c) => c !== problem.counts[0]);
  const field = `keyframes[${key}].shape.features`;
  const features = scene.keyframes[key]!.shape.features ?? [];
  const outline = scene.closed ? "a closed outline" : "an open outline";
  const allowed =
    problem.kind === "mismatch"
      ? `${problem.counts[0]} feature points like keyframes[0].shape.features (morph.method "feature-spline" matches the i-th feature point of each keyframe with the i-th of the next)`
      : `at least ${problem.minimum} feature points on every keyframe (${outline}; morph.method "feature-spline" interpolates only the feature points: mark them, or choose another method)`;
  return new AnimlabInputError(field, features, allowed, ["keyframes", key, "shape", "features"]);
}

/** Throws featureSplineError when a feature-spline scene's feature points do not allow the method. */
export function requireFeatureSplineFeatures(scene: MorphScene): void {
  const problem = featureSplineProblem(scene);
  if (problem) throw featureSplineError(scene, problem);
}
