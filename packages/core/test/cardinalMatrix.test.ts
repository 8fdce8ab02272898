import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  cardinalMatrix,
  cardinalTensionFromTau,
  tauFromCardinalTension,
} from "../src/index.js";
import { expectClose } from "./helpers.js";

/** 4x4 row-major product. */
function multiply(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const out = new Array<number>(16).fill(0);
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) for (let k = 0; k < 4; k++) out[r * 4 + c]! += a[r * 4 + k]! * b[k * 4 + c]!;
  return out;
}

const HERMITE = [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0];

describe("cardinalMatrix", () => {
  it("matches the course's m[0..15] at tau = 0.3", () => {
    const a1 = 0.3;
    const course = [-a1, 2 - a1, a1 - 2, a1, 2 * a1, a1 - 3, 3 - 2 * a1, -a1, -a1, 0, a1, 0, 0, 1, 0, 0];
    expect(Array.from(cardinalMatrix(0.3))).toEqual(course);
  });

  it("is the Catmull-Rom matrix at tau = 0.5", () => {
    const catmullRom = [-1, 3, -3, 1, 2, -5, 4, -1, -1, 0, 1, 0, 0, 2, 0, 0].map((v) => v / 2);
    expect(Array.from(cardinalMatrix(0.5))).toEqual(catmullRom);
  });

  it("is the Hermite matrix times the geometry map, and the course's factored form", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (tau) => {
        // [P(i) P(i+1) tau(P(i+1)-P(i-1)) tau(P(i+2)-P(i))] = T [P(i-1) P(i) P(i+1) P(i+2)]
        const geometry = [0, 1, 0, 0, 0, 0, 1, 0, -tau, 0, tau, 0, 0, -tau, 0, tau];
        expectClose(cardinalMatrix(tau), multiply(HERMITE, geometry), 1e-15);
        if (tau > 1e-3) {
          // The course's third line: tau * [[-1, 2/tau - 1, -2/tau + 1, 1], [2, -3/tau + 1, 3/tau - 2, -1], ...]
          const factored = [
            -1,
            2 / tau - 1,
            -2 / tau + 1,
            1,
            2,
            -3 / tau + 1,
            3 / tau - 2,
            -1,
            -1,
            0,
            1,
            0,
            0,
            1 / tau,
            0,
            0,
          ];
          expectClose(
            cardinalMatrix(tau),
            factored.map((v) => tau * v),
            1e-12,
          );
        }
      }),
      { numRuns: 500 },
    );
  });

  it("has rows summing to (0, 0, 0, 1), so constant control points give a constant curve", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (tau) => {
        const m = cardinalMatrix(tau);
        const sums = [0, 1, 2, 3].map((r) => m[r * 4]! + m[r * 4 + 1]! + m[r * 4 + 2]! + m[r * 4 + 3]!);
        expectClose(sums, [0, 0, 0, 1], 1e-15);
      }),
    );
  });

  it("writes into a supplied array", () => {
    const out = new Float64Array(16);
    expect(cardinalMatrix(0.25, out)).toBe(out);
    expect(out[0]).toBe(-0.25);
  });

  it.each([7, -0.1, 1.0000001, Number.NaN, Number.POSITIVE_INFINITY])(
    "rejects tau = %s naming the field",
    (tau) => {
      expect(() => cardinalMatrix(tau)).toThrow(AnimlabInputError);
      expect(() => cardinalMatrix(tau)).toThrow(/^tension must be a finite number in \[0, 1\]; got /);
      try {
        cardinalMatrix(tau);
      } catch (error) {
        expect((error as AnimlabInputError).field).toBe("tension");
        expect(Object.is((error as AnimlabInputError).value, tau)).toBe(true);
      }
    },
  );

  it("converts between tau and the tension c of d3 / Kochanek-Bartels: tau = (1 - c) / 2", () => {
    expect(tauFromCardinalTension(0)).toBe(0.5);
    expect(tauFromCardinalTension(1)).toBe(0);
    expect(tauFromCardinalTension(-1)).toBe(1);
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (tau) => {
        expect(Math.abs(tauFromCardinalTension(cardinalTensionFromTau(tau)) - tau)).toBeLessThanOrEqual(
          1e-16,
        );
      }),
    );
    expect(() => tauFromCardinalTension(2)).toThrow(/c must be/);
  });
});
