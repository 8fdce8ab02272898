import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { morphFrameTimes } from "../src/build/morphBuild.js";
import { parseScene } from "../src/scene/parseScene.js";
import type { MorphScene } from "../src/scene/schema.js";

const square = [
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
];

function morphScene(times: number[], steps?: number): MorphScene {
  return parseScene({
    version: 2,
    kind: "morph",
    keyframes: times.map((time) => ({ time, shape: { points: square } })),
    morph: steps === undefined ? {} : { steps },
  }) as MorphScene;
}

describe("morphFrameTimes: the course's M (t = j / M between two keyframes)", () => {
  it("M = 4 between t = 0 and 1: the keyframes and t = 1/4, 2/4, 3/4 (the guide's j = 1 … M - 1)", () => {
    expect(morphFrameTimes(morphScene([0, 1], 4))).toEqual([
      { time: 0, keyframe: 0 },
      { time: 0.25, keyframe: null },
      { time: 0.5, keyframe: null },
      { time: 0.75, keyframe: null },
      { time: 1, keyframe: 1 },
    ]);
  });

  it("M = 1 draws the keyframes only; the default M is 9 (8 in-betweens at j / 9)", () => {
    expect(morphFrameTimes(morphScene([0, 2], 1))).toEqual([
      { time: 0, keyframe: 0 },
      { time: 2, keyframe: 1 },
    ]);
    const byDefault = morphScene([0, 1]);
    expect(byDefault.morph.steps).toBe(9);
    const inbetweens = morphFrameTimes(byDefault).filter((frame) => frame.keyframe === null);
    expect(inbetweens.length).toBe(8);
    inbetweens.forEach(({ time }, i) => {
      expect(Math.abs(time - (i + 1) / 9)).toBeLessThanOrEqual(1e-12);
    });
  });

  it("three keyframes at 0, 1, 3 with M = 3: t = 1/3, 2/3 then 1 + 2/3, 1 + 4/3, to 1e-12", () => {
    const frames = morphFrameTimes(morphScene([0, 1, 3], 3));
    const expected = [0, 1 / 3, 2 / 3, 1, 1 + 2 / 3, 1 + 4 / 3, 3];
    expect(frames.map((f) => f.keyframe)).toEqual([0, null, null, 1, null, null, 2]);
    frames.forEach(({ time }, i) => {
      expect(Math.abs(time - expected[i]!)).toBeLessThanOrEqual(1e-12);
    });
  });

  it("property: M - 1 in-betweens per pair, each at t_k + (t_{k+1} - t_k) j / M, strictly between", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 201 }),
        fc.array(fc.double({ min: 0.01, max: 50, noNaN: true }), { minLength: 1, maxLength: 3 }),
        (m, gaps) => {
          const times = [0];
          for (const gap of gaps) times.push(times[times.length - 1]! + gap);
          const frames = morphFrameTimes(morphScene(times, m));
          expect(frames.length).toBe(times.length + gaps.length * (m - 1));
          let index = 0;
          for (let k = 0; k < times.length; k++) {
            expect(frames[index]).toEqual({ time: times[k], keyframe: k });
            index++;
            if (k + 1 === times.length) break;
            for (let j = 1; j < m; j++, index++) {
              const { time, keyframe } = frames[index]!;
              const exact = times[k]! + ((times[k + 1]! - times[k]!) * j) / m;
              expect(keyframe).toBeNull();
              expect(Math.abs(time - exact)).toBeLessThanOrEqual(1e-12 * (1 + exact));
              expect(time > times[k]! && time < times[k + 1]!).toBe(true);
            }
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it("refuses M = 0 and M above 201, naming morph.steps", () => {
    expect(() => morphScene([0, 1], 0)).toThrow(/morph\.steps/);
    expect(() => morphScene([0, 1], 202)).toThrow(/morph\.steps/);
  });
});
