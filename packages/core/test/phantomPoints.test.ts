import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  cardinalSpline,
  catmullRomSpline,
  curveWithoutPhantoms,
  kochanekBartelsSpline,
  phantomPoints,
} from "../src/index.js";
import { expectClose, pointsArbitrary } from "./helpers.js";

const POINTS = [
  [40, 120],
  [110, 260],
  [220, 300],
  [300, 180],
  [390, 110],
];

describe("phantomPoints", () => {
  it("duplicates the end points by default (the course's jd[0] = x[0], jd[np+1] = x[np-1])", () => {
    const phantoms = phantomPoints(POINTS)!;
    expect(Array.from(phantoms.first)).toEqual([40, 120]);
    expect(Array.from(phantoms.last)).toEqual([390, 110]);
  });

  it("reflects them with endpoints: reflect (2P0 − P1, 2P(n−1) − P(n−2))", () => {
    const phantoms = phantomPoints(POINTS, { endpoints: "reflect" })!;
    expect(Array.from(phantoms.first)).toEqual([2 * 40 - 110, 2 * 120 - 260]);
    expect(Array.from(phantoms.last)).toEqual([2 * 390 - 300, 2 * 110 - 180]);
  });

  it("works in 3D and for two points", () => {
    const phantoms = phantomPoints(
      [
        [1, 2, 3],
        [4, 6, 8],
      ],
      { endpoints: "reflect" },
    )!;
    expect(Array.from(phantoms.first)).toEqual([-2, -2, -2]);
    expect(Array.from(phantoms.last)).toEqual([7, 10, 13]);
  });

  it("is null for a closed curve (indices wrap instead)", () => {
    expect(phantomPoints(POINTS, { closed: true })).toBeNull();
  });

  it("refuses bad input naming the field", () => {
    expect(() => phantomPoints([[1, 2]])).toThrow(AnimlabInputError);
    expect(() => phantomPoints([[1, 2]])).toThrow(/points/);
    expect(() => phantomPoints(POINTS, { endpoints: "mirror" as never })).toThrow(/endpoints/);
  });
});

describe("curveWithoutPhantoms", () => {
  it("is segments 1 … n−3: from P1 to P(n−2), the same coefficients", () => {
    const curve = cardinalSpline(POINTS, { tension: 0.3 });
    const inner = curveWithoutPhantoms(curve)!;
    expect(inner.segmentCount).toBe(POINTS.length - 3);
    const p = [0, 0];
    inner.pointAt(0, 0, p);
    expectClose(p, POINTS[1]!);
    inner.pointAt(inner.segmentCount - 1, 1, p);
    expect(p).toEqual(POINTS[POINTS.length - 2]);
    const q = [0, 0];
    for (let i = 0; i < inner.segmentCount; i++) {
      for (const u of [0, 0.25, 0.5, 0.8, 1]) {
        inner.pointAt(i, u, p);
        curve.pointAt(i + 1, u, q);
        expect(p).toEqual(q);
      }
    }
  });

  it("does not depend on the phantom points (duplicate and reflect give the same inner curve)", () => {
    fc.assert(
      fc.property(
        pointsArbitrary(2, 4, 10),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, tension) => {
          const a = curveWithoutPhantoms(cardinalSpline(points, { tension, endpoints: "duplicate" }))!;
          const b = curveWithoutPhantoms(cardinalSpline(points, { tension, endpoints: "reflect" }))!;
          expect(Array.from(a.coefficients)).toEqual(Array.from(b.coefficients));
          expect(Array.from(a.segmentEnds)).toEqual(Array.from(b.segmentEnds));
        },
      ),
    );
  });

  it("serves Catmull-Rom with α and Kochanek-Bartels too", () => {
    for (const curve of [
      catmullRomSpline(POINTS, { alpha: 0.5 }),
      kochanekBartelsSpline(POINTS, { keys: { tension: 0.2, continuity: -0.3, bias: 0.4 } }),
    ]) {
      const inner = curveWithoutPhantoms(curve)!;
      expect(inner.segmentCount).toBe(2);
      expect(Array.from(inner.coefficients)).toEqual(Array.from(curve.coefficients.subarray(8, 24)));
    }
  });

  it("is null with fewer than four points, and refuses a closed curve", () => {
    expect(curveWithoutPhantoms(cardinalSpline(POINTS.slice(0, 3)))).toBeNull();
    expect(curveWithoutPhantoms(cardinalSpline(POINTS.slice(0, 2)))).toBeNull();
    expect(() => curveWithoutPhantoms(cardinalSpline(POINTS, { closed: true }))).toThrow(/curve\.closed/);
  });
});
