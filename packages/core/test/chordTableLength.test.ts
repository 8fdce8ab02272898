import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { ArcLengthParameterization, cardinalSpline, chordTableLength, PiecewiseCubic } from "../src/index.js";
import { pointsArbitrary } from "./helpers.js";

/** A single-segment 2D PiecewiseCubic from per-axis power-form coefficients [a, b, c, d]. */
function cubic(x: [number, number, number, number], y: [number, number, number, number]): PiecewiseCubic {
  const ends = new Float64Array([x[0] + x[1] + x[2] + x[3], y[0] + y[1] + y[2] + y[3]]);
  return new PiecewiseCubic(2, 1, false, new Float64Array([...x, ...y]), ends);
}

describe("chordTableLength", () => {
  it("is the exact length of a straight segment for any number of chords", () => {
    // P(u) = (3u, 4u): length 5.
    const line = cubic([0, 0, 3, 0], [0, 0, 4, 0]);
    for (const n of [1, 2, 7, 64]) expect(Math.abs(chordTableLength(line, n) - 5)).toBeLessThanOrEqual(1e-12);
  });

  it("sums the chords of the parabola P(u) = (u, u²) computed by hand", () => {
    const parabola = cubic([0, 0, 1, 0], [0, 1, 0, 0]);
    // One chord: (0, 0) → (1, 1).
    expect(Math.abs(chordTableLength(parabola, 1) - Math.SQRT2)).toBeLessThanOrEqual(1e-12);
    // Two chords: (0, 0) → (1/2, 1/4) → (1, 1): √(1/4 + 1/16) + √(1/4 + 9/16).
    const two = Math.sqrt(0.3125) + Math.sqrt(0.8125);
    expect(Math.abs(chordTableLength(parabola, 2) - two)).toBeLessThanOrEqual(1e-12);
    // The exact length ∫₀¹ √(1 + 4u²) du = √5/2 + asinh(2)/4 bounds every table from above.
    const exact = Math.sqrt(5) / 2 + Math.asinh(2) / 4;
    expect(chordTableLength(parabola, 64)).toBeLessThan(exact);
    expect(exact - chordTableLength(parabola, 64)).toBeLessThan(exact - two);
  });

  it("includes the closing chord of a closed curve (a 2 × 2 square of straight segments)", () => {
    // Tension 0 (the course's tau): zero tangents, so every segment runs straight from corner to corner.
    const square = cardinalSpline(
      [
        [0, 0],
        [2, 0],
        [2, 2],
        [0, 2],
      ],
      { tension: 0, closed: true },
    );
    for (const n of [1, 5, 16]) expect(Math.abs(chordTableLength(square, n) - 8)).toBeLessThanOrEqual(1e-12);
  });

  it("a curve that stays on one point has length 0", () => {
    const point = cardinalSpline([
      [3, 4],
      [3, 4],
    ]);
    expect(chordTableLength(point, 16)).toBe(0);
  });

  it("never exceeds the adaptive Gauss–Legendre length and grows when every chord is split (property)", () => {
    fc.assert(
      fc.property(
        fc.oneof(pointsArbitrary(2), pointsArbitrary(3)),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        fc.integer({ min: 1, max: 32 }),
        (points, tension, closed, n) => {
          if (closed && points.length < 3) return;
          const curve = cardinalSpline(points, { tension, closed });
          const L = new ArcLengthParameterization(curve).totalLength;
          const coarse = chordTableLength(curve, n);
          const fine = chordTableLength(curve, 2 * n);
          const slack = 1e-9 * Math.max(1, L);
          expect(coarse).toBeLessThanOrEqual(fine + slack);
          expect(fine).toBeLessThanOrEqual(L + slack);
        },
      ),
      { numRuns: 80 },
    );
  });

  it("rejects a chord count that is not a positive integer, naming it", () => {
    const line = cubic([0, 0, 3, 0], [0, 0, 4, 0]);
    expect(() => chordTableLength(line, 0)).toThrow(
      /^stepsPerSegment must be an integer in \[1, 10000\]; got 0/,
    );
    expect(() => chordTableLength(line, 2.5)).toThrow(/got 2\.5/);
  });
});
