import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { powerSimdAvailable } from "../src/ffd/wasm/powerKernel.js";
import { type BasisKind, FreeFormDeformation, type Lattice, type OutsidePolicy } from "../src/index.js";

// The WebAssembly SIMD kernel of the piecewise power form (src/ffd/wasm/powerKernel.ts: every
// lattice but 3 x 3 x 3 Bernstein) against the JavaScript loop it replaces
// (evaluators/piecewisePowerForm.ts): the same operations in the same order, so equal bit for
// bit, for every degree along u (1 to 4 written out, Horner above), both bases, the outside
// policies, pairs in the same and in different span cells, odd ranges, f64 and f32 outputs.

/** Points in and around the lattice (some outside, for the policies), by a seeded xorshift. */
function pointsIn(lattice: Lattice, count: number, seed: number): Float64Array {
  let state = seed >>> 0 || 1;
  const random = () => {
    state ^= state << 13;
    state ^= state >>> 17;
    state ^= state << 5;
    return (state >>> 0) / 4294967296;
  };
  const out = new Float64Array(3 * count);
  for (let v = 0; v < count; v++) {
    // Every fourth vertex repeats its predecessor's cell neighbourhood (same-cell pairs).
    const [s, t, u] =
      v % 4 === 1
        ? [out[3 * v - 3]! * 0 + random() * 0.01 + 0.5, 0.5, 0.5]
        : [random() * 1.6 - 0.3, random() * 1.6 - 0.3, random() * 1.6 - 0.3];
    for (let a = 0; a < 3; a++) {
      out[3 * v + a] = lattice.origin[a]! + s * lattice.s[a]! + t * lattice.t[a]! + u * lattice.u[a]!;
    }
  }
  return out;
}

/** Both evaluations of one lattice, control points moved by a seeded pattern. */
function pair(lattice: Lattice, basis: BasisKind, outside: OutsidePolicy, seed: number) {
  const simd = new FreeFormDeformation(lattice, { basis, outside, simd: true });
  const loop = new FreeFormDeformation(lattice, { basis, outside, simd: false });
  const count = simd.controlPointCount;
  for (let c = 0; c < count; c++) {
    const dx = Math.sin(seed + 1.7 * c) * 0.3;
    const dy = Math.cos(seed * 0.3 + 2.1 * c) * 0.2;
    const dz = Math.sin(seed * 0.7 + 0.9 * c) * 0.25;
    simd.moveControlPoint(c, dx, dy, dz);
    loop.moveControlPoint(c, dx, dy, dz);
  }
  return { simd, loop };
}

const sameBits = (a: Float32Array | Float64Array, b: Float32Array | Float64Array) =>
  Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));

