import { AnimlabInputError } from "../errors.js";
import type { Drawing } from "../render/drawing.js";
import { morphSceneDrawing } from "../render/morphDrawing.js";
import { motionSceneDrawing } from "../render/motionDrawing.js";
import { pathSceneDrawing } from "../render/pathDrawing.js";
import { type MorphSampleResult, sampleMorphScene } from "./sampleMorph.js";
import { type MotionSampleResult, sampleMotionScene } from "./sampleMotion.js";
import { type PathSample, samplePathScene } from "./samplePath.js";
import type { Scene } from "./schema.js";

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

/** The evaluated geometry of any scene (what `animlab sample` prints). */
export function sampleScene(scene: Scene): PathSample | MotionSampleResult | MorphSampleResult {
  switch (scene.kind) {
    case "path":
      return samplePathScene(scene);
    case "motion":
      return sampleMotionScene(scene);
    case "morph":
      return sampleMorphScene(scene);
    case "ffd":
      throw new AnimlabInputError(
        "kind",
        scene.kind,
        "a scene that needs no mesh; sample FFD scenes with sampleFfdScene(scene, mesh)",
      );
  }
}
