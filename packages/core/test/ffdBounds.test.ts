import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { emptyBounds, FreeFormDeformation, growBounds, type Lattice } from "../src/index.js";

// Bounds of positions grown range by range (positionBounds.ts), and grown by core in the same
// pass as an evaluation (deform, see ffdSimdKernel.test.ts) or a drag update.

const value = fc.double({ min: -1e6, max: 1e6, noNaN: true });

describe("growBounds", () => {
  it("of nothing stays empty; of one point is that point", () => {
    expect(Array.from(growBounds([], 0, 0, emptyBounds()))).toEqual([
      Infinity,
      Infinity,
      Infinity,
      -Infinity,
      -Infinity,
      -Infinity,
    ]);
    expect(Array.from(growBounds([1, -2, 3], 0, 1, emptyBounds()))).toEqual([1, -2, 3, 1, -2, 3]);
  });

  it("of two ranges grown into one array are the bounds of their union (property)", () => {
    // The counterexample a CI run found (a -0 beside 0s), then random cases.
    const cases = fc.array(value, { minLength: 3, maxLength: 300 });
    fc.assert(
      fc.property(cases, fc.nat(), (values, cut) => {
        const positions = values.slice(0, values.length - (values.length % 3));
        const count = positions.length / 3;
        const split = cut % (count + 1);
        const parts = growBounds(positions, split, count, growBounds(positions, 0, split, emptyBounds()));
        const whole = growBounds(positions, 0, count, emptyBounds());
        // Bounds compare as numbers: -0 and 0 are the same bound (Math.max(-0, 0) is 0, while
        // growing from -0 keeps -0 since 0 > -0 is false), so the sign of a zero is not compared.
        const sameNumbers = (x: ArrayLike<number>, y: ArrayLike<number>) =>
          x.length === y.length && Array.from(x).every((v, i) => v === y[i]);
        expect(sameNumbers(parts, whole), `${Array.from(parts)} vs ${Array.from(whole)}`).toBe(true);
        for (let a = 0; a < 3; a++) {
          const axis = positions.filter((_, i) => i % 3 === a);
          expect(whole[a] === Math.min(...axis), `min of axis ${a}`).toBe(true);
          expect(whole[3 + a] === Math.max(...axis), `max of axis ${a}`).toBe(true);
        }
      }),
      { examples: [[[-0, 0, 0, 0, 0, 0], 0]] },
    );
  });
});

describe("applyControlPointMove with bounds", () => {
  const lattice: Lattice = {
    origin: [0, 0, 0],
    s: [2, 0, 0],
    t: [0, 1, 0],
    u: [0, 0.5, 1],
    l: 2,
    m: 2,
    n: 2,
  };

  it("moves the vertices exactly as without, and grows the bounds of what it stored (f32 and f64)", () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -0.5, max: 1.5, noNaN: true }), { minLength: 3, maxLength: 150 }),
        fc.integer({ min: 0, max: 26 }),
        fc.tuple(value, value, value),
        (coordinates, index, [dx, dy, dz]) => {
          const positions = coordinates.slice(0, coordinates.length - (coordinates.length % 3));
          const ffd = new FreeFormDeformation(lattice, { outside: "clamp" });
          const binding = ffd.bind(positions);
          for (const Out of [Float32Array, Float64Array]) {
            const plain = ffd.deform(binding, new Out(positions.length));
            const bounded = Out.from(plain);
            ffd.applyControlPointMove(binding, index, dx, dy, dz, plain);
            const bounds = emptyBounds();
            ffd.applyControlPointMove(binding, index, dx, dy, dz, bounded, bounds);
            expect(Array.from(bounded)).toEqual(Array.from(plain));
            expect(Array.from(bounds)).toEqual(
              Array.from(growBounds(bounded, 0, binding.count, emptyBounds())),
            );
          }
        },
      ),
      { numRuns: 60 },
    );
  });
});
