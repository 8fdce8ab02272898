import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { ArcLengthParameterization } from "../src/arclength/arcLengthParameterization.js";
import { buildPathCurve } from "../src/build/pathCurve.js";
import { samplePathQueries } from "../src/build/samplePathQueries.js";
import { AnimlabInputError } from "../src/errors.js";
import type { PathSpec } from "../src/scene/schema.js";

const pathOf = (points: number[][], overrides: Partial<PathSpec> = {}): PathSpec => ({
  dimension: points[0]!.length as 2 | 3,
  points,
  curve: { type: "cardinal", tension: 0.5 },
  grain: 10,
  closed: false,
  endpoints: "duplicate",
  ...overrides,
});

describe("samplePathQueries", () => {
  // Four evenly spaced points on a line: every segment is the straight unit step from P(i) to
  // P(i+1) (monotone in u), so L = 3 and each segment's length is 1; the middle segment is also
  // linear in u (both its tangents are the spacing), x = 1 + u.
  const line = pathOf([
    [0, 0],
    [1, 0],
    [2, 0],
    [3, 0],
  ]);

  it("gives the lengths of a straight path exactly", () => {
    const result = samplePathQueries(line);
    expect(Math.abs(result.totalLength - 3)).toBeLessThan(1e-12);
    for (const length of result.segmentLengths) expect(Math.abs(length - 1)).toBeLessThan(1e-12);
    expect(result.atParameter).toEqual([]);
    expect(result.atLength).toEqual([]);
  });

  it("answers points at global parameters t and at arc lengths s", () => {
    const { atParameter, atLength } = samplePathQueries(line, [0, 1.5, 3], [0, 1.25, 3]);
    expect(atParameter.map((p) => [p.segment, p.u])).toEqual([
      [0, 0],
      [1, 0.5],
      [2, 1],
    ]);
    expect(atParameter[1]!.position[0]).toBeCloseTo(1.5, 15);
    expect(atParameter[1]!.position[1]).toBe(0);
    expect(Math.abs(atParameter[1]!.s - 1.5)).toBeLessThan(1e-12);
    expect(atParameter[1]!.tangent).toEqual([1, 0]);
    expect(Math.abs(atParameter[2]!.s - 3)).toBeLessThan(1e-12);
    expect(atLength[0]!.position).toEqual([0, 0]);
    expect(atLength[1]!.segment).toBe(1);
    expect(Math.abs(atLength[1]!.position[0]! - 1.25)).toBeLessThan(1e-9);
    expect(Math.abs(atLength[1]!.t - 1.25)).toBeLessThan(1e-9);
    expect(atLength[1]!.s).toBe(1.25);
    // The end point, to the rounding of the power form (a + b + c + d at u = 1).
    expect(Math.abs(atLength[2]!.position[0]! - 3)).toBeLessThan(1e-14);
    expect(atLength[2]!.segment).toBe(2);
    expect(Math.abs(atLength[2]!.u - 1)).toBeLessThan(1e-12);
  });

  it("refuses a t or an s outside its range, naming which", () => {
    expect(() => samplePathQueries(line, [0, 3.5])).toThrow(AnimlabInputError);
    expect(() => samplePathQueries(line, [0, 3.5])).toThrow(/t\[1\]/);
    expect(() => samplePathQueries(line, [], [-1])).toThrow(/s\[0\]/);
    expect(() => samplePathQueries(line, [Number.NaN])).toThrow(/t\[0\]/);
  });

  it("agrees with the curve and its arc length on random 3D paths (property)", () => {
    const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate, coordinate), { minLength: 2, maxLength: 8 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, tFraction, sFraction) => {
          const path = pathOf(points.map((p) => [...p]));
          const curve = buildPathCurve(path);
          const arc = new ArcLengthParameterization(curve);
          const t = tFraction * curve.segmentCount;
          const s = sFraction * arc.totalLength;
          const result = samplePathQueries(path, [t], [s]);
          const expected = curve.pointAtParameter(t, [0, 0, 0]);
          expect(result.atParameter[0]!.position).toEqual(Array.from(expected));
          const back = result.atLength[0]!;
          expect(Math.abs(arc.arcLengthAt(back.segment, back.u) - s)).toBeLessThanOrEqual(
            arc.tolerance * 1.0001,
          );
          expect(result.segmentLengths.reduce((a, b) => a + b, 0)).toBeCloseTo(result.totalLength, 6);
        },
      ),
      { numRuns: 150 },
    );
  });
});
