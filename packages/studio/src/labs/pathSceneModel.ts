import { type PathScene, parseSceneOfKind, pathSceneDrawing } from "@animlab/core";
import type { SceneModel } from "../state/sceneModel.js";

/** Path scenes: core's schema, and the fit of core's path drawing. */
export const PATH_SCENE_MODEL: SceneModel<PathScene> = {
  kind: "path",
  parse: (candidate, source) => parseSceneOfKind(candidate, "path", source),
  fittedView: (scene) => pathSceneDrawing(scene).view,
};
