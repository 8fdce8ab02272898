import { type FfdScene, parseSceneOfKind } from "@animlab/core";
import type { SceneModel } from "../state/sceneModel.js";

/** FFD scenes: core's schema. The lab has no 2D view, so its view transform is the identity. */
export const FFD_SCENE_MODEL: SceneModel<FfdScene> = {
  kind: "ffd",
  parse: (candidate, source) => parseSceneOfKind(candidate, "ffd", source),
  fittedView: () => ({ scale: 1, offsetX: 0, offsetY: 0 }),
};
