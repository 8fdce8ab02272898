import { describe, expect, it } from "vitest";
import {
  accelerateCruiseDecelerate,
  cardinalSpline,
  constantSpeed,
  cruiseSpeed,
  Motion,
  sineEase,
  speedSeries,
} from "../src/index.js";

const ROAD = cardinalSpline([
  [0, 0],
  [60, 40],
  [90, 120],
  [170, 140],
  [230, 80],
]);

const near = (actual: number, expected: number, scale: number) =>
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(1e-12 * scale);

describe("speedSeries: s(t), v(t), a(t) of a motion", () => {
  it("samples the sine ease at t = 0, T/4, T/2, 3T/4, T (values by hand)", () => {
    const T = 2;
    const motion = new Motion(ROAD, { duration: T, profile: sineEase() });
    const L = motion.arc.totalLength;
    const series = speedSeries(motion, 5);
    expect(series.duration).toBe(T);
    expect(Array.from(series.times)).toEqual([0, 0.5, 1, 1.5, 2]);
    // s = L (1 − cos πx) / 2, v = (L / T)(π / 2) sin πx, a = (L / T²)(π² / 2) cos πx at x = t / T.
    const r = Math.SQRT1_2;
    const s = [0, (L * (1 - r)) / 2, L / 2, (L * (1 + r)) / 2, L];
    const v = [0, r, 1, r, 0].map((k) => (L / T) * (Math.PI / 2) * k);
    const a = [1, r, 0, -r, -1].map((k) => (L / (T * T)) * ((Math.PI * Math.PI) / 2) * k);
    for (let i = 0; i < 5; i++) {
      near(series.distance[i]!, s[i]!, L);
      near(series.speed[i]!, v[i]!, L);
      near(series.acceleration[i]!, a[i]!, L);
    }
    // The ends are exact: s(0) = 0 and s(T) = L.
    expect(series.distance[0]).toBe(0);
    expect(series.distance[4]).toBe(L);
  });

  it("cruises at v0 · D / T between the ease phases, with zero acceleration", () => {
    const motion = new Motion(ROAD, { duration: 4, profile: accelerateCruiseDecelerate(0.2, 0.7) });
    const L = motion.arc.totalLength;
    const series = speedSeries(motion, 41);
    expect(series.times[40]).toBe(4);
    // t = 2 s is x = 1/2, inside the cruise [0.2, 0.7].
    expect(series.times[20]).toBe(2);
    near(series.speed[20]!, (cruiseSpeed(0.2, 0.7) * L) / 4, L);
    expect(series.acceleration[20]).toBe(0);
    // Accelerating from rest: a = v0 D / (t1 T²).
    near(series.acceleration[1]!, (cruiseSpeed(0.2, 0.7) * L) / (0.2 * 16), L);
  });

  it("runs backwards from `fromLength` to `toLength` with a negative speed", () => {
    const motion = new Motion(ROAD, { duration: 5, profile: constantSpeed(), fromLength: 200, toLength: 50 });
    const series = speedSeries(motion, 6);
    [200, 170, 140, 110, 80, 50].forEach((s, i) => {
      near(series.distance[i]!, s, 200);
      expect(series.speed[i]).toBe(-30);
      expect(Math.abs(series.acceleration[i]!)).toBe(0); // −D · 0 / T² is −0
    });
  });

  it("is what the object does: the s, speed and acceleration of Motion.sampleAt at each time", () => {
    const motion = new Motion(ROAD, { duration: 3, profile: accelerateCruiseDecelerate(0.3, 0.6) });
    const series = speedSeries(motion, 31);
    for (let i = 0; i < 31; i++) {
      const sample = motion.sampleAt(series.times[i]!);
      expect(series.distance[i]).toBe(sample.s);
      expect(series.speed[i]).toBe(sample.speed);
      expect(series.acceleration[i]).toBe(sample.acceleration);
    }
  });

  it("rejects fewer than 2 samples or a fractional count, naming `samples`", () => {
    const motion = new Motion(ROAD, { duration: 1, profile: constantSpeed() });
    expect(() => speedSeries(motion, 1)).toThrow(/^samples must be an integer in \[2, 100000\]; got 1$/);
    expect(() => speedSeries(motion, 2.5)).toThrow(/got 2\.5/);
  });
});
