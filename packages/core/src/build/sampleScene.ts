import { AnimlabInputError } from "../errors.js";
import type { Scene } from "../scene/schema.js";
import { type MorphSampleResult, sampleMorphScene } from "./sampleMorph.js";
import { type MotionSampleResult, sampleMotionScene } from "./sampleMotion.js";
import { type PathSample, samplePathScene } from "./samplePath.js";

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
