import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  cardinalSpline,
  MAX_GRAIN,
  type PiecewiseCubic,
  sampleCount,
  sampleCurve,
} from "../src/index.js";
import { courseCubicSpline } from "./courseReference.js";
import { allFinite, expectClose, pointsArbitrary } from "./helpers.js";
import { REFERENCE } from "./testCurves.js";

function point(curve: PiecewiseCubic, segment: number, u: number): number[] {
  return Array.from(curve.pointAt(segment, u, new Float64Array(curve.dim)));
}
function derivative(curve: PiecewiseCubic, segment: number, u: number): number[] {
  return Array.from(curve.derivativeAt(segment, u, new Float64Array(curve.dim)));
}

describe("cardinalSpline", () => {
  it("reproduces the course's sample code on every sample it computes correctly", () => {
    for (const tension of [0, 0.2, 0.5, 0.8, 1]) {
      const grain = 10;
      const course = courseCubicSpline(
        REFERENCE.map((p) => p[0]!),
        REFERENCE.map((p) => p[1]!),
        grain,
        tension,
      );
      const ours = sampleCurve(cardinalSpline(REFERENCE, { tension }), grain);
      const valid = (REFERENCE.length - 1) * grain;
      for (let i = 0; i < valid; i++) {
        expectClose([ours.coords[2 * i]!, ours.coords[2 * i + 1]!], [course[i]!.x, course[i]!.y], 1e-12);
      }
      // The course's defects, which animlab does not carry over: it emits a whole extra segment
      // (read past its array: NaN here) and never emits the last control point.
      expect(course.length).toBe(REFERENCE.length * grain);
      expect(Number.isNaN(course[course.length - 1]!.x)).toBe(true);
      expect(ours.count).toBe(valid + 1);
      expect([ours.coords[2 * valid], ours.coords[2 * valid + 1]]).toEqual(REFERENCE[REFERENCE.length - 1]);
    }
  });

  it("passes through every control point (open, closed, both end modes, 2D and 3D)", () => {
    fc.assert(
      fc.property(
        fc.oneof(pointsArbitrary(2, 3), pointsArbitrary(3, 3)),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        fc.constantFrom("duplicate" as const, "reflect" as const),
        (points, tension, closed, endpoints) => {
          const curve = cardinalSpline(points, { tension, closed, endpoints });
          for (let i = 0; i < curve.segmentCount; i++) {
            expectClose(point(curve, i, 0), points[i]!, 1e-12);
            expectClose(point(curve, i, 1), points[(i + 1) % points.length]!, 1e-12);
          }
        },
      ),
    );
  });

  it("ends exactly (bit for bit) on the last control point", () => {
    const curve = cardinalSpline([
      [0.1, 0.7],
      [1.3, 2.9],
      [2.2, -0.4],
      [3.3, 1 / 3],
    ]);
    const samples = sampleCurve(curve, 7);
    expect(samples.coords[samples.coords.length - 2]).toBe(3.3);
    expect(samples.coords[samples.coords.length - 1]).toBe(1 / 3);
    expect(point(curve, 2, 1)).toEqual([3.3, 1 / 3]);
  });

  it("has the tangent tau (P(i+1) - P(i-1)) at each interior control point, with duplicated ends", () => {
    const tension = 0.37;
    const curve = cardinalSpline(REFERENCE, { tension });
    for (let i = 1; i < REFERENCE.length - 1; i++) {
      const expected = [0, 1].map((k) => tension * (REFERENCE[i + 1]![k]! - REFERENCE[i - 1]![k]!));
      expectClose(derivative(curve, i, 0), expected, 1e-12);
      expectClose(derivative(curve, i - 1, 1), expected, 1e-12);
    }
    // Duplicated phantom point: P(-1) = P(0), so the first tangent is tau (P(1) - P(0)).
    expectClose(
      derivative(curve, 0, 0),
      [0, 1].map((k) => tension * (REFERENCE[1]![k]! - REFERENCE[0]![k]!)),
      1e-12,
    );
    // Reflected phantom point: P(-1) = 2 P(0) - P(1), so it is 2 tau (P(1) - P(0)).
    const reflected = cardinalSpline(REFERENCE, { tension, endpoints: "reflect" });
    expectClose(
      derivative(reflected, 0, 0),
      [0, 1].map((k) => 2 * tension * (REFERENCE[1]![k]! - REFERENCE[0]![k]!)),
      1e-12,
    );
  });

  it("gives straight segments at tau = 0", () => {
    const curve = cardinalSpline(REFERENCE, { tension: 0 });
    for (let i = 0; i < curve.segmentCount; i++) {
      const [ax, ay] = REFERENCE[i]!;
      const [bx, by] = REFERENCE[i + 1]!;
      for (let j = 0; j <= 20; j++) {
        const [x, y] = point(curve, i, j / 20);
        const cross = (bx! - ax!) * (y! - ay!) - (by! - ay!) * (x! - ax!);
        expect(Math.abs(cross)).toBeLessThanOrEqual(1e-9);
        // ... and the point stays between the two control points.
        const along =
          ((x! - ax!) * (bx! - ax!) + (y! - ay!) * (by! - ay!)) / ((bx! - ax!) ** 2 + (by! - ay!) ** 2);
        expect(along).toBeGreaterThanOrEqual(-1e-12);
        expect(along).toBeLessThanOrEqual(1 + 1e-12);
      }
    }
  });

  it("is C1 at interior knots and at the seam of a closed curve", () => {
    fc.assert(
      fc.property(pointsArbitrary(3, 3), fc.double({ min: 0, max: 1, noNaN: true }), (points, tension) => {
        const curve = cardinalSpline(points, { tension, closed: true });
        const n = curve.segmentCount;
        const scale = Math.max(1, ...points.flat().map(Math.abs));
        for (let i = 0; i < n; i++) {
          const next = (i + 1) % n;
          expectClose(point(curve, i, 1), point(curve, next, 0), 1e-12);
          const a = derivative(curve, i, 1);
          const b = derivative(curve, next, 0);
          for (let k = 0; k < 3; k++) expect(Math.abs(a[k]! - b[k]!)).toBeLessThanOrEqual(1e-12 * scale);
        }
      }),
    );
  });

  it("has analytic derivatives that agree with a high-order finite difference", () => {
    const curve = cardinalSpline(REFERENCE, { tension: 0.6 });
    const h = 1e-3;
    for (let segment = 0; segment < curve.segmentCount; segment++) {
      for (const u of [0.1, 0.35, 0.5, 0.9]) {
        // Five-point central differences: error O(h^4) for the first derivative; for a cubic
        // both formulas are exact up to rounding.
        const f = (v: number) => point(curve, segment, v);
        const [m2, m1, p1, p2] = [f(u - 2 * h), f(u - h), f(u + h), f(u + 2 * h)];
        const c = f(u);
        const first = [0, 1].map((k) => (m2[k]! - 8 * m1[k]! + 8 * p1[k]! - p2[k]!) / (12 * h));
        const second = [0, 1].map(
          (k) => (-m2[k]! + 16 * m1[k]! - 30 * c[k]! + 16 * p1[k]! - p2[k]!) / (12 * h * h),
        );
        expectClose(derivative(curve, segment, u), first, 1e-7);
        expectClose(Array.from(curve.secondDerivativeAt(segment, u, [0, 0])), second, 1e-4);
      }
    }
  });

  it("computes signed curvature in 2D and unsigned in 3D", () => {
    // A left turn (counter-clockwise) has positive curvature in 2D.
    const left = cardinalSpline([
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]);
    expect(left.curvatureAt(1, 0.5)).toBeGreaterThan(0);
    const right = cardinalSpline([
      [0, 0],
      [1, 0],
      [1, -1],
      [0, -1],
    ]);
    expectClose([right.curvatureAt(1, 0.5)], [-left.curvatureAt(1, 0.5)], 1e-12);
    // Embedding the 2D curve in the plane z = 0 gives the same magnitude in 3D.
    const lifted = cardinalSpline([
      [0, 0, 0],
      [1, 0, 0],
      [1, 1, 0],
      [0, 1, 0],
    ]);
    expectClose([lifted.curvatureAt(1, 0.5)], [left.curvatureAt(1, 0.5)], 1e-12);
    // kappa = |x'y'' - y'x''| / |P'|^3 by hand at the segment's midpoint.
    const d1 = left.derivativeAt(1, 0.5, [0, 0]);
    const d2 = left.secondDerivativeAt(1, 0.5, [0, 0]);
    const expected = (d1[0]! * d2[1]! - d1[1]! * d2[0]!) / Math.hypot(d1[0]!, d1[1]!) ** 3;
    expectClose([left.curvatureAt(1, 0.5)], [expected], 1e-14);
  });

  it("is affine invariant: transforming the control points transforms the curve", () => {
    fc.assert(
      fc.property(
        pointsArbitrary(2, 2, 8),
        fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 6, maxLength: 6 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (points, [a, b, c, d, e, f], tension, closed) => {
          if (closed && points.length < 3) return;
          const map = (p: number[]) => [a! * p[0]! + b! * p[1]! + e!, c! * p[0]! + d! * p[1]! + f!];
          const original = cardinalSpline(points, { tension, closed });
          const transformed = cardinalSpline(points.map(map), { tension, closed });
          const scale = Math.max(1, ...points.flat().map(Math.abs)) * 10;
          for (let i = 0; i < original.segmentCount; i++) {
            for (const u of [0, 0.3, 0.71, 1]) {
              const expected = map(point(original, i, u));
              const actual = point(transformed, i, u);
              for (let k = 0; k < 2; k++)
                expect(Math.abs(actual[k]! - expected[k]!)).toBeLessThanOrEqual(1e-12 * scale * 10);
            }
          }
        },
      ),
    );
  });

  it("never produces NaN for finite input, duplicates included", () => {
    fc.assert(
      fc.property(
        fc.oneof(pointsArbitrary(2), pointsArbitrary(3)),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.integer({ min: 1, max: 20 }),
        (points, tension, grain) => {
          const curve = cardinalSpline(points, { tension });
          expect(allFinite(curve.coefficients)).toBe(true);
          expect(allFinite(sampleCurve(curve, grain).coords)).toBe(true);
          for (let i = 0; i < curve.segmentCount; i++) {
            expect(Number.isFinite(curve.curvatureAt(i, 0.5))).toBe(true);
            expect(allFinite(curve.unitTangentAt(i, 0.5, [0, 0, 0]))).toBe(true);
          }
        },
      ),
    );
  });

  it("emits exactly (n - 1) grain + 1 points when open and n grain when closed", () => {
    fc.assert(
      fc.property(
        pointsArbitrary(2, 3, 10),
        fc.integer({ min: 1, max: 60 }),
        fc.boolean(),
        (points, grain, closed) => {
          const samples = sampleCurve(cardinalSpline(points, { closed }), grain);
          const n = points.length;
          expect(samples.count).toBe(closed ? n * grain : (n - 1) * grain + 1);
          expect(samples.count).toBe(sampleCount(closed ? n : n - 1, grain, closed));
          expect(samples.coords.length).toBe(samples.count * 2);
        },
      ),
    );
  });

  it("takes more than the course's 100 points and 1,024 samples, and grain beyond 50", () => {
    const points = Array.from({ length: 500 }, (_, i) => [i, Math.sin(i / 7)]);
    const samples = sampleCurve(cardinalSpline(points), 64);
    expect(samples.count).toBe(499 * 64 + 1);
    expect(allFinite(samples.coords)).toBe(true);
  });

  it("handles two points (a single segment) and all-coincident points", () => {
    const two = cardinalSpline([
      [0, 0],
      [3, 4],
    ]);
    expect(two.segmentCount).toBe(1);
    // Duplicated ends: tangents tau (P1 - P0) at both ends; at tau = 0.5 the curve is the chord.
    expectClose(point(two, 0, 0.5), [1.5, 2], 1e-15);
    const still = sampleCurve(
      cardinalSpline([
        [2, 2],
        [2, 2],
        [2, 2],
      ]),
      5,
    );
    expect(Array.from(still.coords).every((v) => v === 2)).toBe(true);
  });

  describe("rejects bad input with a typed error naming the field and value", () => {
    const cases: [string, () => unknown, RegExp][] = [
      [
        "one point",
        () => cardinalSpline([[0, 0]]),
        /^points must be an array of at least 2 points; got an array of length 1/,
      ],
      ["no points", () => cardinalSpline([]), /^points must be an array of at least 2 points/],
      [
        "NaN coordinate",
        () =>
          cardinalSpline([
            [0, 0],
            [1, Number.NaN],
          ]),
        /^points\[1\]\[1\] must be a finite number; got NaN/,
      ],
      [
        "infinite coordinate",
        () =>
          cardinalSpline([
            [0, 0],
            [Number.POSITIVE_INFINITY, 1],
          ]),
        /^points\[1\]\[0\] must be a finite number; got Infinity/,
      ],
      [
        "mixed dimensions",
        () =>
          cardinalSpline([
            [0, 0],
            [1, 1, 1],
          ]),
        /^points\[1\] must be a point of 2 coordinates/,
      ],
      ["1D points", () => cardinalSpline([[0], [1]]), /^points\[0\] must be a point of 2 or 3 coordinates/],
      [
        "tau 7",
        () =>
          cardinalSpline(
            [
              [0, 0],
              [1, 1],
            ],
            { tension: 7 },
          ),
        /^tension must be a finite number in \[0, 1\]; got 7/,
      ],
      [
        "closed with 2 points",
        () =>
          cardinalSpline(
            [
              [0, 0],
              [1, 1],
            ],
            { closed: true },
          ),
        /^points must be an array of at least 3 points/,
      ],
      [
        "bad endpoints",
        () =>
          cardinalSpline(
            [
              [0, 0],
              [1, 1],
            ],
            { endpoints: "mirror" as "reflect" },
          ),
        /^endpoints must be one of "duplicate", "reflect"; got "mirror"/,
      ],
      [
        "grain 0",
        () =>
          sampleCurve(
            cardinalSpline([
              [0, 0],
              [1, 1],
            ]),
            0,
          ),
        /^grain must be an integer in \[1, 10000\]; got 0/,
      ],
      [
        "grain 2.5",
        () =>
          sampleCurve(
            cardinalSpline([
              [0, 0],
              [1, 1],
            ]),
            2.5,
          ),
        /^grain must be an integer in \[1, 10000\]; got 2.5/,
      ],
      [
        "grain -3",
        () =>
          sampleCurve(
            cardinalSpline([
              [0, 0],
              [1, 1],
            ]),
            -3,
          ),
        /^grain must be an integer/,
      ],
      [
        "grain too large",
        () =>
          sampleCurve(
            cardinalSpline([
              [0, 0],
              [1, 1],
            ]),
            MAX_GRAIN + 1,
          ),
        /^grain must be an integer/,
      ],
      [
        "segment out of range",
        () =>
          cardinalSpline([
            [0, 0],
            [1, 1],
          ]).pointAt(1, 0, [0, 0]),
        /^segment must be an integer in \[0, 0\]; got 1/,
      ],
    ];
    it.each(cases)("%s", (_name, call, message) => {
      expect(call).toThrow(AnimlabInputError);
      expect(call).toThrow(message);
    });
  });
});
