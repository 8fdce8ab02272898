import { t } from "../i18n/index.js";
import type { FeatureSplineProblem } from "./featureMarks.js";

/**
 * What the Morph lab says when the feature-spline method cannot use the keyframes' feature
 * points (featureSplineProblem): what is wrong and what to do (mark them with the Feature points
 * tool, the same number on every keyframe).
 */
export function featureProblemText(problem: FeatureSplineProblem): string {
  const separator = t("morphDraw:features.separator");
  switch (problem.kind) {
    case "none":
      return t("morphDraw:features.none", { minimum: problem.minimum });
    case "few":
      // Keyframes are numbered from 1 for the student (core's indices are from 0).
      return t("morphDraw:features.few", {
        keys: problem.keys.map((k) => k + 1).join(separator),
        minimum: problem.minimum,
      });
    case "mismatch":
      return t("morphDraw:features.mismatch", {
        counts: problem.counts
          .map((c, k) => t("morphDraw:features.count", { key: k + 1, count: c }))
          .join(separator),
      });
  }
}
