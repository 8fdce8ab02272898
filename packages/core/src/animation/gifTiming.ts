/**
 * GIF frame timing. A GIF gives each frame a delay in hundredths of a second, which cannot show
 * 1/24 s exactly; the delays here are the differences of the rounded presentation times
 * round(100 · i / fps), so the error never accumulates: after any number of frames the GIF is
 * within 5 ms of the animation's clock (24 fps gives 4, 4, 5, 4, 4, 4, 4, 4, 5, … hundredths: 100 in 24 frames).
 */

/** Delays below this many hundredths are shown as about 10 hundredths by most GIF players. */
export const GIF_MIN_RELIABLE_DELAY = 2;

/** The delay of every frame in hundredths of a second (the last frame's is one frame interval). */
export function gifFrameDelays(frameCount: number, fps: number): Uint16Array {
  const delays = new Uint16Array(frameCount);
  for (let i = 0; i < frameCount; i++) {
    delays[i] = Math.round((100 * (i + 1)) / fps) - Math.round((100 * i) / fps);
  }
  return delays;
}

/** The GIF repeat count for gifenc: 0 repeats forever (a looping animation), −1 plays once. */
export function gifRepeat(loop: boolean): number {
  return loop ? 0 : -1;
}

/** A warning for frame rates GIF players cannot show faithfully, or null. */
export function gifTimingWarning(fps: number): string | null {
  if (fps <= 100 / GIF_MIN_RELIABLE_DELAY) return null;
  return `GIF players show frames shorter than 20 ms (${fps} fps) at about 100 ms each; use at most 50 fps for a GIF, or a video format`;
}
