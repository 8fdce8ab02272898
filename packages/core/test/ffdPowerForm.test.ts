import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { MAX_POWER_FORM_DEGREE } from "../src/ffd/freeFormDeformation.js";
import {
  type AxisPowerBasis,
  bernsteinAxisPowerBasis,
  bsplineAxisPowerBasis,
  spanOf,
} from "../src/ffd/powerBasis.js";
import {
  bernsteinWeights,
  bsplineWeights,
  FreeFormDeformation,
  fitLattice,
  type Lattice,
} from "../src/index.js";

/** The weights of every control plane at x from a piecewise power basis (Horner per plane). */
function powerWeights(basis: AxisPowerBasis, planes: number, x: number): Float64Array {
  const out = new Float64Array(planes);
  const sigma = spanOf(basis.spans, x);
  const y = x * basis.spans - sigma;
  const size = basis.degree + 1;
  for (let i = 0; i < size; i++) {
    let value = 0;
    for (let a = basis.degree; a >= 0; a--)
      value = value * y + basis.matrices[(sigma * size + i) * size + a]!;
    out[basis.first[sigma]! + i] = value;
  }
  return out;
}

const unit = fc.double({ min: 0, max: 1, noNaN: true });

describe("piecewise power form of the per-axis bases", () => {
  it("reproduces the Bernstein weights (de Casteljau) on 1 to 4 spans, degrees 1 to 16, to 1e-13", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 16 }), fc.integer({ min: 1, max: 4 }), unit, (d, spans, x) => {
        const reference = new Float64Array(d + 1);
        bernsteinWeights(d, x, reference);
        const power = powerWeights(bernsteinAxisPowerBasis(d, spans), d + 1, x);
        // One span of high degree is ill-conditioned (row sums 3^d): only K >= d/2 is used.
        const tolerance = spans === 1 && d > 4 ? 3 ** d * 1e-16 : 1e-13;
        for (let i = 0; i <= d; i++) expect(Math.abs(power[i]! - reference[i]!)).toBeLessThan(tolerance);
      }),
    );
  });

  it("reproduces the clamped cubic B-spline weights (Cox-de Boor) span by span, knots and ends included", () => {
    for (const d of [3, 4, 5, 7, 10, 16]) {
      const p = Math.min(3, d);
      const basis = bsplineAxisPowerBasis(d, p);
      expect(basis.spans).toBe(d + 1 - p);
      const knots = Array.from({ length: basis.spans + 1 }, (_, i) => i / basis.spans);
      for (const x of [...knots, 0.1234, 0.5, 0.987654321, 1e-12, 1 - 1e-12]) {
        const reference = new Float64Array(d + 1);
        bsplineWeights(d, x, reference);
        const power = powerWeights(basis, d + 1, x);
        for (let i = 0; i <= d; i++) expect(Math.abs(power[i]! - reference[i]!)).toBeLessThan(1e-14);
      }
    }
  });

  it("puts x = 1 in the last span and each knot at the start of its span", () => {
    expect(spanOf(4, 1)).toBe(3);
    expect(spanOf(4, 0)).toBe(0);
    expect(spanOf(4, 0.25)).toBe(1);
    expect(spanOf(1, 1)).toBe(0);
  });
});

/** Random points in and around the lattice's box, a fifth of them on its faces. */
function cloud(lattice: Lattice, seed: number, count: number): Float64Array {
  let x = seed >>> 0 || 1;
  const next = () => {
    x = (x * 1664525 + 1013904223) >>> 0;
    return x / 4294967296;
  };
  const out = new Float64Array(3 * count);
  for (let v = 0; v < count; v++) {
    const local = [next() * 1.4 - 0.2, next() * 1.4 - 0.2, next() * 1.4 - 0.2];
    if (v % 5 === 0) local[v % 3] = v % 2; // exactly on a face
    for (let a = 0; a < 3; a++)
      out[3 * v + a] =
        lattice.origin[a]! +
        local[0]! * lattice.s[a]! +
        local[1]! * lattice.t[a]! +
        local[2]! * lattice.u[a]!;
  }
  return out;
}

