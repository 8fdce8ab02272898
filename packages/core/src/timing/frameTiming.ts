import { AnimlabInputError } from "../errors.js";

/**
 * Frame timing shared by every animated output (the studio's export dialog and `animlab
 * render`), so that a GIF, a video and a PNG sequence of the same animation show the same
 * frames at the same times.
 *
 * Convention. Let n = round(duration · fps), the number of frame intervals.
 *
 * - A non-looping animation has N = n + 1 frames, so that both ends are shown: frame 0 at
 *   t = 0 and frame n exactly at t = duration.
 * - A looping (cyclic) animation has N = n frames: the frame at t = duration would repeat
 *   frame 0 when the animation wraps, so it is left out.
 *
 * Frame i is at t = i / fps, except that the last frame of a non-looping animation is at
 * exactly `duration` (it equals n / fps when duration · fps is a whole number, and stays at the
 * end time, not a rounded neighbour, when it is not). Frames are shown at a constant rate: a
 * video presents frame i at i / fps whatever its content time.
 *
 * A frame range [firstFrame, lastFrame] (inclusive, indices into the whole animation) picks
 * part of it; range frame j is animation frame firstFrame + j.
 */
export interface FrameTimingOptions {
  /** Seconds, in (0, MAX_ANIMATION_DURATION]. */
  duration: number;
  /** Frames per second, in (0, MAX_FPS]; need not be whole (29.97). */
  fps: number;
  /** A cyclic animation: the end frame is not repeated. Default false. */
  loop?: boolean;
  /** First frame of the range (animation index); default 0. */
  firstFrame?: number;
  /** Last frame of the range (animation index, inclusive); default the last frame. */
  lastFrame?: number;
}

/**
 * The validated timing of an animation's frames (see FrameTimingOptions for the convention): the
 * whole animation's frame count, the chosen range and each range frame's time.
 */
export interface FrameTiming {
  /** Seconds from frame 0 to the end frame, in (0, MAX_ANIMATION_DURATION]. */
  readonly duration: number;
  /** Frames per second, in (0, MAX_FPS]. */
  readonly fps: number;
  /** A cyclic animation: the frame at t = duration is left out (it would repeat frame 0). */
  readonly loop: boolean;
  /** Frames in the whole animation (N above). */
  readonly totalFrames: number;
  /** Animation index of the range's first frame. */
  readonly firstFrame: number;
  /** Animation index of the range's last frame (inclusive). */
  readonly lastFrame: number;
  /** Frames in the range: lastFrame − firstFrame + 1. */
  readonly frameCount: number;
  /** Time in seconds of range frame `index` (0 ≤ index < frameCount). */
  frameTime(index: number): number;
}

/** Highest frame rate an animation may ask for, in frames per second. */
export const MAX_FPS = 240;
/** Longest animation, in seconds (an hour). */
export const MAX_ANIMATION_DURATION = 3600;
/** No output holds more frames than this (an hour at 240 fps is 864 000: ask for a range). */
export const MAX_FRAMES = 100_000;

/** The number of frames of a whole animation (see the convention above); validates its input. */
export function animationFrameCount(duration: number, fps: number, loop: boolean): number {
  requirePositive("fps", fps, MAX_FPS);
  requirePositive("duration", duration, MAX_ANIMATION_DURATION);
  const intervals = Math.round(duration * fps);
  if (intervals < 1) {
    throw new AnimlabInputError(
      "duration",
      duration,
      `at least half a frame interval at ${fps} fps (${Number((0.5 / fps).toPrecision(3))} s), so that the animation has an end`,
    );
  }
  const count = loop ? intervals : intervals + 1;
  if (count > MAX_FRAMES) {
    throw new AnimlabInputError(
      "duration",
      duration,
      `at most ${MAX_FRAMES} frames at ${fps} fps (duration · fps gives ${count} frames)`,
    );
  }
  return count;
}

/** Validates the options and returns the timing of every frame in the range. */
export function frameTiming(options: FrameTimingOptions): FrameTiming {
  const { duration, fps } = options;
  const loop = options.loop ?? false;
  if (typeof loop !== "boolean") throw new AnimlabInputError("loop", loop, "true or false");
  const totalFrames = animationFrameCount(duration, fps, loop);
  const last = totalFrames - 1;
  const firstFrame = requireFrameIndex("firstFrame", options.firstFrame ?? 0, 0, last);
  const lastFrame = requireFrameIndex("lastFrame", options.lastFrame ?? last, firstFrame, last);
  const frameCount = lastFrame - firstFrame + 1;
  const endFrame = loop ? -1 : last;
  return {
    duration,
    fps,
    loop,
    totalFrames,
    firstFrame,
    lastFrame,
    frameCount,
    frameTime(index: number): number {
      requireFrameIndex("frame", index, 0, frameCount - 1);
      const frame = firstFrame + index;
      return frame === endFrame ? duration : frame / fps;
    },
  };
}

/** The times of every frame of the range, in order. */
export function frameTimes(timing: FrameTiming): Float64Array {
  const times = new Float64Array(timing.frameCount);
  for (let i = 0; i < times.length; i++) times[i] = timing.frameTime(i);
  return times;
}

function requirePositive(field: string, value: unknown, max: number): number {
  if (typeof value !== "number" || !Number.isFinite(value) || value <= 0 || value > max) {
    throw new AnimlabInputError(field, value, `a finite number in (0, ${max}]`);
  }
  return value;
}

function requireFrameIndex(field: string, value: unknown, min: number, max: number): number {
  if (typeof value !== "number" || !Number.isInteger(value) || value < min || value > max) {
    const range = min === max ? `${min}` : `an integer in [${min}, ${max}]`;
    throw new AnimlabInputError(field, value, min === max ? `${range} (the only frame)` : range);
  }
  return value;
}
