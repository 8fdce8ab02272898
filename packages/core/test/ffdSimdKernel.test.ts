import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { QuadraticSimdBinding, quadraticSimdAvailable } from "../src/ffd/wasm/quadraticKernel.js";
import {
  emptyBounds,
  FreeFormDeformation,
  growBounds,
  type Lattice,
  type OutsidePolicy,
} from "../src/index.js";

// The WebAssembly SIMD kernel of the 3 x 3 x 3 Bernstein lattice (src/ffd/wasm) against the
// JavaScript loop it replaces: the same operations in the same order, so equal bit for bit.

/** The unit cube as a 3 x 3 x 3 lattice. */
const UNIT_CUBE: Lattice = { origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1], l: 2, m: 2, n: 2 };

const coordinate = fc.double({ min: -3, max: 3, noNaN: true });
const vector = fc.tuple(coordinate, coordinate, coordinate);

/** A parallelepiped far from degenerate: a random box with a small random shear. */
const latticeArbitrary = fc
  .record({
    origin: vector,
    size: fc.tuple(
      fc.double({ min: 0.2, max: 4, noNaN: true }),
      fc.double({ min: 0.2, max: 4, noNaN: true }),
      fc.double({ min: 0.2, max: 4, noNaN: true }),
    ),
    shear: fc.tuple(
      fc.double({ min: -0.3, max: 0.3, noNaN: true }),
      fc.double({ min: -0.3, max: 0.3, noNaN: true }),
    ),
  })
  .map(
    ({ origin, size: [a, b, c], shear: [p, q] }): Lattice => ({
      origin,
      s: [a, 0, 0],
      t: [p * b, b, 0],
      u: [0, q * c, c],
      l: 2,
      m: 2,
      n: 2,
    }),
  );

/** Points in and around the lattice's bounding region (some outside, for the policies). */
function points(lattice: Lattice, count: number, seed: number): Float64Array {
  let state = seed >>> 0 || 1;
  const random = () => {
    state ^= state << 13;
    state ^= state >>> 17;
    state ^= state << 5;
    return (state >>> 0) / 4294967296;
  };
  const out = new Float64Array(3 * count);
  for (let v = 0; v < count; v++) {
    const [s, t, u] = [random() * 1.6 - 0.3, random() * 1.6 - 0.3, random() * 1.6 - 0.3];
    for (let a = 0; a < 3; a++)
      out[3 * v + a] = lattice.origin[a]! + s * lattice.s[a]! + t * lattice.t[a]! + u * lattice.u[a]!;
  }
  // A vertex exactly on a face and one exactly at a corner.
  if (count > 2) {
    for (let a = 0; a < 3; a++) {
      out[a] = lattice.origin[a]! + lattice.s[a]! + 0.5 * lattice.t[a]!;
      out[3 + a] = lattice.origin[a]!;
    }
  }
  return out;
}

function pair(lattice: Lattice, outside: OutsidePolicy, moves: number[]) {
  const simd = new FreeFormDeformation(lattice, { outside, falloff: 0.2 });
  const scalar = new FreeFormDeformation(lattice, { outside, falloff: 0.2, simd: false });
  const moved = Float64Array.from(simd.controlPoints, (value, i) => value + moves[i % moves.length]!);
  simd.setControlPoints(moved);
  scalar.setControlPoints(moved);
  return { simd, scalar };
}

/** Indices where two arrays differ as values (Object.is: -0 and NaN count). */
function differences(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) out.push(i);
  return out;
}

