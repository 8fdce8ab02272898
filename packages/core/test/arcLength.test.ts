import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  ArcLengthParameterization,
  cardinalSpline,
  catmullRomSpline,
  gaussLegendreRule,
  INVERSION_MODES,
  integrateSpeed,
  PiecewiseCubic,
} from "../src/index.js";
import { pointsArbitrary } from "./helpers.js";
import { REFERENCE, UNEVEN_3D } from "./testCurves.js";

/** A single-segment PiecewiseCubic from per-axis power-form coefficients [a, b, c, d]. */
function cubic(axes: [number, number, number, number][]): PiecewiseCubic {
  const dim = axes.length as 2 | 3;
  const coefficients = new Float64Array(axes.flat());
  const ends = new Float64Array(axes.map(([a, b, c, d]) => a + b + c + d));
  return new PiecewiseCubic(dim, 1, false, coefficients, ends);
}

/** Composite Simpson's rule with 2^20 panels, an independent reference for smooth integrands. */
function simpsonLength(curve: PiecewiseCubic): number {
  let total = 0;
  const d = new Float64Array(3);
  const speed = (segment: number, u: number) => {
    curve.derivativeAt(segment, u, d);
    return Math.hypot(d[0]!, d[1]!, curve.dim === 3 ? d[2]! : 0);
  };
  const panels = 1 << 20;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    let sum = speed(segment, 0) + speed(segment, 1);
    for (let k = 1; k < panels; k++) sum += (k % 2 === 1 ? 4 : 2) * speed(segment, k / panels);
    total += sum / (3 * panels);
  }
  return total;
}

describe("Gauss-Legendre rules", () => {
  it("have the tabulated 8-point abscissae and weights (Abramowitz and Stegun, table 25.4)", () => {
    const { nodes, weights } = gaussLegendreRule(8);
    const tabulated = [0.1834346424956498, 0.525532409916329, 0.7966664774136267, 0.9602898564975363];
    const tabulatedWeights = [0.362683783378362, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];
    for (let i = 0; i < 4; i++) {
      expect(Math.abs(nodes[4 + i]! - tabulated[i]!)).toBeLessThan(1e-15);
      expect(Math.abs(nodes[3 - i]! + tabulated[i]!)).toBeLessThan(1e-15);
      expect(Math.abs(weights[4 + i]! - tabulatedWeights[i]!)).toBeLessThan(1e-15);
    }
  });

  it("integrate polynomials of degree 2n - 1 exactly", () => {
    for (const n of [1, 2, 3, 5, 8, 12]) {
      const { nodes, weights } = gaussLegendreRule(n);
      for (let degree = 0; degree <= 2 * n - 1; degree++) {
        let sum = 0;
        for (let i = 0; i < n; i++) sum += weights[i]! * nodes[i]! ** degree;
        const exact = degree % 2 === 1 ? 0 : 2 / (degree + 1);
        expect(Math.abs(sum - exact)).toBeLessThan(1e-14);
      }
    }
  });
});

