import { emptyBounds, FreeFormDeformation, fitLattice, growBounds, planeMesh } from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { StepSequencer, splitRanges } from "../src/ffd/deformSplit.js";
import { RangeDeformer, rangeSpec } from "../src/ffd/rangeDeformer.js";

describe("splitRanges", () => {
  it("covers [0, count) once, in order, with sizes differing by at most one", () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 300_000 }), fc.integer({ min: 1, max: 9 }), (count, parts) => {
        const ranges = splitRanges(count, parts);
        expect(ranges).toHaveLength(parts);
        expect(ranges[0]![0]).toBe(0);
        expect(ranges.at(-1)![1]).toBe(count);
        for (let p = 1; p < parts; p++) expect(ranges[p]![0]).toBe(ranges[p - 1]![1]);
        const sizes = ranges.map(([a, b]) => b - a);
        expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
      }),
    );
  });

  it("gives the 200k plane's halves and handles fewer vertices than parts", () => {
    expect(splitRanges(200_704, 2)).toEqual([
      [0, 100_352],
      [100_352, 200_704],
    ]);
    expect(splitRanges(3, 2)).toEqual([
      [0, 2],
      [2, 3],
    ]);
    expect(splitRanges(1, 3)).toEqual([
      [0, 1],
      [1, 1],
      [1, 1],
    ]);
    expect(splitRanges(0, 2)).toEqual([
      [0, 0],
      [0, 0],
    ]);
  });

  it("names the bad argument", () => {
    expect(() => splitRanges(-1, 2)).toThrow("count: -1");
    expect(() => splitRanges(10, 0)).toThrow("parts: 0");
    expect(() => splitRanges(2.5, 2)).toThrow("count: 2.5");
  });
});

describe("growBounds over the split's ranges", () => {
  it("of two ranges grown into one array are the bounds of the whole", () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 3, maxLength: 90 }),
        fc.nat(),
        (values, at) => {
          const positions = Float32Array.from(values.slice(0, 3 * Math.floor(values.length / 3)));
          const count = positions.length / 3;
          const split = at % (count + 1);
          const parts = growBounds(positions, split, count, growBounds(positions, 0, split, emptyBounds()));
          const whole = growBounds(positions, 0, count, emptyBounds());
          expect(Array.from(parts)).toEqual(Array.from(whole));
          for (let a = 0; a < 3; a++) {
            const axis = Array.from({ length: count }, (_, v) => positions[3 * v + a]!);
            // (=== : the bounds need not tell −0 from +0, Math.min does)
            expect(whole[a] === Math.min(...axis)).toBe(true);
            expect(whole[a + 3] === Math.max(...axis)).toBe(true);
          }
        },
      ),
    );
  });

  it("of an empty range leaves the bounds as they were", () => {
    const bounds = growBounds(new Float32Array([1, 2, 3]), 1, 1, emptyBounds());
    expect(Array.from(bounds)).toEqual([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  });
});

describe("StepSequencer", () => {
  it("keeps one step out and sends only the latest waiting one when it comes back", () => {
    const steps = new StepSequencer();
    expect(steps.busy).toBe(false);
    expect(steps.request()).toBe(1);
    expect(steps.request()).toBeNull(); // waits
    expect(steps.request()).toBeNull(); // replaces the waiting one
    expect(steps.busy).toBe(true);
    expect(steps.reply(1)).toEqual({ show: true, next: 2 });
    expect(steps.reply(2)).toEqual({ show: true, next: null });
    expect(steps.busy).toBe(false);
  });

  it("drops a reply that comes back after cancel (stale), and a repeated one", () => {
    const steps = new StepSequencer();
    expect(steps.request()).toBe(1);
    expect(steps.request()).toBeNull();
    steps.cancel();
    expect(steps.busy).toBe(false);
    expect(steps.request()).toBe(2);
    expect(steps.reply(1)).toEqual({ show: false, next: null }); // older than the step out
    expect(steps.reply(2)).toEqual({ show: true, next: null });
    expect(steps.reply(2)).toEqual({ show: false, next: null });
  });

  it("never shows an older step after a newer one, and ends showing the last step asked for", () => {
    // A worker that answers in order (as a Worker does), some requests cancelled in between.
    type Op = { kind: "request" } | { kind: "reply" } | { kind: "cancel" };
    const op = fc.oneof(
      fc.constant<Op>({ kind: "request" }),
      fc.constant<Op>({ kind: "reply" }),
      fc.constant<Op>({ kind: "cancel" }),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 60 }), (ops) => {
        const steps = new StepSequencer();
        const queue: { id: number; asked: number }[] = []; // sent, not yet answered
        let asked = 0; // the state number the latest request asked for
        let shown = 0;
        let cancelledAt = 0; // states up to here were dropped by cancel
        const send = (id: number | null) => {
          if (id !== null) queue.push({ id, asked });
        };
        const answer = () => {
          const sent = queue.shift()!;
          const { show, next } = steps.reply(sent.id);
          if (show) {
            expect(sent.asked).toBeGreaterThan(shown);
            expect(sent.asked).toBeGreaterThan(cancelledAt);
            shown = sent.asked;
          }
          send(next);
        };
        for (const o of ops) {
          if (o.kind === "request") {
            asked++;
            send(steps.request());
          } else if (o.kind === "reply" && queue.length > 0) answer();
          else if (o.kind === "cancel") {
            steps.cancel();
            cancelledAt = asked;
          }
        }
        while (queue.length > 0) answer();
        expect(steps.busy).toBe(false);
        if (asked > cancelledAt) expect(shown).toBe(asked);
      }),
    );
  });
});

