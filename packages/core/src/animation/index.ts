/**
 * @animlab/core/animation: frame timing, export settings and frame sources shared by every
 * animated output (the studio's "Export animation…" dialog and `animlab render`).
 */

export {
  animationFrameCount,
  type FrameTiming,
  type FrameTimingOptions,
  frameTimes,
  frameTiming,
  MAX_ANIMATION_DURATION,
  MAX_FPS,
  MAX_FRAMES,
} from "../timing/frameTiming.js";
export { FRAME_FILE_PATTERN, frameFileName } from "./frameFiles.js";
export { type DrawingFrameSourceOptions, drawingFrameSource, type FrameSource } from "./frameSource.js";
export { GIF_MIN_RELIABLE_DELAY, gifFrameDelays, gifRepeat, gifTimingWarning } from "./gifTiming.js";
export { pathTensionAnimation, sweepTension, tensionCaption } from "./pathTensionAnimation.js";
export { describeTimeLeft, estimateSecondsLeft } from "./progressEstimate.js";
export {
  defaultSceneAnimation,
  findSceneAnimation,
  type SceneAnimation,
  sceneAnimations,
  TENSION_SWEEP,
} from "./sceneAnimations.js";
export {
  ANIMATION_DEFAULTS,
  type AnimationSettings,
  MAX_ANIMATION_SIZE,
  MIN_ANIMATION_SIZE,
  type ResolvedAnimationSettings,
  validateAnimationSettings,
} from "./settings.js";
