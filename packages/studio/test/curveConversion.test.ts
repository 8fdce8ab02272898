import { buildPathCurve, type CurveSpec, type PathSpec, sampleCurve } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { cardinalEquivalentTau, convertCurve } from "../src/state/curveConversion.js";

const path = (curve: CurveSpec): PathSpec => ({
  dimension: 2,
  points: [
    [0, 0],
    [3, 5],
    [7, 4],
    [9, -2],
    [14, 1],
  ],
  curve,
  grain: 8,
  closed: false,
  endpoints: "duplicate",
});

const samples = (curve: CurveSpec) => Array.from(sampleCurve(buildPathCurve(path(curve)), 8).coords);

describe("curve type conversion", () => {
  it.each([0, 0.25, 0.5, 0.8, 1])("Cardinal tau = %s -> Kochanek-Bartels keeps the same curve", (tau) => {
    const cardinal: CurveSpec = { type: "cardinal", tension: tau };
    const kb = convertCurve(cardinal, "kochanek-bartels");
    expect(kb).toEqual({ type: "kochanek-bartels", tension: 1 - 2 * tau, continuity: 0, bias: 0 });
    const a = samples(cardinal);
    const b = samples(kb);
    for (let i = 0; i < a.length; i++) expect(b[i]).toBeCloseTo(a[i]!, 12);
    expect(convertCurve(kb, "cardinal")).toEqual({ type: "cardinal", tension: tau });
  });

  it("uniform Catmull-Rom is Cardinal tau = 0.5, both ways", () => {
    expect(cardinalEquivalentTau({ type: "catmull-rom", alpha: 0 })).toBe(0.5);
    expect(cardinalEquivalentTau({ type: "catmull-rom", alpha: 0.5 })).toBeUndefined();
    expect(convertCurve({ type: "cardinal", tension: 0.5 }, "catmull-rom")).toEqual({
      type: "catmull-rom",
      alpha: 0,
    });
    const a = samples({ type: "cardinal", tension: 0.5 });
    const b = samples({ type: "catmull-rom", alpha: 0 });
    for (let i = 0; i < a.length; i++) expect(b[i]).toBeCloseTo(a[i]!, 12);
  });

  it("Kochanek-Bartels with continuity, bias or mixed keys has no Cardinal equivalent", () => {
    expect(
      cardinalEquivalentTau({ type: "kochanek-bartels", tension: 0, continuity: 0.3, bias: 0 }),
    ).toBeUndefined();
    expect(
      cardinalEquivalentTau({
        type: "kochanek-bartels",
        tension: 0,
        continuity: 0,
        bias: 0,
        keys: [
          { tension: 0, continuity: 0, bias: 0 },
          { tension: 0.5, continuity: 0, bias: 0 },
        ],
      }),
    ).toBeUndefined();
    expect(
      cardinalEquivalentTau({
        type: "kochanek-bartels",
        tension: 0.9,
        continuity: 0,
        bias: 0,
        keys: [
          { tension: 0.5, continuity: 0, bias: 0 },
          { tension: 0.5, continuity: 0, bias: 0 },
        ],
      }),
    ).toBe(0.25);
  });
});
