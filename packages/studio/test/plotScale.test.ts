import { describe, expect, it } from "vitest";
import { LinearScale, niceRange, niceStep, polylinePoints, ticks } from "../src/motion/plotScale.js";

describe("plot scales", () => {
  it("maps values to pixels and back, vertical axes upside down", () => {
    const y = new LinearScale(0, 1, 200, 10);
    expect(y.map(0)).toBe(200);
    expect(y.map(1)).toBe(10);
    expect(y.map(0.5)).toBe(105);
    expect(y.invert(105)).toBeCloseTo(0.5, 12);
    expect(new LinearScale(2, 2, 0, 100).map(2)).toBe(50); // a flat domain sits mid-axis
  });

  it("chooses 1-2-5 steps and ranges rounded out to them, with zero included", () => {
    expect(niceStep(10, 4)).toBe(5);
    expect(niceStep(0.9, 4)).toBe(0.5);
    expect(niceStep(175, 2)).toBe(100);
    expect(niceRange([0, 174.6], 2)).toEqual({ min: 0, max: 200, step: 100 });
    expect(niceRange([-210, 140], 2)).toEqual({ min: -400, max: 200, step: 200 });
    // A constant series still gets an axis.
    expect(niceRange([0, 0, 0], 2).max).toBeGreaterThan(0);
    // Values within rounding of a tick do not open an interval.
    expect(niceRange([0, 1.0000000001], 2).max).toBe(1);
  });

  it("lists ticks without floating-point noise and writes polyline points at 0.01 px", () => {
    expect(ticks(0, 1, 0.1)).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]);
    expect(polylinePoints([0, 1.234567], [-0.001, 2])).toBe("0,0 1.23,2");
  });
});
