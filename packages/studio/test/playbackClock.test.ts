import { describe, expect, it } from "vitest";
import { type FrameScheduler, PlaybackClock } from "../src/state/playbackClock.js";

/** A scheduler driven by the test: `frame(ms)` runs the pending callback at that time. */
function fakeFrames() {
  let pending: ((now: number) => void) | null = null;
  const scheduler: FrameScheduler = {
    request(callback) {
      pending = callback;
      return 1;
    },
    cancel() {
      pending = null;
    },
  };
  return {
    scheduler,
    frame(now: number) {
      const run = pending;
      pending = null;
      run?.(now);
    },
    get pending() {
      return pending !== null;
    },
  };
}

describe("playback clock", () => {
  it("advances by wall-clock time between frames and stops at the end", () => {
    const frames = fakeFrames();
    const clock = new PlaybackClock(frames.scheduler);
    clock.setDuration(2);
    clock.play();
    frames.frame(1000); // the first frame only starts the clock
    expect(clock.time).toBe(0);
    frames.frame(1500);
    expect(clock.time).toBeCloseTo(0.5, 12);
    frames.frame(1516.6);
    expect(clock.time).toBeCloseTo(0.5166, 12);
    frames.frame(4000);
    expect(clock.time).toBe(2);
    expect(clock.playing).toBe(false);
    expect(frames.pending).toBe(false);
    // Play at the end starts again from 0.
    clock.play();
    expect(clock.time).toBe(0);
  });

  it("wraps when looping, and pause keeps the time", () => {
    const frames = fakeFrames();
    const clock = new PlaybackClock(frames.scheduler);
    clock.setDuration(1);
    clock.loop = true;
    clock.play();
    frames.frame(0);
    frames.frame(1250);
    expect(clock.time).toBeCloseTo(0.25, 12);
    expect(clock.playing).toBe(true);
    clock.pause();
    expect(clock.playing).toBe(false);
    frames.frame(5000);
    expect(clock.time).toBeCloseTo(0.25, 12);
  });

  it("seeks within [0, duration]; a shorter duration clamps the time; changes are announced", () => {
    const clock = new PlaybackClock(fakeFrames().scheduler);
    let changes = 0;
    clock.changed.on(() => changes++);
    clock.setDuration(6);
    clock.seek(7);
    expect(clock.time).toBe(6);
    clock.seek(-1);
    expect(clock.time).toBe(0);
    clock.seek(4);
    clock.setDuration(3);
    expect(clock.time).toBe(3);
    clock.seek(Number.NaN);
    expect(clock.time).toBe(0);
    expect(changes).toBe(6);
  });
});