describe("a step split between the main thread and a worker's RangeDeformer", () => {
  const bits = (a: Float32Array) => new Uint32Array(a.buffer, a.byteOffset, a.length);

  /** The main thread's [0, split) with the full binding and the worker's range, as the lab combines them. */
  function splitStep(ffd: FreeFormDeformation, rest: Float32Array, split: number): Float32Array {
    const binding = ffd.bind(rest);
    const worker = new RangeDeformer(structuredClone(rangeSpec(ffd, rest, split, binding.count)));
    const out = new Float32Array(rest.length);
    ffd.deform(binding, out, 0, split);
    const slice = new Float32Array(3 * (binding.count - split));
    const bounds = worker.deform(Float64Array.from(ffd.controlPoints), slice);
    out.set(slice, 3 * split);
    const whole = growBounds(out, split, binding.count, emptyBounds());
    expect(Array.from(bounds)).toEqual(Array.from(whole));
    return out;
  }

  const cases: [string, [number, number, number], ConstructorParameters<typeof FreeFormDeformation>[1]][] = [
    ["3 x 3 x 3 Bernstein (quadratic form)", [2, 2, 2], {}],
    [
      "4 x 5 x 6 cubic B-spline (power form), clamped outside",
      [3, 4, 5],
      { basis: "bspline", outside: "clamp" },
    ],
    ["18 x 2 x 2 Bernstein (direct sum), falloff outside", [17, 1, 1], { outside: "falloff", falloff: 0.5 }],
  ];

  for (const [name, [l, m, n], options] of cases) {
    it(`equals core's synchronous deform bit for bit: ${name}`, () => {
      const mesh = planeMesh(2, 60); // 3721 vertices
      const rest = mesh.positions;
      // A lattice smaller than the mesh, so some vertices are outside (the policy applies).
      const fitted = fitLattice(rest, [l, m, n], 0);
      const shrink = (v: readonly number[]) => v.map((c) => 0.8 * c) as [number, number, number];
      const lattice = {
        ...fitted,
        origin: fitted.origin.map((o, a) => o + 0.1 * (fitted.s[a]! + fitted.t[a]! + fitted.u[a]!)) as [
          number,
          number,
          number,
        ],
        s: shrink(fitted.s),
        t: shrink(fitted.t),
        u: shrink(fitted.u),
      };
      fc.assert(
        fc.property(
          fc.array(fc.double({ min: -0.5, max: 0.5, noNaN: true }), {
            minLength: 3 * (l + 1) * (m + 1) * (n + 1),
            maxLength: 3 * (l + 1) * (m + 1) * (n + 1),
          }),
          fc.integer({ min: 0, max: 3721 }),
          (offsets, split) => {
            const ffd = new FreeFormDeformation(lattice, options);
            ffd.setControlPoints(ffd.restControlPoints.map((p, c) => p + offsets[c]!));
            const expected = ffd.deform(ffd.bind(rest), new Float32Array(rest.length));
            const got = splitStep(ffd, rest, split);
            expect(bits(got)).toEqual(bits(expected));
            // The lattice moved the mesh (the comparison is not of two rest meshes).
            expect(expected.some((x, i) => x !== rest[i])).toBe(true);
          },
        ),
        { numRuns: 8 },
      );
    });
  }

  it("equals it after moves made one control point at a time (the drag's moveControlPoint)", () => {
    const rest = planeMesh(2, 40).positions;
    const ffd = new FreeFormDeformation(fitLattice(rest, [2, 2, 2], 0.05));
    ffd.moveControlPoint(4, 0.1, 0.3, -0.2);
    ffd.moveControlPoint(4, 1e-3, -7e-4, 0.05);
    ffd.moveControlPoint(22, -0.25, 0, 0.125);
    const expected = ffd.deform(ffd.bind(rest), new Float32Array(rest.length));
    expect(bits(splitStep(ffd, rest, 800))).toEqual(bits(expected));
  });
});
