import { motionSceneDrawing } from "../render/motionDrawing.js";
import { type PathDrawing, pathSceneDrawing } from "../render/pathDrawing.js";
import { type MotionSampleResult, sampleMotionScene } from "./sampleMotion.js";
import { type PathSample, samplePathScene } from "./samplePath.js";
import type { Scene } from "./schema.js";

/** The still picture of any scene: a path, or a motion with its markers and the object at the end. */
export function sceneDrawing(scene: Scene): PathDrawing {
  switch (scene.kind) {
    case "path":
      return pathSceneDrawing(scene);
    case "motion":
      return motionSceneDrawing(scene);
  }
}

/** The evaluated geometry of any scene (what `animlab sample` prints). */
export function sampleScene(scene: Scene): PathSample | MotionSampleResult {
  switch (scene.kind) {
    case "path":
      return samplePathScene(scene);
    case "motion":
      return sampleMotionScene(scene);
  }
}
