import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { planeMesh, weldVertices } from "../src/index.js";

/** The definition, by brute force: each vertex joins the earliest kept vertex within the tolerance. */
function weldByBruteForce(positions: ArrayLike<number>, tolerance: number): number[] {
  const kept: number[] = [];
  const map: number[] = [];
  for (let v = 0; v < positions.length / 3; v++) {
    const k = kept.findIndex(
      (w) =>
        Math.hypot(
          positions[3 * w]! - positions[3 * v]!,
          positions[3 * w + 1]! - positions[3 * v + 1]!,
          positions[3 * w + 2]! - positions[3 * v + 2]!,
        ) <= tolerance,
    );
    if (k >= 0) map.push(k);
    else {
      map.push(kept.length);
      kept.push(v);
    }
  }
  return map;
}

describe("weldVertices", () => {
  it("tolerance 0 gives a triangle soup back its shared vertices, coordinates bit for bit", () => {
    const mesh = planeMesh(4, 6);
    const soup = new Float64Array(mesh.indices.length * 3);
    for (let i = 0; i < mesh.indices.length; i++) {
      const v = mesh.indices[i]!;
      soup.set(mesh.positions.subarray(3 * v, 3 * v + 3), 3 * i);
    }
    const welded = weldVertices(soup, null, 0);
    expect(welded.positions.length).toBe(mesh.positions.length);
    for (let i = 0; i < mesh.indices.length; i++) {
      const a = welded.indices[i]!;
      const b = mesh.indices[i]!;
      for (let axis = 0; axis < 3; axis++)
        expect(welded.positions[3 * a + axis]).toBe(mesh.positions[3 * b + axis]);
    }
  });

  it("tolerance 0 joins only identical coordinates (−0 and 0 alike), not points 1 ulp apart", () => {
    const next = 1 + Number.EPSILON;
    const welded = weldVertices([0, 0, 0, -0, 0, -0, 1, 2, 3, next, 2, 3, 1, 2, 3], [0, 1, 2, 3, 4, 2], 0);
    expect(Array.from(welded.map)).toEqual([0, 0, 1, 2, 1]);
    expect(Array.from(welded.indices)).toEqual([0, 0, 1, 2, 1, 1]);
    expect(Array.from(welded.positions)).toEqual([0, 0, 0, 1, 2, 3, next, 2, 3]);
  });

  it("a tolerance joins within the Euclidean distance (inclusive), without chaining", () => {
    // b is 0.1 from a, c is 0.1 from b but 0.2 from a: with tolerance 0.15, b joins a, c stays.
    const welded = weldVertices([0, 0, 0, 0.1, 0, 0, 0.2, 0, 0, 0, 0.15, 0], null, 0.15);
    expect(Array.from(welded.map)).toEqual([0, 0, 1, 0]);
    expect(Array.from(welded.positions)).toEqual([0, 0, 0, 0.2, 0, 0]);
  });

  it("is the brute-force definition for random clouds (property), kept vertices more than the tolerance apart", () => {
    const coordinate = fc.double({ min: -2, max: 2, noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate, coordinate), { minLength: 1, maxLength: 120 }),
        fc.constantFrom(0, 1e-9, 0.05, 0.3, 1.5),
        fc.boolean(),
        (points, tolerance, snap) => {
          // Snapping to a coarse grid makes identical and near points common.
          const flat = points.flat().map((c) => (snap ? Math.round(c * 4) / 4 : c));
          const welded = weldVertices(flat, null, tolerance);
          expect(Array.from(welded.map)).toEqual(weldByBruteForce(flat, tolerance));
          const kept = welded.positions.length / 3;
          for (let a = 0; a < kept; a++)
            for (let b = 0; b < a; b++) {
              const d = Math.hypot(
                welded.positions[3 * a]! - welded.positions[3 * b]!,
                welded.positions[3 * a + 1]! - welded.positions[3 * b + 1]!,
                welded.positions[3 * a + 2]! - welded.positions[3 * b + 2]!,
              );
              expect(d).toBeGreaterThan(tolerance);
            }
        },
      ),
      { numRuns: 300 },
    );
  });

  it("names what is wrong: the tolerance, a coordinate, an index", () => {
    expect(() => weldVertices([0, 0, 0], null, -1)).toThrow(/tolerance must be a finite number >= 0; got -1/);
    expect(() => weldVertices([0, 0, 0], null, Number.NaN)).toThrow(/tolerance/);
    expect(() => weldVertices([0, Number.NaN, 0], null, 0)).toThrow(/positions\[1\] must be a finite number/);
    expect(() => weldVertices([0, 0, 0, 1], null, 0)).toThrow(/positions must be a multiple of 3 numbers/);
    expect(() => weldVertices([0, 0, 0], [0, 1, 0], 0)).toThrow(
      /indices\[1\] must be a vertex index from 0 to 0; got 1/,
    );
  });
});
