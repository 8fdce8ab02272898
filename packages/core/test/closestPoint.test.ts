import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { cardinalSpline, closestPointOnCurve } from "../src/index.js";

const POINTS = [
  [40, 120],
  [110, 260],
  [220, 300],
  [300, 180],
  [390, 110],
];

describe("closestPointOnCurve", () => {
  it("recovers the segment and u of a point on the curve", () => {
    const curve = cardinalSpline(POINTS, { tension: 0.5 });
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (segment, u) => {
          const p = Array.from(curve.pointAt(segment, u, [0, 0]));
          const found = closestPointOnCurve(curve, p);
          expect(found.distance).toBeLessThan(1e-6);
          const q = Array.from(curve.pointAt(found.segment, found.u, [0, 0]));
          expect(Math.hypot(q[0]! - p[0]!, q[1]! - p[1]!)).toBeLessThan(1e-6);
        },
      ),
    );
  });

  it("finds the foot of the perpendicular off the curve", () => {
    const curve = cardinalSpline([
      [0, 0],
      [10, 0],
    ]);
    const found = closestPointOnCurve(curve, [4, 3]);
    expect(found.segment).toBe(0);
    expect(Math.abs(found.point[0]! - 4)).toBeLessThan(1e-9);
    expect(Math.abs(found.distance - 3)).toBeLessThan(1e-9);
  });

  it("rejects a query of the wrong dimension or with NaN", () => {
    const curve = cardinalSpline(POINTS);
    expect(() => closestPointOnCurve(curve, [1, 2, 3])).toThrow(/^query must be a point of 2 coordinates/);
    expect(() => closestPointOnCurve(curve, [1, Number.NaN])).toThrow(
      /^query\[1\] must be a finite number; got NaN/,
    );
  });
});
