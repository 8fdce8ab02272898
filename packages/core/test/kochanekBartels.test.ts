import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { AnimlabInputError, cardinalSpline, kochanekBartelsSpline } from "../src/index.js";
import { expectClose, pointsArbitrary } from "./helpers.js";

const POINTS = [
  [0, 0],
  [2, 3],
  [5, 3],
  [7, 0],
  [9, 1],
];

describe("kochanekBartelsSpline", () => {
  it("with tension T and C = B = 0 is the Cardinal spline with tau = (1 - T) / 2", () => {
    fc.assert(
      fc.property(
        pointsArbitrary(2, 3),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.boolean(),
        (points, tension, closed) => {
          const kb = kochanekBartelsSpline(points, { keys: { tension }, closed });
          const cardinal = cardinalSpline(points, { tension: (1 - tension) / 2, closed });
          const scale = Math.max(1, ...points.flat().map(Math.abs));
          for (let i = 0; i < kb.coefficients.length; i++) {
            expect(Math.abs(kb.coefficients[i]! - cardinal.coefficients[i]!)).toBeLessThanOrEqual(
              1e-12 * scale * 4,
            );
          }
        },
      ),
    );
  });

  it("uses the published incoming and outgoing tangents at each key", () => {
    const keys = POINTS.map((_, i) => ({
      tension: 0.1 * i - 0.2,
      continuity: 0.3 - 0.1 * i,
      bias: 0.05 * i,
    }));
    const curve = kochanekBartelsSpline(POINTS, { keys });
    for (let i = 1; i < POINTS.length - 1; i++) {
      const { tension: t, continuity: c, bias: b } = keys[i]!;
      const back = [0, 1].map((k) => POINTS[i]![k]! - POINTS[i - 1]![k]!);
      const ahead = [0, 1].map((k) => POINTS[i + 1]![k]! - POINTS[i]![k]!);
      const outgoing = [0, 1].map(
        (k) => ((1 - t) * (1 + b) * (1 + c) * back[k]!) / 2 + ((1 - t) * (1 - b) * (1 - c) * ahead[k]!) / 2,
      );
      const incoming = [0, 1].map(
        (k) => ((1 - t) * (1 + b) * (1 - c) * back[k]!) / 2 + ((1 - t) * (1 - b) * (1 + c) * ahead[k]!) / 2,
      );
      expectClose(Array.from(curve.derivativeAt(i, 0, [0, 0])), outgoing, 1e-12);
      expectClose(Array.from(curve.derivativeAt(i - 1, 1, [0, 0])), incoming, 1e-12);
    }
  });

  it("is C1 only when continuity is 0: C != 0 breaks the tangent at the key", () => {
    const smooth = kochanekBartelsSpline(POINTS, { keys: { continuity: 0 } });
    const kinked = kochanekBartelsSpline(POINTS, { keys: { continuity: 0.8 } });
    const a = Array.from(smooth.derivativeAt(1, 1, [0, 0]));
    const b = Array.from(smooth.derivativeAt(2, 0, [0, 0]));
    expectClose(a, b, 1e-12);
    const c = Array.from(kinked.derivativeAt(1, 1, [0, 0]));
    const d = Array.from(kinked.derivativeAt(2, 0, [0, 0]));
    expect(Math.hypot(c[0]! - d[0]!, c[1]! - d[1]!)).toBeGreaterThan(1);
  });

  it("passes through every key", () => {
    const curve = kochanekBartelsSpline(POINTS, {
      keys: { tension: 0.5, continuity: -0.5, bias: 0.9 },
      closed: true,
    });
    for (let i = 0; i < curve.segmentCount; i++) {
      expectClose(Array.from(curve.pointAt(i, 0, [0, 0])), POINTS[i]!, 1e-12);
      expectClose(Array.from(curve.pointAt(i, 1, [0, 0])), POINTS[(i + 1) % POINTS.length]!, 1e-12);
    }
  });

  it("names the bad key and field", () => {
    expect(() => kochanekBartelsSpline(POINTS, { keys: [{}, {}, { bias: 3 }, {}, {}] })).toThrow(
      /^keys\[2\]\.bias must be a finite number in \[-1, 1\]; got 3/,
    );
    expect(() => kochanekBartelsSpline(POINTS, { keys: [{}, {}] })).toThrow(AnimlabInputError);
    expect(() => kochanekBartelsSpline(POINTS, { keys: [{}, {}] })).toThrow(
      /^keys must be one key per control point \(5\)/,
    );
    expect(() => kochanekBartelsSpline(POINTS, { keys: { tension: Number.NaN } })).toThrow(
      /^keys\.tension must be/,
    );
  });
});
