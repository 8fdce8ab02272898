import {
  AnimlabInputError,
  type MotionScene,
  motionSceneDrawing,
  parseSceneOfKind,
  SceneValidationError,
} from "@animlab/core";
import { t } from "../i18n/index.js";
import type { SceneModel } from "../state/sceneModel.js";
import type { SceneMotionCache } from "./sceneMotionCache.js";

/**
 * Motion scenes: core's schema, and then core's build of the motion, which refuses what the
 * schema lets through: a velocity curve whose spline would make time go back between two keys,
 * an absolute distance beyond the path's length. Those refusals are reported like schema
 * errors, with the JSON path (`motion.profile.keys[1..2]`, `motion.distance.to`).
 */
export function motionSceneModel(cache: SceneMotionCache): SceneModel<MotionScene> {
  return {
    kind: "motion",
    parse(candidate, source) {
      const scene = parseSceneOfKind(candidate, "motion", source);
      try {
        cache.get(scene);
      } catch (error) {
        if (!(error instanceof AnimlabInputError)) throw error;
        const path = error.field.startsWith("motion.") ? error.field : `motion.profile.${error.field}`;
        throw new SceneValidationError(
          [{ path, message: t("motion:errors.mustBe", { allowed: error.allowed }) }],
          source,
        );
      }
      return scene;
    },
    fittedView: (scene) => motionSceneDrawing(scene, { built: cache.get(scene), time: 0 }).view,
  };
}
