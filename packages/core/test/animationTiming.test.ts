import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  ANIMATION_DEFAULTS,
  animationFrameCount,
  describeTimeLeft,
  estimateSecondsLeft,
  FRAME_FILE_PATTERN,
  frameFileName,
  frameTimes,
  frameTiming,
  gifFrameDelays,
  gifRepeat,
  gifTimingWarning,
  MAX_FRAMES,
  validateAnimationSettings,
} from "../src/animation/index.js";
import { AnimlabInputError } from "../src/errors.js";

/** The AnimlabInputError thrown by `run`, checked to name `field` and carry `value`. */
function inputError(run: () => unknown, field: string, value: unknown): AnimlabInputError {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(AnimlabInputError);
    const input = error as AnimlabInputError;
    expect(input.field).toBe(field);
    expect(input.value).toBe(value);
    expect(input.message.startsWith(`${field} must be `)).toBe(true);
    return input;
  }
  throw new Error(`expected ${field} = ${String(value)} to be rejected`);
}

describe("frame counts", () => {
  it("shows both ends of a non-looping animation: round(duration · fps) + 1 frames", () => {
    expect(animationFrameCount(3, 24, false)).toBe(73);
    expect(animationFrameCount(1, 11, false)).toBe(12);
    expect(animationFrameCount(0.5, 30, false)).toBe(16);
    expect(animationFrameCount(1.04, 10, false)).toBe(11); // 10.4 intervals round to 10
    expect(animationFrameCount(1.06, 10, false)).toBe(12); // 10.6 round to 11
  });

  it("does not repeat the first frame of a looping animation: round(duration · fps) frames", () => {
    expect(animationFrameCount(3, 24, true)).toBe(72);
    expect(animationFrameCount(1, 12, true)).toBe(12);
    expect(animationFrameCount(0.1, 30, true)).toBe(3); // 0.1 · 30 = 3.0000000000000004
  });

  it("accepts a fractional frame rate", () => {
    expect(animationFrameCount(10, 29.97, false)).toBe(301);
  });
});

describe("frame times", () => {
  it("puts frame i at exactly i / fps and the end frame exactly at the duration", () => {
    const timing = frameTiming({ duration: 3, fps: 24 });
    expect(timing.frameCount).toBe(73);
    const times = frameTimes(timing);
    for (let i = 0; i < 72; i++) expect(times[i]).toBe(i / 24);
    expect(times[72]).toBe(3);
  });

  it("ends on the duration itself when duration · fps is not whole", () => {
    const timing = frameTiming({ duration: 1.04, fps: 10 });
    expect(Array.from(frameTimes(timing))).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.04]);
    // 0.1 · 3 is 0.30000000000000004 in floating point, and 3 / 10 is 0.3: the end frame is at
    // the duration itself, so a sweep over time / duration reaches exactly 1.
    const duration = 0.1 * 3;
    const short = frameTiming({ duration, fps: 10 });
    expect(short.frameTime(3)).toBe(duration);
    expect(short.frameTime(3)).not.toBe(3 / 10);
  });

  it("stops a loop one interval before the end", () => {
    const timing = frameTiming({ duration: 1, fps: 4, loop: true });
    expect(Array.from(frameTimes(timing))).toEqual([0, 0.25, 0.5, 0.75]);
  });

  it("gives a range's frames the times of the whole animation", () => {
    const whole = frameTimes(frameTiming({ duration: 2, fps: 12 }));
    const range = frameTiming({ duration: 2, fps: 12, firstFrame: 20, lastFrame: 24 });
    expect(range).toMatchObject({ totalFrames: 25, firstFrame: 20, lastFrame: 24, frameCount: 5 });
    expect(Array.from(frameTimes(range))).toEqual(Array.from(whole.subarray(20)));
    expect(range.frameTime(4)).toBe(2);
    const one = frameTiming({ duration: 2, fps: 12, firstFrame: 7, lastFrame: 7 });
    expect(one.frameCount).toBe(1);
    expect(one.frameTime(0)).toBe(7 / 12);
  });

  it("is strictly increasing, starts at 0 and stays within [0, duration] (property)", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.05, max: 60, noNaN: true }),
        fc.double({ min: 1, max: 240, noNaN: true }),
        fc.boolean(),
        (duration, fps, loop) => {
          fc.pre(Math.round(duration * fps) >= 1 && Math.round(duration * fps) < MAX_FRAMES);
          const timing = frameTiming({ duration, fps, loop });
          const times = frameTimes(timing);
          expect(times.length).toBe(Math.round(duration * fps) + (loop ? 0 : 1));
          expect(times[0]).toBe(0);
          for (let i = 1; i < times.length; i++) expect(times[i]!).toBeGreaterThan(times[i - 1]!);
          if (loop) expect(times[times.length - 1]!).toBeLessThan(duration);
          else expect(times[times.length - 1]).toBe(duration);
        },
      ),
    );
  });

  it("is deterministic", () => {
    const a = frameTimes(frameTiming({ duration: 7.3, fps: 29.97, loop: true }));
    const b = frameTimes(frameTiming({ duration: 7.3, fps: 29.97, loop: true }));
    expect(Array.from(a)).toEqual(Array.from(b));
  });
});

