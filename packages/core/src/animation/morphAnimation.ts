import { buildSceneMorph } from "../build/morphBuild.js";
import { AnimlabInputError } from "../errors.js";
import { morphSceneDrawing } from "../render/morphDrawing.js";
import type { MorphScene } from "../scene/schema.js";
import { drawingFrameSource, type FrameSource } from "./frameSource.js";
import type { AnimationSettings } from "./settings.js";

/**
 * A morph scene's own animation settings: from the first to the last keyframe time (or one
 * second per keyframe interval when the times are not seconds-like), at the scene's fps.
 */
export function morphAnimationSettings(scene: MorphScene): AnimationSettings {
  const span = scene.keyframes[scene.keyframes.length - 1]!.time - scene.keyframes[0]!.time;
  return {
    width: scene.display.width,
    height: scene.display.height,
    fps: scene.morph.fps,
    duration: span >= 0.5 ? span : 2,
    loop: false,
  };
}

/** The morph's animation for every output: frame i draws the in-between at the frame's time, on a fixed view. */
export function morphAnimation(
  scene: MorphScene,
  settings: AnimationSettings = morphAnimationSettings(scene),
): FrameSource {
  if (scene?.kind !== "morph")
    throw new AnimlabInputError("scene.kind", scene?.kind, '"morph" (this animates a morph scene)');
  const sized: MorphScene = {
    ...scene,
    display: { ...scene.display, width: settings.width, height: settings.height },
  };
  const built = buildSceneMorph(sized);
  const { view } = morphSceneDrawing(sized, { built });
  const t0 = scene.keyframes[0]!.time;
  const span = scene.keyframes[scene.keyframes.length - 1]!.time - t0;
  return drawingFrameSource({
    settings,
    title: scene.title,
    draw: (time) => morphSceneDrawing(sized, { built, view, time: t0 + (span * time) / settings.duration }),
  });
}
