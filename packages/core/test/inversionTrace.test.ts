import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  ArcLengthParameterization,
  arcLengthSamples,
  cardinalSpline,
  catmullRomSpline,
  INVERSION_MODES,
  traceInversion,
} from "../src/index.js";
import { REFERENCE, UNEVEN_3D } from "./testCurves.js";

/** Coincident points and a cusp: zero-length segments and speed zeros inside a segment. */
const DEGENERATE = [
  [0, 0],
  [0, 0],
  [10, 0],
  [10, 0],
  [0, 5],
  [20, 5],
];

const curves = {
  reference: new ArcLengthParameterization(cardinalSpline(REFERENCE, { tension: 0.5 })),
  centripetal3d: new ArcLengthParameterization(catmullRomSpline(UNEVEN_3D.slice(0, 5), { alpha: 0.5 })),
  degenerate: new ArcLengthParameterization(cardinalSpline(DEGENERATE, { tension: 1 })),
};

describe("traceInversion", () => {
  for (const [name, arc] of Object.entries(curves)) {
    for (const mode of INVERSION_MODES) {
      it(`ends exactly where parameterAtLength does (${name}, ${mode})`, () => {
        const L = arc.totalLength;
        fc.assert(
          fc.property(fc.double({ min: -0.1 * L, max: 1.1 * L, noNaN: true }), (s) => {
            const trace = traceInversion(arc, s, mode);
            const real = arc.parameterAtLength(s, undefined, mode);
            expect(trace.segment).toBe(real.segment);
            expect(Object.is(trace.u, real.u)).toBe(true);
            expect(trace.s).toBe(Math.min(L, Math.max(0, s)));
            // The trace's last iterate is the result, and its A hits s to the tolerance.
            if (trace.steps.length > 0) expect(trace.steps[trace.steps.length - 1]!.u).toBe(trace.u);
            expect(Math.abs(trace.finalResidual)).toBeLessThanOrEqual(trace.tolerance);
            expect(trace.finalResidual).toBe(arc.arcLengthAt(trace.segment, trace.u) - trace.s);
          }),
          { numRuns: 150 },
        );
      });
    }
  }

  it("lists Newton steps converging quadratically on the reference curve", () => {
    const arc = curves.reference;
    const s = 0.37 * arc.totalLength;
    const trace = traceInversion(arc, s, "newton");
    expect(trace.steps[0]!.kind).toBe("start");
    expect(trace.steps.slice(1).every((step) => step.kind !== "bisection")).toBe(true);
    expect(trace.steps.length).toBeGreaterThanOrEqual(2);
    expect(trace.steps.length).toBeLessThanOrEqual(8);
    // Each residual is the solver's A(u_k) − s: check it against the public A to the tolerance.
    for (const step of trace.steps) {
      expect(Math.abs(arc.arcLengthAt(trace.segment, step.u) - s - step.residual)).toBeLessThanOrEqual(
        arc.tolerance,
      );
    }
    const residuals = trace.steps.map((step) => Math.abs(step.residual));
    for (let k = 1; k < residuals.length; k++) expect(residuals[k]!).toBeLessThan(residuals[k - 1]!);
  });

  it("bisection halves the bracket each step: u_k on the dyadic grid", () => {
    const arc = curves.reference;
    const trace = traceInversion(arc, 0.61 * arc.totalLength, "bisection");
    expect(trace.steps[0]!.u).toBe(0.5);
    trace.steps.forEach((step, k) => {
      expect(step.kind).toBe("bisection");
      expect(step.u * 2 ** (k + 1)).toBe(Math.round(step.u * 2 ** (k + 1)));
    });
    expect(trace.steps.length).toBeGreaterThan(20);
  });

  it("table mode: the Hermite model, then one Newton correction", () => {
    const arc = curves.reference;
    const trace = traceInversion(arc, 0.5 * arc.totalLength, "table");
    expect(trace.steps.map((step) => step.kind)).toEqual(["table", "correction"]);
    expect(Math.abs(trace.steps[1]!.residual)).toBeLessThan(Math.abs(trace.steps[0]!.residual) + 1e-15);
  });

  it("has no steps at the ends", () => {
    const arc = curves.reference;
    expect(traceInversion(arc, 0).steps).toEqual([]);
    const end = traceInversion(arc, arc.totalLength * 2, "bisection");
    expect(end.steps).toEqual([]);
    expect(end.u).toBe(1);
    expect(end.finalResidual).toBe(0);
  });

  it("refuses a non-finite s and an unknown mode, naming them", () => {
    expect(() => traceInversion(curves.reference, Number.NaN)).toThrow(AnimlabInputError);
    expect(() => traceInversion(curves.reference, Number.NaN)).toThrow(/\bs\b/);
    expect(() => traceInversion(curves.reference, 1, "secant" as never)).toThrow(/mode/);
  });
});

describe("arcLengthSamples", () => {
  it("is A against U = i + u, exactly the cumulative lengths at the knots", () => {
    const arc = curves.reference;
    const pairs = arcLengthSamples(arc, 4);
    const n = arc.curve.segmentCount;
    expect(pairs.length).toBe((4 * n + 1) * 2);
    for (let i = 0; i <= n; i++) {
      expect(pairs[8 * i]).toBe(i);
      expect(pairs[8 * i + 1]).toBe(arc.cumulativeLengths[i]);
    }
    expect(pairs[3]).toBe(arc.arcLengthAt(0, 0.25));
    for (let k = 3; k < pairs.length; k += 2) expect(pairs[k]!).toBeGreaterThanOrEqual(pairs[k - 2]!);
  });

  it("refuses a bad sample count", () => {
    expect(() => arcLengthSamples(curves.reference, 0)).toThrow(/perSegment/);
    expect(() => arcLengthSamples(curves.reference, 2.5)).toThrow(/perSegment/);
  });
});