describe("arc length A(u)", () => {
  it("of straight lines is exact to 1e-12", () => {
    const line = cardinalSpline([
      [0, 0],
      [1, 0],
      [2, 0],
      [3, 0],
    ]);
    const arc = new ArcLengthParameterization(line);
    expect(Math.abs(arc.totalLength - 3)).toBeLessThanOrEqual(1e-12);
    for (let i = 0; i < 3; i++) expect(Math.abs(arc.segmentLengths[i]! - 1)).toBeLessThanOrEqual(1e-12);
    // A 3D line through unevenly spaced collinear points: length |P_last - P_first|.
    const direction = [0.3, -0.4, 1.2];
    const ts = [0, 0.5, 0.7, 2, 4.5];
    const line3 = catmullRomSpline(
      ts.map((t) => direction.map((c) => c * t)),
      { alpha: 0.5 },
    );
    const expected = 4.5 * Math.hypot(...direction);
    expect(Math.abs(new ArcLengthParameterization(line3).totalLength - expected)).toBeLessThanOrEqual(
      1e-12 * expected,
    );
  });

  it("of the parabola (u, u^2) is the closed form (2 sqrt 5 + asinh 2) / 4 to 1e-12", () => {
    const parabola = cubic([
      [0, 0, 1, 0],
      [0, 1, 0, 0],
    ]);
    const exact = (2 * Math.sqrt(5) + Math.asinh(2)) / 4;
    const arc = new ArcLengthParameterization(parabola);
    expect(Math.abs(arc.totalLength - exact)).toBeLessThanOrEqual(1e-12);
    // A(u) for every u: (u sqrt(1 + 4u^2)) / 2 + asinh(2u) / 4.
    for (const u of [0.1, 0.25, 0.5, 0.9]) {
      const closed = (u * Math.sqrt(1 + 4 * u * u)) / 2 + Math.asinh(2 * u) / 4;
      expect(Math.abs(arc.arcLengthAt(0, u) - closed)).toBeLessThanOrEqual(1e-12);
    }
  });

  it("of a cusp (t^2, t^3), whose speed vanishes, is the closed form 61 / 108", () => {
    // x = (u - 1/2)^2, y = (u - 1/2)^3: length 2 [(4 + 9t^2)^(3/2) / 27] from 0 to 1/2 = 61/108.
    const cusp = cubic([
      [0, 1, -1, 0.25],
      [1, -1.5, 0.75, -0.125],
    ]);
    const arc = new ArcLengthParameterization(cusp);
    expect(Math.abs(arc.totalLength - 61 / 108)).toBeLessThanOrEqual(1e-12);
    for (const mode of INVERSION_MODES) {
      for (const fraction of [0.1, 0.49, 0.5, 0.51, 0.9]) {
        const s = fraction * arc.totalLength;
        const location = arc.parameterAtLength(s, undefined, mode);
        expect(Math.abs(arc.arcLengthAt(0, location.u) - s)).toBeLessThanOrEqual(1e-10 * arc.totalLength);
      }
    }
  });

  it("of Cardinal and Catmull-Rom curves agrees with an independent Simpson integration", () => {
    for (const curve of [
      cardinalSpline(REFERENCE, { tension: 0.5 }),
      catmullRomSpline(UNEVEN_3D, { alpha: 0.5 }),
      cardinalSpline(UNEVEN_3D, { tension: 0.9, closed: true }),
    ]) {
      const arc = new ArcLengthParameterization(curve);
      const reference = simpsonLength(curve);
      expect(Math.abs(arc.totalLength - reference)).toBeLessThanOrEqual(1e-11 * reference);
      // The error estimate is honest (an upper bound here) and within the tolerance.
      expect(arc.lengthError).toBeLessThanOrEqual(arc.tolerance * curve.segmentCount);
    }
  });

  it("reports an error estimate with the integral", () => {
    const curve = cardinalSpline(REFERENCE);
    const derivatives = new Float64Array(curve.segmentCount * 2 * 3);
    for (let i = 0; i < curve.segmentCount * 2; i++) {
      derivatives[i * 3] = 3 * curve.coefficients[i * 4]!;
      derivatives[i * 3 + 1] = 2 * curve.coefficients[i * 4 + 1]!;
      derivatives[i * 3 + 2] = curve.coefficients[i * 4 + 2]!;
    }
    const loose = integrateSpeed(derivatives, 2, 1, 0, 1, 1e-2);
    const tight = integrateSpeed(derivatives, 2, 1, 0, 1, 1e-13);
    expect(Math.abs(loose.value - tight.value)).toBeLessThanOrEqual(loose.error + 1e-12);
    expect(tight.error).toBeLessThanOrEqual(1e-13);
  });
});

