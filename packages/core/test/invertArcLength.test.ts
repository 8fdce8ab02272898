import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type InversionStep,
  invertByBisection,
  invertByNewton,
  type SegmentArcLength,
} from "../src/index.js";

/**
 * A(u) with a closed form: the parabola Q(u) = (u, u²), |Q′(u)| = √(1 + 4u²),
 * A(u) = (2u√(1 + 4u²) + asinh(2u)) / 4.
 */
const parabolaLength = (u: number) => (2 * u * Math.sqrt(1 + 4 * u * u) + Math.asinh(2 * u)) / 4;
const parabola: SegmentArcLength = {
  speed: (u) => Math.sqrt(1 + 4 * u * u),
  integral: (u0, u1) => parabolaLength(u1) - parabolaLength(u0),
};

describe("invertByNewton and invertByBisection (the course's A⁻¹(s))", () => {
  const total = parabolaLength(1);

  it("solve A(u) = s on the parabola to the stop tolerance, both methods (property)", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (fraction) => {
        const target = fraction * total;
        const newton = invertByNewton(parabola, target, 0, 1, 0, total, 1e-13);
        const bisection = invertByBisection(parabola, target, 1e-13);
        expect(Math.abs(parabolaLength(newton) - target)).toBeLessThanOrEqual(1e-13);
        expect(Math.abs(parabolaLength(bisection) - target)).toBeLessThanOrEqual(1e-13);
        expect(Math.abs(newton - bisection)).toBeLessThanOrEqual(1e-12);
      }),
    );
  });

  it("on a straight segment of speed 3, Newton lands on u = s / 3 exactly from its first guess", () => {
    const line: SegmentArcLength = { speed: () => 3, integral: (u0, u1) => 3 * (u1 - u0) };
    const steps: InversionStep[] = [];
    expect(invertByNewton(line, 1.5, 0, 1, 0, 3, 1e-12, steps)).toBe(0.5);
    // The first guess already solves it; the polish step is then a zero step.
    expect(steps).toEqual([
      { kind: "start", u: 0.5, residual: 0 },
      { kind: "polish", u: 0.5, residual: 0 },
    ]);
  });

  it("bisection visits the course's midpoints 1/2, 1/4 or 3/4, … and halves the bracket each step", () => {
    const steps: InversionStep[] = [];
    const u = invertByBisection(parabola, parabolaLength(0.3), 1e-12, steps);
    expect(steps[0]!.u).toBe(0.5);
    expect(steps[1]!.u).toBe(0.25);
    expect(steps[2]!.u).toBe(0.375);
    expect(steps.every((step) => step.kind === "bisection")).toBe(true);
    expect(Math.abs(u - 0.3)).toBeLessThan(1e-12);
    // One bit per step: about log2(1 / 1e-12) ≈ 40 midpoints.
    expect(steps.length).toBeGreaterThanOrEqual(36);
    expect(steps.length).toBeLessThanOrEqual(48);
  });

  it("Newton needs far fewer steps than bisection for the same stop", () => {
    const newtonSteps: InversionStep[] = [];
    const bisectionSteps: InversionStep[] = [];
    invertByNewton(parabola, parabolaLength(0.3), 0, 1, 0, total, 1e-12, newtonSteps);
    invertByBisection(parabola, parabolaLength(0.3), 1e-12, bisectionSteps);
    expect(newtonSteps.length).toBeLessThanOrEqual(7);
    expect(bisectionSteps.length).toBeGreaterThan(4 * newtonSteps.length);
  });

  it("a zero-length bracket returns its start", () => {
    expect(invertByNewton(parabola, 0.2, 0.4, 0.4, 0.7, 0.7, 1e-12)).toBe(0.4);
  });
});
