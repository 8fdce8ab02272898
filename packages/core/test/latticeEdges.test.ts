import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { controlIndex, latticeEdges } from "../src/index.js";

describe("latticeEdges", () => {
  it("1 × 1 × 1: the 12 edges of the cube, S edges first, then T, then U", () => {
    // Index (i (m + 1) + j)(n + 1) + k with m = n = 1: P_ijk = 4i + 2j + k.
    expect(Array.from(latticeEdges(1, 1, 1))).toEqual([
      0, 4, 1, 5, 2, 6, 3, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 1, 2, 3, 4, 5, 6, 7,
    ]);
  });

  it("every pair of neighbours along one axis, each once: l(m+1)(n+1) + (l+1)m(n+1) + (l+1)(m+1)n edges", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 7 }),
        fc.integer({ min: 1, max: 7 }),
        fc.integer({ min: 1, max: 7 }),
        (l, m, n) => {
          const lattice = { origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1], l, m, n } as const;
          const edges = latticeEdges(l, m, n);
          const expected = l * (m + 1) * (n + 1) + (l + 1) * m * (n + 1) + (l + 1) * (m + 1) * n;
          expect(edges.length).toBe(2 * expected);
          const seen = new Set<string>();
          const ijk = new Map<number, [number, number, number]>();
          for (let i = 0; i <= l; i++)
            for (let j = 0; j <= m; j++)
              for (let k = 0; k <= n; k++) ijk.set(controlIndex(lattice, i, j, k), [i, j, k]);
          for (let e = 0; e < edges.length; e += 2) {
            const a = ijk.get(edges[e]!)!;
            const b = ijk.get(edges[e + 1]!)!;
            // One step up along exactly one axis.
            const steps = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            expect(steps.filter((d) => d === 1).length).toBe(1);
            expect(steps.filter((d) => d === 0).length).toBe(2);
            seen.add(`${edges[e]}-${edges[e + 1]}`);
          }
          expect(seen.size).toBe(expected);
        },
      ),
      { numRuns: 60 },
    );
  });

  it("refuses divisions that are not integers in [1, 64], naming them", () => {
    expect(() => latticeEdges(0, 1, 1)).toThrow(/l must be an integer in \[1, 64\]; got 0/);
    expect(() => latticeEdges(1, 2.5, 1)).toThrow(/m must be an integer in \[1, 64\]/);
  });
});
