import { AnimlabInputError } from "../errors.js";
import { type FrameTiming, frameTiming } from "../timing/frameTiming.js";

/** What the user chooses when exporting an animation (studio dialog, `animlab render` options). */
export interface AnimationSettings {
  /** Picture width in pixels. */
  width: number;
  /** Picture height in pixels. */
  height: number;
  /** Frames per second. */
  fps: number;
  /** Seconds from the first to the end frame (see frameTiming for the convention). */
  duration: number;
  /** First frame to output (animation index); default 0. */
  firstFrame?: number;
  /** Last frame to output (animation index, inclusive); default the last frame. */
  lastFrame?: number;
  /** A cyclic animation: the end frame is left out, and a GIF repeats forever. */
  loop: boolean;
}

/** Validated settings: the picture size and the timing of every frame to output. */
export interface ResolvedAnimationSettings {
  readonly width: number;
  readonly height: number;
  readonly timing: FrameTiming;
}

/** Same limits as a scene's display size. */
export const MIN_ANIMATION_SIZE = 16;
/** Largest picture width or height in pixels (the same limit as a scene's display size). */
export const MAX_ANIMATION_SIZE = 8192;

/** Defaults of the studio dialog and the CLI (the size defaults to the scene's display size). */
export const ANIMATION_DEFAULTS: Readonly<{ fps: number; duration: number; loop: boolean }> = {
  fps: 24,
  duration: 3,
  loop: false,
};

/**
 * Checks every field and returns the size and frame timing; throws AnimlabInputError naming
 * the field (`width`, `height`, `fps`, `duration`, `firstFrame`, `lastFrame`, `loop`) and value.
 */
export function validateAnimationSettings(settings: AnimationSettings): ResolvedAnimationSettings {
  if (typeof settings !== "object" || settings === null) {
    throw new AnimlabInputError("settings", settings, "an object with width, height, fps, duration, loop");
  }
  const width = requireSize("width", settings.width);
  const height = requireSize("height", settings.height);
  const timing = frameTiming({
    duration: settings.duration,
    fps: settings.fps,
    loop: settings.loop,
    ...(settings.firstFrame !== undefined ? { firstFrame: settings.firstFrame } : {}),
    ...(settings.lastFrame !== undefined ? { lastFrame: settings.lastFrame } : {}),
  });
  return { width, height, timing };
}

function requireSize(field: string, value: unknown): number {
  if (
    typeof value !== "number" ||
    !Number.isInteger(value) ||
    value < MIN_ANIMATION_SIZE ||
    value > MAX_ANIMATION_SIZE
  ) {
    throw new AnimlabInputError(
      field,
      value,
      `an integer number of pixels in [${MIN_ANIMATION_SIZE}, ${MAX_ANIMATION_SIZE}]`,
    );
  }
  return value;
}