describe("WebAssembly SIMD kernel of the 3 x 3 x 3 lattice", () => {
  it("runs in this engine (Node 20's V8 has WebAssembly SIMD)", () => {
    expect(quadraticSimdAvailable()).toBe(true);
    const lattice = UNIT_CUBE;
    expect(new FreeFormDeformation(lattice).kernel).toBe("wasm-simd");
    expect(new FreeFormDeformation(lattice, { simd: false }).kernel).toBe("javascript");
    // Other lattices run the power-form kernel (ffdPowerKernel.test.ts), not this one.
    expect(new FreeFormDeformation({ ...lattice, n: 3 }).evaluation).toBe("power");
    expect(new FreeFormDeformation(lattice, { basis: "bspline" }).evaluation).toBe("power");
  });

  it("equals the JavaScript loop bit for bit: random lattices, moves, policies, ranges, f32 and f64", () => {
    fc.assert(
      fc.property(
        latticeArbitrary,
        fc.constantFrom<OutsidePolicy>("unchanged", "clamp", "falloff"),
        fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 1, maxLength: 81 }),
        fc.integer({ min: 0, max: 200 }),
        fc.integer({ min: 1, max: 2 ** 31 - 1 }),
        fc.tuple(fc.nat(), fc.nat()),
        (lattice, outside, moves, count, seed, [p, q]) => {
          const { simd, scalar } = pair(lattice, outside, moves);
          const binding = simd.bind(points(lattice, count, seed));
          const first = count === 0 ? 0 : p % (count + 1);
          const last = first + (count === 0 ? 0 : q % (count - first + 1));
          for (const Out of [Float64Array, Float32Array]) {
            const a = new Out(3 * count).fill(Number.NaN);
            const b = new Out(3 * count).fill(Number.NaN);
            const boundsA = emptyBounds();
            const boundsB = emptyBounds();
            simd.deform(binding, a, first, last, boundsA);
            scalar.deform(binding, b, first, last, boundsB);
            expect(differences(a, b)).toEqual([]);
            // The kernel's bounds (same pass, f64 rounded once) are a pass over what it wrote.
            expect(Array.from(boundsA)).toEqual(Array.from(growBounds(a, first, last, emptyBounds())));
            expect(Array.from(boundsA)).toEqual(Array.from(boundsB));
            // Only [first, last) is written.
            for (let i = 0; i < 3 * count; i++) {
              if (i < 3 * first || i >= 3 * last) expect(a[i]).toBeNaN();
              else expect(Number.isFinite(a[i]!)).toBe(true);
            }
          }
        },
      ),
      { numRuns: 150 },
    );
  });

  it("agrees with the direct Bernstein sum to 1e-12 on 10,001 vertices (odd: the scalar tail runs)", () => {
    const lattice: Lattice = {
      origin: [-1, 0.5, 2],
      s: [2, 0.3, 0],
      t: [0, 1.5, -0.2],
      u: [0.1, 0, 3],
      l: 2,
      m: 2,
      n: 2,
    };
    const { simd } = pair(lattice, "falloff", [0.3, -0.7, 0.25, 1.1, -0.05, 0.6, -0.9]);
    const binding = simd.bind(points(lattice, 10_001, 7));
    const fast = simd.deform(binding, new Float64Array(3 * binding.count));
    const direct = simd.deformDirect(binding, new Float64Array(3 * binding.count));
    let worst = 0;
    for (let i = 0; i < fast.length; i++)
      worst = Math.max(worst, Math.abs(fast[i]! - direct[i]!) / Math.max(1, Math.abs(direct[i]!)));
    expect(worst).toBeLessThan(1e-12);
    // Outside vertices with the falloff weight 0 are exactly where they were.
    for (let v = 0; v < binding.count; v++) {
      if (binding.influence[v] !== 0) continue;
      for (let a = 0; a < 3; a++) expect(fast[3 * v + a]).toBe(binding.rest[3 * v + a]);
    }
  });

  it("keeps each binding's copy apart (two meshes evaluated in turn) and follows control-point moves", () => {
    const lattice = UNIT_CUBE;
    const ffd = new FreeFormDeformation(lattice);
    const reference = new FreeFormDeformation(lattice, { simd: false });
    const one = ffd.bind(points(lattice, 33, 1));
    const two = ffd.bind(points(lattice, 64, 2));
    for (let step = 0; step < 4; step++) {
      ffd.moveControlPoint(13, 0.1 * step, -0.05, 0.2);
      reference.moveControlPoint(13, 0.1 * step, -0.05, 0.2);
      for (const binding of [one, two, one]) {
        const a = ffd.deform(binding, new Float32Array(3 * binding.count));
        const b = reference.deform(binding, new Float32Array(3 * binding.count));
        expect(differences(a, b)).toEqual([]);
      }
    }
    // The centre control point moved by (0.6, -0.2, 0.8) in total moves the centre vertex by
    // B_111(1/2, 1/2, 1/2) = (1/2)^3 times that.
    const centre = ffd.bind([0.5, 0.5, 0.5]);
    const moved = ffd.deform(centre, new Float64Array(3));
    expect(moved[0]).toBeCloseTo(0.5 + 0.125 * 0.6, 14);
    expect(moved[1]).toBeCloseTo(0.5 - 0.125 * 0.2, 14);
    expect(moved[2]).toBeCloseTo(0.5 + 0.125 * 0.8, 14);
  });

  it("handles an empty binding and an empty range", () => {
    const lattice = UNIT_CUBE;
    const ffd = new FreeFormDeformation(lattice);
    const empty = ffd.bind([]);
    expect(ffd.deform(empty, new Float64Array(0))).toHaveLength(0);
    const three = ffd.bind(points(lattice, 3, 3));
    const out = new Float64Array(9).fill(7);
    ffd.deform(three, out, 2, 2);
    expect(Array.from(out)).toEqual(new Array(9).fill(7));
  });

  it("leaves a binding too large for its memory (over 4 GiB at ~80 bytes a vertex) to the JavaScript loop", () => {
    const ffd = new FreeFormDeformation(UNIT_CUBE);
    const empty = new Float64Array(0);
    const huge = {
      count: 60_000_000,
      rest: empty,
      local: empty,
      weightsS: empty,
      weightsT: empty,
      weightsU: empty,
      influence: empty,
    };
    expect(QuadraticSimdBinding.of(huge)).toBeNull();
    // deform then runs the loop (here on an empty range: nothing to read).
    expect(ffd.deform(huge, new Float64Array(0), 0, 0)).toHaveLength(0);
    // A normal binding still gets its copy.
    expect(QuadraticSimdBinding.of(ffd.bind([0.5, 0.5, 0.5]))).not.toBeNull();
  });

  it("is generated from the script's current text (scripts/build-ffd-kernel.mjs --check)", () => {
    const script = fileURLToPath(new URL("../../../scripts/build-ffd-kernel.mjs", import.meta.url));
    const run = spawnSync(process.execPath, [script, "--check"], { encoding: "utf8" });
    expect(run.stderr).toBe("");
    expect(run.status).toBe(0);
  });
});