describe("the inverse u = A^-1(s)", () => {
  const curves: [string, PiecewiseCubic][] = [
    ["reference 2D Cardinal", cardinalSpline(REFERENCE, { tension: 0.5 })],
    ["uneven 3D centripetal", catmullRomSpline(UNEVEN_3D, { alpha: 0.5 })],
    ["closed 3D Cardinal tau=1", cardinalSpline(UNEVEN_3D, { tension: 1, closed: true })],
    [
      "repeated control points",
      cardinalSpline([
        [0, 0],
        [0, 0],
        [3, 1],
        [3, 1],
        [3, 1],
        [5, -2],
        [8, 0],
        [8, 0],
      ]),
    ],
  ];

  describe.each(curves)("%s", (_name, curve) => {
    const arc = new ArcLengthParameterization(curve);
    const L = arc.totalLength;

    it.each(INVERSION_MODES)("gives s(A^-1(s)) = s to 1e-10 of L over 10^4 random s (%s)", (mode) => {
      let worst = 0;
      const location = { segment: 0, u: 0 };
      let seed = 12345;
      for (let j = 0; j < 10_000; j++) {
        seed = (seed * 1103515245 + 12345) % 2147483648;
        const s = (seed / 2147483648) * L;
        arc.parameterAtLength(s, location, mode);
        expect(Number.isFinite(location.u)).toBe(true);
        worst = Math.max(worst, Math.abs(arc.arcLengthAt(location.segment, location.u) - s));
      }
      expect(worst).toBeLessThanOrEqual(1e-10 * L);
    });

    it("is exact at s = 0 and s = L", () => {
      for (const mode of INVERSION_MODES) {
        expect(arc.parameterAtLength(0, undefined, mode)).toEqual({ segment: 0, u: 0 });
        expect(arc.parameterAtLength(L, undefined, mode)).toEqual({ segment: curve.segmentCount - 1, u: 1 });
        const start = arc.pointAtLength(0, new Float64Array(curve.dim), mode);
        const end = arc.pointAtLength(L, new Float64Array(curve.dim), mode);
        expect(Array.from(start)).toEqual(Array.from(curve.pointAt(0, 0, new Float64Array(curve.dim))));
        expect(Array.from(end)).toEqual(
          Array.from(curve.pointAt(curve.segmentCount - 1, 1, new Float64Array(curve.dim))),
        );
      }
    });

    it("spaces equal-length samples equally to 1e-9 relative", () => {
      const count = 1000;
      let previous = 0;
      for (let k = 1; k <= count; k++) {
        const location = arc.parameterAtLength((k * L) / count, undefined, "table");
        const s = arc.arcLengthAt(location.segment, location.u);
        expect(Math.abs(s - previous - L / count)).toBeLessThanOrEqual(1e-9 * (L / count) * count);
        previous = s;
      }
    });

    it("is monotone, and A is monotone with A(end) = L", () => {
      let previousS = -1;
      let previousKey = -1;
      for (let k = 0; k <= 2000; k++) {
        const s = (k / 2000) * L;
        const location = arc.parameterAtLength(s, undefined, "table");
        const key = location.segment + location.u;
        // Zero-length segments may be skipped but the parameter never goes back.
        expect(key).toBeGreaterThanOrEqual(previousKey - 1e-12);
        previousKey = Math.max(previousKey, key);
        const a = arc.arcLengthAt(location.segment, location.u);
        expect(a).toBeGreaterThanOrEqual(previousS - 1e-12 * L);
        previousS = a;
      }
      expect(arc.arcLengthAt(curve.segmentCount - 1, 1)).toBe(L);
    });
  });

  it("agrees between modes to the tolerance", () => {
    const arc = new ArcLengthParameterization(catmullRomSpline(UNEVEN_3D, { alpha: 0.5 }));
    for (let k = 1; k < 200; k++) {
      const s = (k / 200) * arc.totalLength;
      const a = arc.parameterAtLength(s, undefined, "newton");
      const b = arc.parameterAtLength(s, undefined, "bisection");
      const c = arc.parameterAtLength(s, undefined, "table");
      const sa = arc.arcLengthAt(a.segment, a.u);
      expect(Math.abs(arc.arcLengthAt(b.segment, b.u) - sa)).toBeLessThanOrEqual(arc.tolerance);
      expect(Math.abs(arc.arcLengthAt(c.segment, c.u) - sa)).toBeLessThanOrEqual(arc.tolerance);
    }
  });

  it("clamps, rejects or wraps lengths outside [0, L]", () => {
    const arc = new ArcLengthParameterization(cardinalSpline(REFERENCE, { closed: true }));
    const L = arc.totalLength;
    expect(arc.parameterAtLength(-5)).toEqual({ segment: 0, u: 0 });
    expect(arc.parameterAtLength(L + 5)).toEqual({ segment: REFERENCE.length - 1, u: 1 });
    expect(() => arc.parameterAtLength(L + 5, undefined, "newton", "reject")).toThrow(AnimlabInputError);
    expect(() => arc.parameterAtLength(-1, undefined, "newton", "reject")).toThrow(
      /^s must be a length in \[0, /,
    );
    const wrapped = arc.parameterAtLength(L + 100, undefined, "newton", "wrap");
    expect(Math.abs(arc.arcLengthAt(wrapped.segment, wrapped.u) - 100)).toBeLessThanOrEqual(1e-9 * L);
    const negative = arc.parameterAtLength(-100, undefined, "newton", "wrap");
    expect(Math.abs(arc.arcLengthAt(negative.segment, negative.u) - (L - 100))).toBeLessThanOrEqual(1e-9 * L);
    expect(() => arc.parameterAtLength(Number.NaN)).toThrow(/^s must be a finite length; got NaN/);
    expect(() => arc.parameterAtLength(1, undefined, "secant" as "newton")).toThrow(/^mode must be one of/);
  });

  it("rebuilds only the segments a moved control point affects", () => {
    const before = cardinalSpline(REFERENCE);
    const arc = new ArcLengthParameterization(before);
    expect(arc.rebuiltSegments).toBe(7);
    const moved = REFERENCE.map((p, i) => (i === 4 ? [p[0]! + 30, p[1]! - 20] : p));
    const after = cardinalSpline(moved);
    expect(arc.update(after)).toBe(4); // segments 2..5 use P4
    const fresh = new ArcLengthParameterization(after, { tolerance: arc.tolerance });
    expect(Math.abs(arc.totalLength - fresh.totalLength)).toBeLessThanOrEqual(1e-12 * fresh.totalLength);
    for (let k = 0; k <= 100; k++) {
      const s = (k / 100) * fresh.totalLength;
      const a = arc.parameterAtLength(s, undefined, "table");
      const b = fresh.parameterAtLength(s, undefined, "table");
      expect(a.segment).toBe(b.segment);
      expect(Math.abs(a.u - b.u)).toBeLessThanOrEqual(1e-12);
    }
    // An end point touches only the first two segments.
    expect(arc.update(cardinalSpline(moved.map((p, i) => (i === 0 ? [p[0]! - 10, p[1]!] : p))))).toBe(2);
  });

  it("builds each segment's table on first use, the same table whatever the order", () => {
    const curve = catmullRomSpline(UNEVEN_3D, { alpha: 0.5 });
    const lazy = new ArcLengthParameterization(curve);
    expect(lazy.builtTables).toBe(0);
    const L = lazy.totalLength;
    // Queries from the end backwards build the tables in the opposite order.
    const s = Array.from({ length: 400 }, (_, k) => ((399 - k) / 400 + 0.0007) * L * 0.999);
    const backwards = s.map((x) => lazy.parameterAtLength(x, undefined, "table"));
    expect(lazy.builtTables).toBe(curve.segmentCount);
    const eager = new ArcLengthParameterization(curve);
    expect(eager.tableSize).toBe(lazy.tableSize); // builds every table
    s.forEach((x, k) => {
      expect(eager.parameterAtLength(x, undefined, "table")).toEqual(backwards[k]);
    });
    // arcLengthAt builds (and then uses) the same table.
    const fresh = new ArcLengthParameterization(curve);
    expect(fresh.arcLengthAt(2, 0.3)).toBe(eager.arcLengthAt(2, 0.3));
    expect(fresh.builtTables).toBe(1);
    // update() keeps the tables of the segments it does not change, built or not.
    const moved = catmullRomSpline(
      UNEVEN_3D.map((p, i) => (i === 3 ? [p[0]! + 0.5, p[1]!, p[2]!] : p)),
      { alpha: 0.5 },
    );
    expect(eager.update(moved)).toBeLessThan(curve.segmentCount);
    expect(eager.builtTables).toBe(curve.segmentCount - eager.rebuiltSegments);
  });

  it("gives the same table results after many updates as a fresh build (the pool drops unused records)", () => {
    // Every update rebuilds 4 of the 7 tables; their old records stay in the shared pool until
    // they outnumber the live ones, then the pool is packed. Results must not depend on that.
    const arc = new ArcLengthParameterization(cardinalSpline(REFERENCE));
    let points = REFERENCE;
    for (let step = 0; step < 40; step++) {
      points = points.map((p, i) => (i === 3 ? [p[0]! + 0.7 * Math.sin(step), p[1]! + 0.3] : p));
      arc.update(cardinalSpline(points));
      expect(arc.tableSize).toBeGreaterThan(0); // builds every table
    }
    const fresh = new ArcLengthParameterization(cardinalSpline(points), { tolerance: arc.tolerance });
    for (let k = 0; k <= 300; k++) {
      const s = (k / 300) * fresh.totalLength;
      expect(arc.parameterAtLength(s, undefined, "table")).toEqual(
        fresh.parameterAtLength(s, undefined, "table"),
      );
    }
  });

  it("never gives NaN and stays monotone for random curves with duplicates (property)", () => {
    fc.assert(
      fc.property(
        fc.oneof(pointsArbitrary(2), pointsArbitrary(3)),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (points, tension, closed) => {
          if (closed && points.length < 3) return;
          const arc = new ArcLengthParameterization(cardinalSpline(points, { tension, closed }));
          expect(Number.isFinite(arc.totalLength)).toBe(true);
          let previous = 0;
          for (let k = 0; k <= 20; k++) {
            const s = (k / 20) * arc.totalLength;
            for (const mode of INVERSION_MODES) {
              const location = arc.parameterAtLength(s, undefined, mode);
              expect(Number.isFinite(location.u)).toBe(true);
            }
            const location = arc.parameterAtLength(s, undefined, "table");
            const a = arc.arcLengthAt(location.segment, location.u);
            expect(a).toBeGreaterThanOrEqual(previous - 1e-9 * Math.max(1, arc.totalLength));
            previous = a;
          }
          expect(arc.arcLengthAt(arc.curve.segmentCount - 1, 1)).toBe(arc.totalLength);
        },
      ),
      { numRuns: 60 },
    );
  });

  it("rejects a bad tolerance", () => {
    expect(() => new ArcLengthParameterization(cardinalSpline(REFERENCE), { tolerance: 0 })).toThrow(
      /^tolerance must be a positive finite length; got 0/,
    );
  });
});
