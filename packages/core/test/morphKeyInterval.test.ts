import { describe, expect, it } from "vitest";
import { Morph } from "../src/index.js";

const square = (size: number) => [
  [0, 0],
  [size, 0],
  [size, size],
  [0, size],
];

describe("Morph.keyIntervalAt", () => {
  // Keyframes at t = 0, 1 and 3.
  const morph = new Morph(
    [
      { time: 0, points: square(1) },
      { time: 1, points: square(2) },
      { time: 3, points: square(4) },
    ],
    { closed: true, method: "vector" },
  );

  it("finds the keyframe pair holding a time and the local x = (t − t_k) / (t_(k+1) − t_k)", () => {
    expect(morph.keyIntervalAt(0.25)).toEqual({ key: 0, x: 0.25 });
    expect(morph.keyIntervalAt(1)).toEqual({ key: 1, x: 0 });
    expect(morph.keyIntervalAt(2.5)).toEqual({ key: 1, x: 0.75 });
  });

  it("clamps to the first and last pair, NaN included", () => {
    expect(morph.keyIntervalAt(0)).toEqual({ key: 0, x: 0 });
    expect(morph.keyIntervalAt(-5)).toEqual({ key: 0, x: 0 });
    expect(morph.keyIntervalAt(Number.NaN)).toEqual({ key: 0, x: 0 });
    expect(morph.keyIntervalAt(3)).toEqual({ key: 1, x: 1 });
    expect(morph.keyIntervalAt(40)).toEqual({ key: 1, x: 1 });
  });
});
