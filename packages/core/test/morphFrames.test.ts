import { describe, expect, it } from "vitest";
import { AnimlabInputError, Morph, type MorphMethodName } from "../src/index.js";

type Points = [number, number][];

const blob = (n: number, lobes: number, phase: number, radius: number): Points =>
  Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * i) / n;
    const r = radius * (1 + 0.25 * Math.cos(lobes * a + phase));
    return [r * Math.cos(a), r * Math.sin(a)];
  });

const keys = [blob(30, 3, 0, 100), blob(30, 5, 0.7, 80), blob(30, 2, 1.1, 120)];
const build = (method: MorphMethodName) =>
  new Morph(
    keys.map((points, k) => ({ time: k, points })),
    { closed: true, method },
  );

describe("Morph.frameAt into a caller's array", () => {
  it("writes exactly the frame it would allocate, for every method but feature-spline", () => {
    for (const method of ["linear", "vector", "intrinsic"] as const) {
      const morph = build(method);
      const out = new Float64Array(2 * morph.pointCount);
      for (const t of [0, 0.3, 1, 1.6, 2]) {
        const frame = morph.frameAt(t, out);
        expect(frame.points).toBe(out);
        expect(Array.from(out)).toEqual(Array.from(morph.frameAt(t).points));
        expect(frame.chainGap).toBe(morph.frameAt(t).chainGap);
      }
    }
  });

  it("refuses an array of the wrong size, and any array for feature-spline", () => {
    expect(() => build("linear").frameAt(0.5, new Float64Array(10))).toThrow(AnimlabInputError);
    expect(() => build("linear").frameAt(0.5, new Float64Array(10))).toThrow(
      /out must be a Float64Array of 60 numbers/,
    );
    expect(() => build("feature-spline").frameAt(0.5, new Float64Array(60))).toThrow(/feature-spline/);
  });

  it("intrinsic: the closure weights cached per pair of keys follow the bracket (frames in any order agree with a fresh build)", () => {
    const morph = build("intrinsic");
    for (const t of [0.5, 1.5, 0.25, 1.75, 0.5]) {
      const fresh = build("intrinsic").frameAt(t);
      const frame = morph.frameAt(t);
      expect(Array.from(frame.points)).toEqual(Array.from(fresh.points));
      expect(morph.qualityAt(t).closureGap).toBeLessThan(1e-12);
    }
  });
});