describe("deform in piecewise power form agrees with the direct sum", () => {
  const divisions = fc.integer({ min: 1, max: 9 });
  it("for random lattice sizes, bases, outside policies and control points, to 1e-12 relative", () => {
    fc.assert(
      fc.property(
        fc.tuple(divisions, divisions, divisions),
        fc.constantFrom("bernstein" as const, "bspline" as const),
        fc.constantFrom("unchanged" as const, "clamp" as const, "falloff" as const),
        fc.integer({ min: 1, max: 2 ** 31 - 1 }),
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        ([l, m, n], basis, outside, seed, scale) => {
          const box = [-1.5, 2, 0.5, 1, -3, 2.5];
          const lattice: Lattice = {
            origin: [box[0]! * scale, box[2]! * scale, box[4]! * scale],
            s: [3.5 * scale, 0.2 * scale, 0],
            t: [0.3 * scale, 0.5 * scale, 0.1 * scale],
            u: [0, -0.4 * scale, 5.5 * scale],
            l,
            m,
            n,
          };
          const ffd = new FreeFormDeformation(lattice, { basis, outside });
          expect(ffd.evaluation).toBe(
            basis === "bernstein" && l === 2 && m === 2 && n === 2 ? "quadratic" : "power",
          );
          const moved = Float64Array.from(ffd.controlPoints);
          let next = seed;
          let largest = 0;
          for (let c = 0; c < moved.length; c++) {
            next = (next * 48271) % 2147483647;
            const delta = ((next / 2147483647) * 2 - 1) * 0.3 * scale;
            moved[c] = moved[c]! + delta;
            largest = Math.max(largest, Math.abs(delta));
          }
          ffd.setControlPoints(moved);
          const positions = cloud(lattice, seed, 60);
          const binding = ffd.bind(positions);
          const fast = ffd.deform(binding, new Float64Array(positions.length));
          const direct = ffd.deformDirect(binding, new Float64Array(positions.length));
          for (let i = 0; i < positions.length; i++) {
            const size = Math.max(largest, Math.abs(direct[i]!));
            expect(Math.abs(fast[i]! - direct[i]!)).toBeLessThanOrEqual(1e-12 * size);
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it("uses the power form for 5 x 5 x 5 and up to degree 16, and the direct sum beyond", () => {
    const positions = Float64Array.of(0, 0, 0, 1, 1, 1);
    const ffd = (d: [number, number, number], basis: "bernstein" | "bspline" = "bernstein") =>
      new FreeFormDeformation(fitLattice(positions, d, 0), { basis });
    expect(ffd([2, 2, 2]).evaluation).toBe("quadratic");
    expect(ffd([4, 4, 4]).evaluation).toBe("power");
    expect(ffd([2, 4, 2]).evaluation).toBe("power");
    expect(ffd([MAX_POWER_FORM_DEGREE, 1, 1]).evaluation).toBe("power");
    expect(ffd([MAX_POWER_FORM_DEGREE + 1, 1, 1]).evaluation).toBe("direct");
    expect(ffd([16, 16, 16], "bspline").evaluation).toBe("power");
    // 17^3 coefficients on 8^3 span cells exceed the table limit: the direct sum.
    expect(ffd([16, 16, 16]).evaluation).toBe("direct");
  });

  it("leaves an undeformed lattice the identity and moves a point of the degree-16 axis exactly as the direct sum", () => {
    const positions = Float64Array.of(0.25, 0.5, 0.75, 0, 0, 0, 1, 1, 1, 0.5, 0.5, 0.5, 2, 0.5, 0.5);
    const lattice = fitLattice(Float64Array.of(0, 0, 0, 1, 1, 1), [16, 1, 2], 0);
    const ffd = new FreeFormDeformation(lattice);
    const binding = ffd.bind(positions);
    expect(Array.from(ffd.deform(binding, new Float64Array(15)))).toEqual(Array.from(positions));
    ffd.moveControlPoint(ffd.index(8, 1, 1), 0, 0, 1);
    const fast = ffd.deform(binding, new Float64Array(15));
    const direct = ffd.deformDirect(binding, new Float64Array(15));
    // b_8^16(1/2) = C(16, 8) / 2^16 at the centre, times b_1^1(1/2) b_1^2(1/2) = 1/2 * 1/2.
    expect(Math.abs(fast[11]! - 0.5 - (12870 / 65536) * 0.25)).toBeLessThan(1e-15);
    for (let i = 0; i < 15; i++) expect(Math.abs(fast[i]! - direct[i]!)).toBeLessThan(1e-15);
    // Outside, unchanged (the default): the fifth point does not move.
    expect(Array.from(fast.subarray(12, 15))).toEqual([2, 0.5, 0.5]);
  });
});
