import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { Morph, type MorphMethodName } from "../src/index.js";

type Points = [number, number][];

// A: edges (1, 0), (−1, 1), (0, −1): r = 1, √2, 1; θ = 0, 3π/4, −π/2.
const TRIANGLE_A: Points = [
  [0, 0],
  [1, 0],
  [0, 1],
];
// B: edges (1, 0), (0, 1), (−1, −1): r = 1, 1, √2; θ = 0, π/2, −3π/4.
const TRIANGLE_B: Points = [
  [0, 0],
  [1, 0],
  [1, 1],
];
// A: the 2 × 2 square, edges r = 2, 2, 2, 2; θ = 0, π/2, π, −π/2.
const SQUARE_A: Points = [
  [0, 0],
  [2, 0],
  [2, 2],
  [0, 2],
];
// B: (0, 4) instead of (0, 2): edges (2, 0), (0, 2), (−2, 2), (0, −4); r = 2, 2, 2√2, 4; θ = 0, π/2, 3π/4, −π/2.
const SQUARE_B: Points = [
  [0, 0],
  [2, 0],
  [2, 2],
  [0, 4],
];

const morphOf = (a: Points, b: Points, method: MorphMethodName, closed = true, anchor?: "centroid") =>
  new Morph(
    [
      { time: 0, points: a },
      { time: 1, points: b },
    ],
    { closed, method, anchor },
  );

const expectNear = (actual: number, expected: number) =>
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(expected)));

/** The end point's offset from P_0 equals the gap vector, and the reported gap is its norm. */
function expectGapVector(morph: Morph, time: number, gx: number, gy: number): void {
  const { points, chainEnd, chainGap } = morph.frameAt(time);
  expectNear(chainEnd[0] - points[0]!, gx);
  expectNear(chainEnd[1] - points[1]!, gy);
  expectNear(chainGap, Math.hypot(gx, gy));
}

describe("the vector method's chain end P_n (Morph.frameAt().chainEnd)", () => {
  // Hand computation: the edges of A and B in polar form, (r, θ) interpolated at t = 1/2; every
  // edge turns by less than π/4, so the mean-rotation rule keeps the angles as atan2 gives them.
  it("a triangle: P_n − P_0 = Σ r_i (cos θ_i, sin θ_i) = (1 + (1 + √2) cos 5π/8, 0)", () => {
    // t = 1/2: r = 1, (1 + √2)/2, (1 + √2)/2; θ = 0, 5π/8, −5π/8: the y parts cancel.
    const triangle = morphOf(TRIANGLE_A, TRIANGLE_B, "vector");
    const gx = 1 + (1 + Math.SQRT2) * Math.cos((5 * Math.PI) / 8);
    expect(gx).toBeGreaterThan(0.07);
    expectGapVector(triangle, 0.5, gx, 0);
    // The anchor is P_0 = (0, 0) at both keys, so the end point is the gap vector itself.
    const { chainEnd } = triangle.frameAt(0.5);
    expectNear(chainEnd[0], gx);
    expectNear(chainEnd[1], 0);
  });

  it("a square whose top-left corner rises: P_n − P_0 = (2 − (1 + √2) cos π/8, (1 + √2) sin π/8 − 1)", () => {
    // t = 1/2: r = 2, 2, 1 + √2, 3; θ = 0, π/2, 7π/8, −π/2.
    const gx = 2 - (1 + Math.SQRT2) * Math.cos(Math.PI / 8);
    const gy = (1 + Math.SQRT2) * Math.sin(Math.PI / 8) - 1;
    expectGapVector(morphOf(SQUARE_A, SQUARE_B, "vector"), 0.5, gx, gy);
    // Pinned at the centroid instead, the whole chain moves but the gap vector does not.
    expectGapVector(morphOf(SQUARE_A, SQUARE_B, "vector", true, "centroid"), 0.5, gx, gy);
  });

  it("closes exactly at the keyframes, and for the linear method", () => {
    for (const t of [0, 1]) {
      const frame = morphOf(TRIANGLE_A, TRIANGLE_B, "vector").frameAt(t);
      expect(frame.chainEnd).toEqual([frame.points[0], frame.points[1]]);
      expect(frame.chainGap).toBe(0);
    }
    const linear = morphOf(TRIANGLE_A, TRIANGLE_B, "linear").frameAt(0.5);
    expect(linear.chainEnd).toEqual([0, 0]);
    expect(linear.chainGap).toBe(0);
  });

  it("the intrinsic method's corrected chain ends on P_0 (to rounding)", () => {
    const frame = morphOf(SQUARE_A, SQUARE_B, "intrinsic").frameAt(0.5);
    expect(
      Math.hypot(frame.chainEnd[0] - frame.points[0]!, frame.chainEnd[1] - frame.points[1]!),
    ).toBeLessThan(1e-12);
    expect(frame.chainGap).toBeLessThan(1e-12);
  });

  it("an open outline's chain ends on its last point (no gap)", () => {
    const open = morphOf(
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      [
        [0, 0],
        [0, 1],
        [-1, 1],
      ],
      "vector",
      false,
    );
    for (const t of [0, 0.3, 1]) {
      const { points, chainEnd, chainGap } = open.frameAt(t);
      expect(chainEnd).toEqual([points[4], points[5]]);
      expect(chainGap).toBe(0);
    }
  });

  it("|chainEnd − P_0| is the reported gap for random closed outlines, all methods (property)", () => {
    const polygon = fc.array(
      fc.tuple(
        fc.double({ min: -100, max: 100, noNaN: true }),
        fc.double({ min: -100, max: 100, noNaN: true }),
      ),
      { minLength: 5, maxLength: 5 },
    );
    fc.assert(
      fc.property(
        polygon,
        polygon,
        fc.constantFrom<MorphMethodName>("vector", "intrinsic", "linear"),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, method, t) => {
          const { points, chainEnd, chainGap } = morphOf(a, b, method).frameAt(t);
          const span = Math.max(1, ...Array.from(points, Math.abs));
          const distance = Math.hypot(chainEnd[0] - points[0]!, chainEnd[1] - points[1]!);
          expect(Math.abs(distance - chainGap)).toBeLessThanOrEqual(1e-12 * span);
        },
      ),
      { numRuns: 200 },
    );
  });
});
