import {
  buildSceneMotion,
  cruiseSpeed,
  type MotionScene,
  parseSceneOfKind,
  speedSeries,
} from "@animlab/core";
import { describe, expect, it } from "vitest";
import { lengthRows, motionReadout, naiveRows } from "../src/motion/motionReadout.js";

const scene: MotionScene = parseSceneOfKind(
  {
    version: 1,
    kind: "motion",
    path: {
      points: [
        [0, 0],
        [30, 60],
        [45, 70],
        [200, 90],
        [380, 20],
      ],
    },
    motion: {
      duration: 4,
      profile: { type: "accelerate-cruise-decelerate", accelerateUntil: 0.2, decelerateFrom: 0.7 },
    },
  },
  "motion",
);
const built = buildSceneMotion(scene);

describe("speed series", () => {
  it("samples s, v, a in real units and agrees with core's motion", () => {
    const series = speedSeries(built.motion, 41);
    const L = built.arc.totalLength;
    expect(series.times[40]).toBe(4);
    expect(series.distance[0]).toBe(0);
    expect(series.distance[40]).toBeCloseTo(L, 9);
    // Cruising at v0 = 2 / (t2 - t1 + 1) of L per duration, exactly as the object moves.
    const mid = 20;
    expect(series.speed[mid]).toBeCloseTo((cruiseSpeed(0.2, 0.7) * L) / 4, 9);
    const sample = built.motion.sampleAt(series.times[mid]!);
    expect(series.speed[mid]).toBeCloseTo(sample.speed, 9);
    expect(series.acceleration[mid]).toBe(0);
    expect(series.distance[mid]).toBeCloseTo(sample.s, 6);
  });
});

describe("motion readout", () => {
  it("reads core's sample at the time, with the inversion's round trip and the naive u", () => {
    const sample = built.motion.sampleAt(1.5);
    const rows = Object.fromEntries(motionReadout(scene, built, sample).map((row) => [row.id, row]));
    expect(rows.time?.value).toBe(1.5);
    expect(rows.s?.value).toBe(sample.s);
    expect(rows.segment?.text).toBe(`${sample.segment} (P${sample.segment} → P${sample.segment + 1})`);
    expect(Math.abs(rows["arc-length-at"]!.value - sample.s)).toBeLessThan(1e-3);
    expect(rows.heading?.value).toBeCloseTo((sample.heading! * 180) / Math.PI, 12);
    expect(rows.bank).toBeUndefined();
    expect(lengthRows(built)[0]?.value).toBe(built.arc.totalLength);
    // Naive sampling at x = 3/8 of the time: global parameter 1.5 of 4 segments.
    const naive = naiveRows(built, 1.5 / 4);
    expect(naive[0]?.value).toBeCloseTo(1.5, 12);
    expect(naive[1]?.value).toBeCloseTo(built.arc.arcLengthAt(1, 0.5), 12);
  });
});