describe("errors name the field and the value", () => {
  it("rejects bad rates, durations and ranges", () => {
    inputError(() => frameTiming({ duration: 1, fps: 0 }), "fps", 0);
    inputError(() => frameTiming({ duration: 1, fps: Number.NaN }), "fps", Number.NaN);
    inputError(() => frameTiming({ duration: 1, fps: 241 }), "fps", 241);
    inputError(() => frameTiming({ duration: -1, fps: 24 }), "duration", -1);
    inputError(() => frameTiming({ duration: Number.POSITIVE_INFINITY, fps: 24 }), "duration", Infinity);
    const tooShort = inputError(() => frameTiming({ duration: 0.01, fps: 24 }), "duration", 0.01);
    expect(tooShort.message).toContain("half a frame interval at 24 fps");
    const tooLong = inputError(() => frameTiming({ duration: 3600, fps: 240 }), "duration", 3600);
    expect(tooLong.message).toContain(`at most ${MAX_FRAMES} frames`);
    inputError(() => frameTiming({ duration: 1, fps: 10, firstFrame: -1 }), "firstFrame", -1);
    inputError(() => frameTiming({ duration: 1, fps: 10, firstFrame: 1.5 }), "firstFrame", 1.5);
    inputError(() => frameTiming({ duration: 1, fps: 10, firstFrame: 11 }), "firstFrame", 11);
    const backwards = inputError(
      () => frameTiming({ duration: 1, fps: 10, firstFrame: 5, lastFrame: 3 }),
      "lastFrame",
      3,
    );
    expect(backwards.message).toBe("lastFrame must be an integer in [5, 10]; got 3");
    // A loop of 1 s at 10 fps has frames 0..9 only.
    inputError(() => frameTiming({ duration: 1, fps: 10, loop: true, lastFrame: 10 }), "lastFrame", 10);
    const loop = "yes" as unknown as boolean;
    inputError(() => frameTiming({ duration: 1, fps: 10, loop }), "loop", "yes");
  });

  it("rejects a frame index outside the range", () => {
    const timing = frameTiming({ duration: 1, fps: 10 });
    inputError(() => timing.frameTime(11), "frame", 11);
    inputError(() => timing.frameTime(-1), "frame", -1);
    inputError(() => timing.frameTime(0.5), "frame", 0.5);
  });
});

describe("animation settings", () => {
  const settings = { width: 320, height: 240, ...ANIMATION_DEFAULTS };

  it("resolves the size and the timing", () => {
    const resolved = validateAnimationSettings(settings);
    expect(resolved.width).toBe(320);
    expect(resolved.height).toBe(240);
    expect(resolved.timing).toMatchObject({ fps: 24, duration: 3, loop: false, frameCount: 73 });
    const range = validateAnimationSettings({ ...settings, firstFrame: 10, lastFrame: 19 });
    expect(range.timing.frameCount).toBe(10);
  });

  it("rejects a bad size, naming the field", () => {
    inputError(() => validateAnimationSettings({ ...settings, width: 15 }), "width", 15);
    inputError(() => validateAnimationSettings({ ...settings, height: 8193 }), "height", 8193);
    const error = inputError(() => validateAnimationSettings({ ...settings, width: 320.5 }), "width", 320.5);
    expect(error.message).toBe("width must be an integer number of pixels in [16, 8192]; got 320.5");
    inputError(() => validateAnimationSettings({ ...settings, fps: -3 }), "fps", -3);
  });
});

describe("GIF timing", () => {
  it("rounds presentation times, not delays, so the clock never drifts", () => {
    const delays = gifFrameDelays(73, 24);
    expect(Array.from(delays.subarray(0, 9))).toEqual([4, 4, 5, 4, 4, 4, 4, 4, 5]);
    expect(delays.subarray(0, 24).reduce((sum, d) => sum + d, 0)).toBe(100);
    let elapsed = 0;
    for (let i = 0; i < delays.length; i++) {
      elapsed += delays[i]!;
      expect(Math.abs(elapsed - (100 * (i + 1)) / 24)).toBeLessThanOrEqual(0.5);
    }
    expect(Array.from(gifFrameDelays(3, 10))).toEqual([10, 10, 10]);
  });

  it("repeats a loop forever and plays other animations once", () => {
    expect(gifRepeat(true)).toBe(0);
    expect(gifRepeat(false)).toBe(-1);
  });

  it("warns above 50 fps", () => {
    expect(gifTimingWarning(50)).toBeNull();
    expect(gifTimingWarning(60)).toMatch(/at most 50 fps/);
  });
});

describe("progress estimates", () => {
  it("extrapolates the mean time per frame", () => {
    expect(estimateSecondsLeft(0, 10, 1)).toBeNull();
    expect(estimateSecondsLeft(2, 10, 1)).toBe(4);
    expect(estimateSecondsLeft(10, 10, 3)).toBe(0);
    expect(describeTimeLeft(null)).toBe("");
    expect(describeTimeLeft(0.2)).toBe("less than 1 s left");
    expect(describeTimeLeft(4.4)).toBe("about 4 s left");
    expect(describeTimeLeft(125)).toBe("about 2 min 5 s left");
    expect(describeTimeLeft(120)).toBe("about 2 min left");
  });
});

describe("PNG sequence file names", () => {
  it("pads to 4 digits, or to the last frame's digits, so they sort in order", () => {
    expect(frameFileName(0, 73)).toBe("frame-0000.png");
    expect(frameFileName(72, 73)).toBe("frame-0072.png");
    expect(frameFileName(7, 12_001)).toBe("frame-00007.png");
    expect(FRAME_FILE_PATTERN.test("frame-0072.png")).toBe(true);
    expect(FRAME_FILE_PATTERN.test("frame-1.png")).toBe(false);
    expect(FRAME_FILE_PATTERN.test("notes.txt")).toBe(false);
  });
});
