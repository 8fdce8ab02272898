import { buildSceneMotion } from "../build/motionBuild.js";
import { AnimlabInputError } from "../errors.js";
import { motionSceneDrawing } from "../render/motionDrawing.js";
import type { MotionScene } from "../scene/schema.js";
import { drawingFrameSource, type FrameSource } from "./frameSource.js";
import type { AnimationSettings } from "./settings.js";

/** A motion scene's own animation settings: its duration, fps and display size, played once. */
export function motionAnimationSettings(scene: MotionScene): AnimationSettings {
  return {
    width: scene.display.width,
    height: scene.display.height,
    fps: scene.motion.fps,
    duration: scene.motion.duration,
    loop: false,
  };
}

/**
 * The animation of a motion scene for every output (GIF, video, PNG sequence; studio and CLI):
 * frame i draws the scene with the object at the frame's time. The motion (path, arc-length
 * table, frames) is built once and the view is fitted once, so the picture does not move
 * between frames. Content time runs over the scene's own duration: a different export duration
 * plays the motion faster or slower.
 */
export function motionAnimation(
  scene: MotionScene,
  settings: AnimationSettings = motionAnimationSettings(scene),
): FrameSource {
  if (scene?.kind !== "motion") {
    throw new AnimlabInputError("scene.kind", scene?.kind, '"motion" (this animates a motion scene)');
  }
  const sized: MotionScene = {
    ...scene,
    display: { ...scene.display, width: settings.width, height: settings.height },
  };
  const built = buildSceneMotion(sized);
  const { view } = motionSceneDrawing(sized, { built, time: 0 });
  const timeScale = scene.motion.duration / settings.duration;
  return drawingFrameSource({
    settings,
    title: scene.title,
    draw: (time) => motionSceneDrawing(sized, { built, view, time: time * timeScale }),
  });
}
