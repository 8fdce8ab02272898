import { Emitter } from "../state/emitter.js";

/** Animation-frame scheduling (requestAnimationFrame in the browser; a fake one in tests). */
export interface FrameScheduler {
  request(callback: (now: number) => void): number;
  cancel(handle: number): void;
}

const browserScheduler: FrameScheduler = {
  request: (callback) => requestAnimationFrame(callback),
  cancel: (handle) => cancelAnimationFrame(handle),
};

/**
 * The Motion lab's clock: the current time in [0, duration], and real-time playback on
 * animation frames (the time advances by the wall-clock time between frames, so a 6 s motion
 * plays in 6 s whatever the display's refresh rate). At the end it stops there, or wraps to
 * the start when looping. Not part of the scene, not undoable.
 */
export class PlaybackClock {
  readonly changed = new Emitter<void>();
  private currentTime = 0;
  private length = 1;
  private handle: number | null = null;
  private lastNow: number | null = null;
  private looping = false;

  constructor(private readonly scheduler: FrameScheduler = browserScheduler) {}

  get time(): number {
    return this.currentTime;
  }

  get duration(): number {
    return this.length;
  }

  get playing(): boolean {
    return this.handle !== null;
  }

  get loop(): boolean {
    return this.looping;
  }

  set loop(loop: boolean) {
    if (loop === this.looping) return;
    this.looping = loop;
    this.changed.emit();
  }

  /** A new duration (the scene's changed); the time stays, clamped to it. */
  setDuration(duration: number): void {
    if (!(duration > 0) || duration === this.length) return;
    this.length = duration;
    if (this.currentTime > duration) this.currentTime = duration;
    this.changed.emit();
  }

  /** Jumps to `time` (clamped to [0, duration]); playback, if on, continues from there. */
  seek(time: number): void {
    const t = Number.isFinite(time) ? Math.min(this.length, Math.max(0, time)) : 0;
    this.lastNow = null;
    if (t === this.currentTime) return;
    this.currentTime = t;
    this.changed.emit();
  }

  /** Starts playback; at the end of a motion that has ended it starts again from 0. */
  play(): void {
    if (this.playing) return;
    if (this.currentTime >= this.length) this.currentTime = 0;
    this.lastNow = null;
    this.handle = this.scheduler.request((now) => this.tick(now));
    this.changed.emit();
  }

  pause(): void {
    if (this.handle === null) return;
    this.scheduler.cancel(this.handle);
    this.handle = null;
    this.lastNow = null;
    this.changed.emit();
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  private tick(now: number): void {
    this.handle = null;
    const elapsed = this.lastNow === null ? 0 : Math.max(0, (now - this.lastNow) / 1000);
    this.lastNow = now;
    let t = this.currentTime + elapsed;
    let keepPlaying = true;
    if (t >= this.length) {
      if (this.looping) {
        t %= this.length;
      } else {
        t = this.length;
        keepPlaying = false;
      }
    }
    this.currentTime = t;
    if (keepPlaying) this.handle = this.scheduler.request((next) => this.tick(next));
    else this.lastNow = null;
    this.changed.emit();
  }
}

/**
 * The keyboard's view of a clock (labs/lab.ts LabPlayback): Space toggles, ←/→ step one frame
 * of `fps()` (a time rounded to the nearest frame first, so steps land on frames), Home/End
 * jump to the ends. Stepping and jumping pause playback.
 */
export function clockPlayback(clock: PlaybackClock, fps: () => number) {
  return {
    toggle: () => clock.toggle(),
    step(frames: number) {
      clock.pause();
      const rate = fps();
      const frame = Math.round(clock.time * rate) + frames;
      clock.seek(frame / rate);
    },
    seek(edge: "start" | "end") {
      clock.pause();
      clock.seek(edge === "start" ? 0 : clock.duration);
    },
  };
}
