import { AnimlabInputError } from "../errors.js";
import type { Scene } from "../scene/schema.js";
import type { Drawing } from "./drawing.js";
import { morphSceneDrawing } from "./morphDrawing.js";
import { motionSceneDrawing } from "./motionDrawing.js";
import { pathSceneDrawing } from "./pathDrawing.js";

/** The still picture of any scene: a path; a motion with its markers and the object at the end; a morph's onion skin. */
export function sceneDrawing(scene: Scene): Drawing {
  switch (scene.kind) {
    case "path":
      return pathSceneDrawing(scene);
    case "motion":
      return motionSceneDrawing(scene);
    case "morph":
      return morphSceneDrawing(scene);
    case "ffd":
      // A 3D mesh is drawn by a real renderer (the studio's three.js view), not by this 2D display list.
      throw new AnimlabInputError(
        "kind",
        scene.kind,
        'a 2D scene ("path", "motion" or "morph"); FFD scenes are drawn in 3D',
      );
  }
}
