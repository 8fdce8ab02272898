import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { AnimlabInputError, cardinalSpline, catmullRomSpline, sampleCurve } from "../src/index.js";
import { allFinite, expectClose, pointsArbitrary } from "./helpers.js";

function polylineSelfIntersects(points: number[][]): boolean {
  const orientation = (p: number[], q: number[], r: number[]) =>
    Math.sign((q[0]! - p[0]!) * (r[1]! - p[1]!) - (q[1]! - p[1]!) * (r[0]! - p[0]!));
  for (let i = 0; i + 1 < points.length; i++) {
    for (let j = i + 2; j + 1 < points.length; j++) {
      const [a, b, c, d] = [points[i]!, points[i + 1]!, points[j]!, points[j + 1]!];
      if (orientation(a, b, c) * orientation(a, b, d) < 0 && orientation(c, d, a) * orientation(c, d, b) < 0)
        return true;
    }
  }
  return false;
}

function segmentPolyline(points: number[][], alpha: number, segment: number, steps = 2000): number[][] {
  const curve = catmullRomSpline(points, { alpha });
  return Array.from({ length: steps + 1 }, (_, j) => Array.from(curve.pointAt(segment, j / steps, [0, 0])));
}

describe("catmullRomSpline", () => {
  it("with alpha = 0 equals the Cardinal spline at tau = 0.5", () => {
    fc.assert(
      fc.property(
        pointsArbitrary(3, 3),
        fc.boolean(),
        fc.constantFrom("duplicate" as const, "reflect" as const),
        (points, closed, endpoints) => {
          // Uniform knots need distinct consecutive points to be comparable (coincident points are
          // special-cased as constant segments), so drop consecutive duplicates.
          const distinct = points.filter((p, i) => i === 0 || p.some((v, k) => v !== points[i - 1]![k]));
          if (distinct.length < 3) return;
          const a = catmullRomSpline(distinct, { alpha: 0, closed, endpoints });
          const b = cardinalSpline(distinct, { tension: 0.5, closed, endpoints });
          const scale = Math.max(1, ...distinct.flat().map(Math.abs));
          for (let i = 0; i < a.coefficients.length; i++) {
            expect(Math.abs(a.coefficients[i]! - b.coefficients[i]!)).toBeLessThanOrEqual(1e-12 * scale);
          }
        },
      ),
    );
  });

  it("interpolates every control point for every alpha", () => {
    fc.assert(
      fc.property(pointsArbitrary(2, 2), fc.double({ min: 0, max: 1, noNaN: true }), (points, alpha) => {
        const curve = catmullRomSpline(points, { alpha });
        for (let i = 0; i < curve.segmentCount; i++) {
          expectClose(Array.from(curve.pointAt(i, 0, [0, 0])), points[i]!, 1e-12);
          expectClose(Array.from(curve.pointAt(i, 1, [0, 0])), points[i + 1]!, 1e-12);
        }
      }),
    );
  });

  it("uniform parameterization loops on uneven spacing; centripetal and chordal do not", () => {
    // A short middle segment between long neighbours: the uniform tangents (P2 - P0)/2 and
    // (P3 - P1)/2 are 20 times the chord and make the segment cross itself.
    const points = [
      [-3.8, -1],
      [0, 0],
      [0.2, 0],
      [4, -1],
    ];
    expect(polylineSelfIntersects(segmentPolyline(points, 0, 1))).toBe(true);
    expect(polylineSelfIntersects(segmentPolyline(points, 0.5, 1))).toBe(false);
    expect(polylineSelfIntersects(segmentPolyline(points, 1, 1))).toBe(false);
  });

  it("matches the Barry-Goldman pyramid evaluated directly (Yuksel et al. 2011, eq. 2)", () => {
    const points = [
      [0, 0],
      [1, 2],
      [4, 2.5],
      [5, 0],
    ];
    for (const alpha of [0, 0.25, 0.5, 1]) {
      const curve = catmullRomSpline(points, { alpha });
      const t0 = 0;
      const t1 = t0 + Math.hypot(1, 2) ** alpha;
      const t2 = t1 + Math.hypot(3, 0.5) ** alpha;
      const t3 = t2 + Math.hypot(1, 2.5) ** alpha;
      const lerp = (a: number[], b: number[], ta: number, tb: number, t: number) =>
        a.map((v, k) => ((tb - t) / (tb - ta)) * v + ((t - ta) / (tb - ta)) * b[k]!);
      for (const u of [0, 0.2, 0.5, 0.8, 1]) {
        const t = t1 + u * (t2 - t1);
        const [p0, p1, p2, p3] = points as [number[], number[], number[], number[]];
        const a1 = lerp(p0, p1, t0, t1, t);
        const a2 = lerp(p1, p2, t1, t2, t);
        const a3 = lerp(p2, p3, t2, t3, t);
        const b1 = lerp(a1, a2, t0, t2, t);
        const b2 = lerp(a2, a3, t1, t3, t);
        const c = lerp(b1, b2, t1, t2, t);
        expectClose(Array.from(curve.pointAt(1, u, [0, 0])), c, 1e-12);
      }
    }
  });

  it("never produces NaN on coincident points (uniform, centripetal, chordal)", () => {
    const points = [
      [0, 0],
      [0, 0],
      [1, 1],
      [1, 1],
      [1, 1],
      [2, 0],
      [2, 0],
    ];
    for (const alpha of [0, 0.5, 1]) {
      for (const closed of [false, true]) {
        const curve = catmullRomSpline(points, { alpha, closed });
        expect(allFinite(curve.coefficients)).toBe(true);
        expect(allFinite(sampleCurve(curve, 9).coords)).toBe(true);
        // A segment between coincident points is that point.
        expectClose(Array.from(curve.pointAt(0, 0.5, [0, 0])), [0, 0], 0);
        expectClose(Array.from(curve.pointAt(2, 0.37, [0, 0])), [1, 1], 0);
      }
    }
    fc.assert(
      fc.property(
        fc.oneof(pointsArbitrary(2), pointsArbitrary(3)),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (points, alpha, closed) => {
          if (closed && points.length < 3) return;
          const curve = catmullRomSpline(points, { alpha, closed });
          expect(allFinite(curve.coefficients)).toBe(true);
          expect(allFinite(sampleCurve(curve, 5).coords)).toBe(true);
        },
      ),
    );
  });

  it("is invariant under uniform scaling for every alpha (no absolute thresholds)", () => {
    const points = [
      [0, 0],
      [1e-6, 2e-6],
      [4e-6, 2.5e-6],
      [5e-6, 0],
    ];
    const big = points.map((p) => p.map((v) => v * 1e9));
    for (const alpha of [0, 0.5, 1]) {
      const small = catmullRomSpline(points, { alpha });
      const large = catmullRomSpline(big, { alpha });
      for (const u of [0.25, 0.5, 0.75]) {
        const a = Array.from(small.pointAt(1, u, [0, 0])).map((v) => v * 1e9);
        expectClose(Array.from(large.pointAt(1, u, [0, 0])), a, 1e-9);
      }
    }
  });

  it("rejects alpha outside [0, 1]", () => {
    expect(() =>
      catmullRomSpline(
        [
          [0, 0],
          [1, 1],
        ],
        { alpha: 2 },
      ),
    ).toThrow(AnimlabInputError);
    expect(() =>
      catmullRomSpline(
        [
          [0, 0],
          [1, 1],
        ],
        { alpha: 2 },
      ),
    ).toThrow(/^alpha must be a finite number in \[0, 1\]; got 2/);
  });
});
