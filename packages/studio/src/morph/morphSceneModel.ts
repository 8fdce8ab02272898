import {
  AnimlabInputError,
  buildSceneMorph,
  type Morph,
  type MorphScene,
  morphSceneDrawing,
  parseSceneOfKind,
  SceneValidationError,
} from "@animlab/core";
import { t } from "../i18n/index.js";
import type { SceneModel } from "../state/sceneModel.js";
import { onlyPointsMoved } from "./movedPoints.js";

/**
 * core's buildSceneMorph for recent scenes (scenes are immutable, so identity is the key). A
 * few entries are kept: the lab draws the scene and, side by side, the same scene with another
 * method.
 */
export class SceneMorphCache {
  private entries: { scene: MorphScene; built: Morph }[] = [];

  get(scene: MorphScene): Morph {
    const hit = this.entries.find((entry) => entry.scene === scene);
    if (hit) return hit.built;
    const built = buildSceneMorph(scene);
    this.entries.unshift({ scene, built });
    if (this.entries.length > 4) this.entries.length = 4;
    return built;
  }
}

/**
 * Morph scenes: core's schema (parseSceneOfKind), then core's build of the morph, whose
 * refusals are reported like schema errors. A candidate that only moves points of the last
 * accepted scene (a drag) skips the schema: it cannot fail it (movedPoints.ts).
 */
export function morphSceneModel(cache: SceneMorphCache): SceneModel<MorphScene> {
  /** The last scene accepted: a candidate that only moves its points skips the schema (movedPoints.ts). */
  let accepted: MorphScene | null = null;
  return {
    kind: "morph",
    parse(candidate, source) {
      const scene =
        accepted && onlyPointsMoved(accepted, candidate)
          ? candidate
          : parseSceneOfKind(candidate, "morph", source);
      try {
        cache.get(scene);
      } catch (error) {
        if (!(error instanceof AnimlabInputError)) throw error;
        throw new SceneValidationError(
          [{ path: error.field, message: t("morph:actions.mustBe", { allowed: error.allowed }) }],
          source,
        );
      }
      accepted = scene;
      return scene;
    },
    fittedView: (scene) => morphSceneDrawing(scene, { built: cache.get(scene) }).view,
  };
}
