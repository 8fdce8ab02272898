import { describe, expect, it } from "vitest";
import { gridLines, niceStepAtLeast, pinchView, snapToGrid, toScene, toView } from "../src/index.js";

describe("pinchView", () => {
  const view = { scale: 1.5, offsetX: 40, offsetY: 300 };

  it("spreading the fingers ×2 doubles the scale and keeps the scene point under the midpoint", () => {
    const start = [
      [100, 200],
      [200, 200],
    ] as const;
    const now = [
      [50, 200],
      [250, 200],
    ] as const;
    const after = pinchView(view, start, now);
    expect(after.scale).toBe(3);
    const before = toScene(view, 150, 200);
    const under = toView(after, before[0]!, before[1]!);
    expect(under[0]).toBeCloseTo(150, 12);
    expect(under[1]).toBeCloseTo(200, 12);
    // Points move away from the midpoint by the ratio: a finger's scene point stays under it.
    const finger = toScene(view, 100, 200);
    expect(toView(after, finger[0]!, finger[1]!)[0]).toBeCloseTo(50, 12);
  });

  it("moving both fingers by d (same distance) pans by d at the same scale", () => {
    const after = pinchView(
      view,
      [
        [10, 20],
        [60, 80],
      ],
      [
        [35, -10],
        [85, 50],
      ],
    );
    expect(after.scale).toBe(view.scale);
    expect(after.offsetX).toBeCloseTo(view.offsetX + 25, 12);
    expect(after.offsetY).toBeCloseTo(view.offsetY - 30, 12);
  });

  it("a zoom about a midpoint that also moves maps the start midpoint's scene point to the new one", () => {
    const start = [
      [120, 90],
      [180, 170],
    ] as const;
    const now = [
      [20, 40],
      [140, 200],
    ] as const; // distance 100 → 200, midpoint (150, 130) → (80, 120)
    const after = pinchView(view, start, now);
    expect(after.scale).toBeCloseTo(3, 12);
    const q = toScene(view, 150, 130);
    const p = toView(after, q[0]!, q[1]!);
    expect(p[0]).toBeCloseTo(80, 12);
    expect(p[1]).toBeCloseTo(120, 12);
  });

  it("fingers that started at one place only pan", () => {
    const after = pinchView(
      view,
      [
        [5, 5],
        [5, 5],
      ],
      [
        [15, 5],
        [25, 5],
      ],
    );
    expect(after.scale).toBe(view.scale);
    expect(after.offsetX).toBeCloseTo(view.offsetX + 15, 12);
  });
});

describe("niceStepAtLeast", () => {
  it("gives the smallest of 1, 2, 5 × 10^k not below the value", () => {
    expect(niceStepAtLeast(1)).toBe(1);
    expect(niceStepAtLeast(1.2)).toBe(2);
    expect(niceStepAtLeast(3)).toBe(5);
    expect(niceStepAtLeast(7)).toBe(10);
    expect(niceStepAtLeast(1000)).toBe(1000);
    expect(niceStepAtLeast(0.03)).toBeCloseTo(0.05, 15);
    expect(() => niceStepAtLeast(0)).toThrow(RangeError);
  });
});

describe("snapToGrid", () => {
  it("rounds to the nearest multiple of the step, written with the step's decimals", () => {
    expect(snapToGrid(347.2, 20)).toBe(340);
    expect(snapToGrid(350, 20)).toBe(360); // half rounds up (Math.round)
    expect(snapToGrid(-31, 20)).toBe(-40);
    expect(snapToGrid(0.29, 0.1)).toBe(0.3);
    expect(snapToGrid(1.13, 0.25)).toBe(1.25);
    expect(Object.is(snapToGrid(-0.2, 1), 0)).toBe(true);
    expect(() => snapToGrid(1, 0)).toThrow(RangeError);
  });
});

describe("gridLines", () => {
  it("draws every multiple of the step inside the range, with labels at a nice multiple", () => {
    const grid = gridLines({ minX: -15, maxX: 105, minY: 0, maxY: 60 }, 20);
    expect(grid.step).toBe(20);
    expect(grid.xs).toEqual([0, 20, 40, 60, 80, 100]);
    expect(grid.ys).toEqual([0, 20, 40, 60]);
    expect(grid.labelStep).toBe(20); // 120 / 20 = 6 lines ≤ 8 labels
  });

  it("coarsens to step × (1, 2, 5, 10 …) when the step would draw too many lines", () => {
    const grid = gridLines({ minX: 0, maxX: 10000, minY: 0, maxY: 100 }, 10, 80, 8);
    // 1000 lines of 10 → 10 · niceStepAtLeast(12.5) = 200: 51 lines.
    expect(grid.step).toBe(200);
    expect(grid.xs.length).toBe(51);
    expect(grid.xs.every((x) => x % 10 === 0)).toBe(true);
    expect(grid.labelStep).toBe(2000); // 10 · niceStepAtLeast(125)
  });

  it("keeps decimal steps exact", () => {
    const grid = gridLines({ minX: 0, maxX: 0.5, minY: 0.05, maxY: 0.35 }, 0.1);
    expect(grid.xs).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5]);
    expect(grid.ys).toEqual([0.1, 0.2, 0.3]);
  });
});