describe("the power-form SIMD kernel", () => {
  it("is available in this engine (Node's V8 has WebAssembly SIMD)", () => {
    expect(powerSimdAvailable()).toBe(true);
  });

  const cases: [string, [number, number, number], BasisKind][] = [
    ["4 x 4 x 4 Bernstein (the course's cube of cubics)", [3, 3, 3], "bernstein"],
    ["5 x 5 x 5 Bernstein (two spans a side)", [4, 4, 4], "bernstein"],
    ["2 x 3 x 6 Bernstein (degree 5 along u: the Horner loop)", [1, 2, 5], "bernstein"],
    ["3 x 5 x 3 Bernstein (the course's rod)", [2, 4, 2], "bernstein"],
    ["7 x 7 x 7 cubic B-spline", [6, 6, 6], "bspline"],
    ["4 x 3 x 2 B-spline (degrees 3, 2, 1)", [3, 2, 1], "bspline"],
  ];
  for (const [name, [l, m, n], basis] of cases) {
    it(`${name}: equal to the JavaScript loop bit for bit (f64 and f32, every outside policy)`, () => {
      const lattice: Lattice = {
        origin: [-1, 0.5, 2],
        s: [2, 0, 0.1],
        t: [0.2, 1.5, 0],
        u: [0, 0.3, 3],
        l,
        m,
        n,
      };
      for (const outside of ["unchanged", "clamp", "falloff"] as const) {
        const { simd, loop } = pair(lattice, basis, outside, l + 3 * m + 7 * n);
        expect(simd.evaluation).toBe("power");
        expect(simd.kernel).toBe("wasm-simd");
        expect(loop.kernel).toBe("javascript");
        const positions = pointsIn(lattice, 1001, 7 * l + n);
        const bound = simd.bind(positions);
        const boundLoop = loop.bind(positions);
        const a64 = simd.deform(bound, new Float64Array(positions.length));
        const b64 = loop.deform(boundLoop, new Float64Array(positions.length));
        expect(sameBits(a64, b64)).toBe(true);
        const a32 = simd.deform(bound, new Float32Array(positions.length));
        const b32 = loop.deform(boundLoop, new Float32Array(positions.length));
        expect(sameBits(a32, b32)).toBe(true);
        // And the direct sum agrees to rounding (what the power form is tested against).
        const direct = loop.deformDirect(boundLoop, new Float64Array(positions.length));
        let worst = 0;
        for (let i = 0; i < direct.length; i++) worst = Math.max(worst, Math.abs(direct[i]! - a64[i]!));
        expect(worst).toBeLessThan(1e-12);
      }
    });
  }

  it("ranges [first, last) of any parity write only their vertices, equal to the loop (property)", () => {
    const lattice: Lattice = {
      origin: [0, 0, 0],
      s: [1, 0, 0],
      t: [0, 1, 0],
      u: [0, 0, 1],
      l: 4,
      m: 3,
      n: 4,
    };
    const { simd, loop } = pair(lattice, "bernstein", "clamp", 5);
    const positions = pointsIn(lattice, 64, 11);
    const bound = simd.bind(positions);
    const boundLoop = loop.bind(positions);
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 64 }), fc.integer({ min: 0, max: 64 }), (x, y) => {
        const first = Math.min(x, y);
        const last = Math.max(x, y);
        const a = simd.deform(bound, new Float64Array(positions.length).fill(7), first, last);
        const b = loop.deform(boundLoop, new Float64Array(positions.length).fill(7), first, last);
        expect(sameBits(a, b)).toBe(true);
        for (let i = 0; i < 3 * first; i++) expect(a[i]).toBe(7);
        for (let i = 3 * last; i < a.length; i++) expect(a[i]).toBe(7);
      }),
      { numRuns: 60 },
    );
  });

  it("visits vertices cell by cell: any lattice, order and range gives the loop's bits and the direct sum to 1e-12 (property)", () => {
    // The kernel sorts a binding's vertices by span cell and evaluates runs of one cell; the
    // outputs go back to their own indices. Clustered points in shuffled order (several cells,
    // each visited many times out of order), ranges cutting every cell's run anywhere.
    const lattices = fc.record({
      divisions: fc.tuple(
        fc.integer({ min: 1, max: 7 }),
        fc.integer({ min: 1, max: 7 }),
        fc.integer({ min: 1, max: 7 }),
      ),
      basis: fc.constantFrom<BasisKind>("bernstein", "bspline"),
      outside: fc.constantFrom<OutsidePolicy>("unchanged", "clamp", "falloff"),
    });
    const points = fc.array(
      fc.tuple(
        fc.double({ min: -0.2, max: 1.2, noNaN: true }),
        fc.double({ min: -0.2, max: 1.2, noNaN: true }),
        fc.double({ min: -0.2, max: 1.2, noNaN: true }),
        fc.integer({ min: 1, max: 4 }),
      ),
      { minLength: 0, maxLength: 60 },
    );
    fc.assert(
      fc.property(
        lattices,
        points,
        fc.integer(),
        fc.nat(),
        fc.nat(),
        fc.boolean(),
        (spec, seeds, seed, x, y, single) => {
          const [l, m, n] = spec.divisions;
          const lattice: Lattice = {
            origin: [0.5, -1, 0],
            s: [1.5, 0, 0.2],
            t: [0, 2, 0],
            u: [0.1, 0.3, 1],
            l,
            m,
            n,
          };
          const { simd, loop } = pair(lattice, spec.basis, spec.outside, seed % 1000);
          fc.pre(simd.evaluation === "power");
          // Each seed point repeated 1-4 times with small offsets, interleaved with the others.
          const coordinates: number[] = [];
          for (let copy = 0; copy < 4; copy++) {
            for (const [s, t, u, copies] of seeds) {
              if (copy >= copies) continue;
              const [ds, dt, du] = [0.003 * copy, -0.002 * copy, 0.001 * copy];
              for (let a = 0; a < 3; a++) {
                coordinates.push(
                  lattice.origin[a]! +
                    (s + ds) * lattice.s[a]! +
                    (t + dt) * lattice.t[a]! +
                    (u + du) * lattice.u[a]!,
                );
              }
            }
          }
          const positions = Float64Array.from(coordinates);
          const count = positions.length / 3;
          const first = count === 0 ? 0 : Math.min(x % (count + 1), y % (count + 1));
          const last = count === 0 ? 0 : Math.max(x % (count + 1), y % (count + 1));
          const bound = simd.bind(positions);
          const boundLoop = loop.bind(positions);
          const Out = single ? Float32Array : Float64Array;
          const a = simd.deform(bound, new Out(positions.length).fill(7), first, last);
          const b = loop.deform(boundLoop, new Out(positions.length).fill(7), first, last);
          expect(sameBits(a, b)).toBe(true);
          const whole = simd.deform(bound, new Float64Array(positions.length));
          const direct = loop.deformDirect(boundLoop, new Float64Array(positions.length));
          for (let i = 0; i < direct.length; i++)
            expect(Math.abs(whole[i]! - direct[i]!)).toBeLessThan(1e-12);
        },
      ),
      { numRuns: 80 },
    );
  });

  it("sorts by cell block by block: 10,000 points, ranges across and on the blocks' edges equal the loop (property)", () => {
    // The cell order sorts each block of 1,024 vertices on its own (wasm/powerKernel.ts
    // MIN_BLOCK; this lattice has 48 cells); ranges may start and end in any block, or on a
    // block's first vertex.
    const lattice: Lattice = {
      origin: [0, 0, 0],
      s: [1, 0, 0],
      t: [0, 1, 0],
      u: [0, 0, 1],
      l: 6,
      m: 5,
      n: 6,
    };
    const { simd, loop } = pair(lattice, "bspline", "falloff", 9);
    const positions = pointsIn(lattice, 10_000, 5);
    const bound = simd.bind(positions);
    const boundLoop = loop.bind(positions);
    const whole = simd.deform(bound, new Float64Array(positions.length));
    expect(sameBits(whole, loop.deform(boundLoop, new Float64Array(positions.length)))).toBe(true);
    const edge = fc.constantFrom(0, 1, 1023, 1024, 1025, 2047, 2048, 9215, 9216, 9999, 10_000);
    const anywhere = fc.integer({ min: 0, max: 10_000 });
    fc.assert(
      fc.property(fc.oneof(edge, anywhere), fc.oneof(edge, anywhere), fc.boolean(), (x, y, single) => {
        const first = Math.min(x, y);
        const last = Math.max(x, y);
        const Out = single ? Float32Array : Float64Array;
        const a = simd.deform(bound, new Out(positions.length).fill(7), first, last);
        const b = loop.deform(boundLoop, new Out(positions.length).fill(7), first, last);
        expect(sameBits(a, b)).toBe(true);
      }),
      { numRuns: 40 },
    );
  });

  it("follows moved control points between frames (the coefficient table is copied per call)", () => {
    const lattice: Lattice = {
      origin: [0, 0, 0],
      s: [1, 0, 0],
      t: [0, 1, 0],
      u: [0, 0, 1],
      l: 3,
      m: 3,
      n: 3,
    };
    const { simd, loop } = pair(lattice, "bernstein", "unchanged", 2);
    const positions = pointsIn(lattice, 99, 3);
    const bound = simd.bind(positions);
    const boundLoop = loop.bind(positions);
    simd.deform(bound, new Float64Array(positions.length));
    simd.moveControlPoint(21, 0.4, -0.2, 0.1);
    loop.moveControlPoint(21, 0.4, -0.2, 0.1);
    const a = simd.deform(bound, new Float64Array(positions.length));
    const b = loop.deform(boundLoop, new Float64Array(positions.length));
    expect(sameBits(a, b)).toBe(true);
  });

  it("is generated from the script's current text (scripts/build-ffd-power-kernel.mjs --check)", () => {
    const script = fileURLToPath(new URL("../../../scripts/build-ffd-power-kernel.mjs", import.meta.url));
    const run = spawnSync(process.execPath, [script, "--check"], { encoding: "utf8" });
    expect(run.stderr).toBe("");
    expect(run.status).toBe(0);
  });
});
