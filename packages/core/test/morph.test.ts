import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  bestCyclicAlignment,
  countSelfIntersections,
  cyclicCorrelation,
  edgePolar,
  Morph,
  type MorphMethodName,
  meanRotation,
  perimeter,
  resampleOutline,
  signedArea,
  wrapAngle,
} from "../src/index.js";

type Points = [number, number][];

const flat = (points: Points) => Float64Array.from(points.flat());
const rotate = (points: Points, angle: number, [cx, cy]: [number, number] = [0, 0]): Points =>
  points.map(([x, y]) => [
    cx + Math.cos(angle) * (x - cx) - Math.sin(angle) * (y - cy),
    cy + Math.sin(angle) * (x - cx) + Math.cos(angle) * (y - cy),
  ]);

// A pencil: an elongated hexagon with a pointed tip, counter-clockwise.
const PENCIL: Points = [
  [0, 0],
  [200, 0],
  [240, 10],
  [200, 20],
  [0, 20],
  [-8, 10],
];
const centre = (points: Points): [number, number] => [
  points.reduce((s, p) => s + p[0], 0) / points.length,
  points.reduce((s, p) => s + p[1], 0) / points.length,
];
const PENCIL_FLIPPED = rotate(PENCIL, Math.PI, centre(PENCIL));

function morphOf(
  a: Points,
  b: Points,
  method: MorphMethodName,
  closed = true,
  extra: Partial<ConstructorParameters<typeof Morph>[1]> = {},
) {
  return new Morph(
    [
      { time: 0, points: a },
      { time: 1, points: b },
    ],
    { closed, method, ...extra },
  );
}

describe("linear interpolation", () => {
  it("is exactly (1 - t) P0 + t P1", () => {
    const b = rotate(PENCIL, 0.7);
    const morph = morphOf(PENCIL, b, "linear");
    for (const t of [0.1, 0.25, 0.5, 0.9]) {
      const { points } = morph.frameAt(t);
      PENCIL.forEach(([x, y], i) => {
        expect(points[2 * i]).toBe((1 - t) * x + t * b[i]![0]);
        expect(points[2 * i + 1]).toBe((1 - t) * y + t * b[i]![1]);
      });
    }
  });

  it("collapses the pencil turned to face the other way (area 0 at t = 0.5)", () => {
    const morph = morphOf(PENCIL, PENCIL_FLIPPED, "linear");
    const area = signedArea(morph.frameAt(0.5).points, true);
    expect(Math.abs(area)).toBeLessThan(1e-9 * signedArea(flat(PENCIL), true));
    expect(morph.qualityAt(0.5).area).toBeCloseTo(0, 6);
  });
});

describe("vector interpolation (the course's polar method)", () => {
  it("gives exactly the interpolated edge lengths and angles on an open chain", () => {
    const a: Points = [
      [0, 0],
      [100, 0],
      [150, 50],
      [150, 120],
    ];
    const b: Points = [
      [0, 0],
      [80, 40],
      [100, 120],
      [60, 180],
    ];
    const morph = morphOf(a, b, "vector", false);
    const la = new Float64Array(3);
    const aa = new Float64Array(3);
    const lb = new Float64Array(3);
    const ab = new Float64Array(3);
    edgePolar(flat(a), false, la, aa);
    edgePolar(flat(b), false, lb, ab);
    for (const t of [0.2, 0.5, 0.8]) {
      const lf = new Float64Array(3);
      const af = new Float64Array(3);
      edgePolar(morph.frameAt(t).points, false, lf, af);
      for (let i = 0; i < 3; i++) {
        expect(Math.abs(lf[i]! - ((1 - t) * la[i]! + t * lb[i]!))).toBeLessThan(1e-12 * 200);
        expect(Math.abs(af[i]! - ((1 - t) * aa[i]! + t * ab[i]!))).toBeLessThan(1e-12);
      }
    }
  });

  it("keeps the arm's forearm length at every t while linear interpolation shortens it", () => {
    const shoulder: [number, number] = [0, 0];
    const elbow: [number, number] = [120, 0];
    const wrist: [number, number] = [220, 0];
    const bent = rotate([wrist], (100 * Math.PI) / 180, elbow)[0]!;
    const a: Points = [shoulder, elbow, wrist];
    const b: Points = [shoulder, elbow, bent];
    const vector = morphOf(a, b, "vector", false);
    const linear = morphOf(a, b, "linear", false);
    const forearm = (p: Float64Array) => Math.hypot(p[4]! - p[2]!, p[5]! - p[3]!);
    for (let j = 1; j < 10; j++) {
      expect(Math.abs(forearm(vector.frameAt(j / 10).points) - 100)).toBeLessThan(1e-12);
    }
    expect(forearm(linear.frameAt(0.5).points)).toBeLessThan(70);
  });

  it("turns the flipped pencil as one piece: lengths kept, area kept, no collapse", () => {
    const morph = morphOf(PENCIL, PENCIL_FLIPPED, "vector", true, { anchor: "centroid" });
    const area = signedArea(flat(PENCIL), true);
    const length = perimeter(flat(PENCIL), true);
    for (let j = 1; j < 10; j++) {
      const { points } = morph.frameAt(j / 10);
      // A rigid rotation: the same area and perimeter, and it closes.
      expect(Math.abs(signedArea(points, true) - area)).toBeLessThan(1e-9 * area);
      expect(Math.abs(perimeter(points, true) - length)).toBeLessThan(1e-9 * length);
      expect(morph.qualityAt(j / 10).closureGap).toBeLessThan(1e-12);
    }
    // By convention a half turn goes counter-clockwise; "flip" sends it clockwise.
    const ccw = morph.frameAt(0.5).points;
    const cw = morphOf(PENCIL, PENCIL_FLIPPED, "vector", true, { anchor: "centroid", flip: true }).frameAt(
      0.5,
    ).points;
    const tipAngle = (p: Float64Array) => Math.atan2(p[5]! - p[1]!, p[4]! - p[0]!);
    expect(tipAngle(ccw)).toBeGreaterThan(0); // the pencil points up at half time
    expect(tipAngle(cw)).toBeLessThan(0); // ... or down
  });

  it("leaves a closure gap on a convex-to-concave pair, which the intrinsic method closes", () => {
    const convex: Points = Array.from({ length: 8 }, (_, i) => [
      100 * Math.cos((i * Math.PI) / 4),
      100 * Math.sin((i * Math.PI) / 4),
    ]);
    // Pull in two neighbouring vertices only (a symmetric star would close by symmetry).
    const concave: Points = convex.map(([x, y], i) => (i === 1 || i === 2 ? [0.3 * x, 0.3 * y] : [x, y]));
    const vector = morphOf(convex, concave, "vector");
    const intrinsic = morphOf(convex, concave, "intrinsic");
    expect(vector.qualityAt(0.5).closureGap).toBeGreaterThan(0.01);
    for (let j = 1; j < 10; j++) expect(intrinsic.qualityAt(j / 10).closureGap).toBeLessThan(1e-12);
  });
});

describe("intrinsic blending (Sederberg et al. 1993)", () => {
  const a: Points = [
    [0, 0],
    [100, 0],
    [100, 60],
    [50, 90],
    [0, 60],
  ];
  const b = rotate(
    [
      [0, 0],
      [60, -20],
      [140, 40],
      [40, 140],
      [-20, 50],
    ],
    0.4,
  );

  it("closes every in-between to 1e-12 of the perimeter", () => {
    const morph = morphOf(a, b, "intrinsic");
    for (let j = 1; j < 20; j++) {
      const q = morph.qualityAt(j / 20);
      expect(q.closureGap).toBeLessThan(1e-12);
      expect(q.selfIntersections).toBe(0);
    }
  });

  it("reproduces both keys exactly at t = 0 and t = 1", () => {
    const morph = morphOf(a, b, "intrinsic");
    expect(Array.from(morph.frameAt(0).points)).toEqual(a.flat());
    expect(Array.from(morph.frameAt(1).points)).toEqual(b.flat());
  });

  it("guards the case where no edge length changes (a pure rotation)", () => {
    const morph = morphOf(a, rotate(a, 1.1, [50, 40]), "intrinsic");
    const area = signedArea(flat(a), true);
    for (const t of [0.3, 0.6]) {
      const { points } = morph.frameAt(t);
      expect(points.every(Number.isFinite)).toBe(true);
      expect(Math.abs(signedArea(points, true) - area)).toBeLessThan(1e-9 * area);
    }
  });
});

describe("feature points and keyframes", () => {
  it("draws in-betweens as a Cardinal spline through interpolated feature points", () => {
    const morph = new Morph(
      [
        { time: 0, points: PENCIL, features: [0, 2, 4] },
        { time: 1, points: rotate(PENCIL, 0.5), features: [0, 2, 4] },
      ],
      { closed: true, method: "feature-spline", spline: { tension: 0.5, grain: 10 } },
    );
    expect(morph.pointCount).toBe(3);
    expect(morph.frameAt(0.5).points.length).toBe(3 * 10 * 2); // closed: n * grain samples
  });

  it("interpolates more than two keyframes, linearly or smoothly, through every key", () => {
    const keys = [0, 1, 2.5, 3].map((time, k) => ({ time, points: rotate(PENCIL, 0.4 * k * k) }));
    for (const timing of ["linear", "smooth"] as const) {
      const morph = new Morph(keys, { closed: true, method: "vector", timing });
      for (const key of keys) expect(Array.from(morph.frameAt(key.time).points)).toEqual(key.points.flat());
      expect(morph.frameAt(1.7).points.every(Number.isFinite)).toBe(true);
    }
    // Smooth timing has a continuous velocity at an interior key; linear has a kink.
    const speed = (morph: Morph, t: number) => {
      const p = morph.frameAt(t).points;
      const q = morph.frameAt(t + 1e-5).points;
      return (q[4]! - p[4]!) / 1e-5;
    };
    const smooth = new Morph(keys, { closed: true, method: "linear", timing: "smooth" });
    expect(Math.abs(speed(smooth, 1 - 2e-5) - speed(smooth, 1 + 1e-6))).toBeLessThan(
      1e-2 * Math.abs(speed(smooth, 1 + 1e-6)) + 1e-3,
    );
  });

  it("rejects bad keyframes with the field named", () => {
    expect(() => new Morph([{ time: 0, points: PENCIL }], { closed: true, method: "linear" })).toThrow(
      AnimlabInputError,
    );
    expect(() => morphOf(PENCIL, PENCIL.slice(0, 5), "linear")).toThrow(
      /^keyframes\[1\]\.points must be 6 points like keyframe 0/,
    );
    expect(
      () =>
        new Morph(
          [
            { time: 1, points: PENCIL },
            { time: 0, points: PENCIL },
          ],
          { closed: true, method: "linear" },
        ),
    ).toThrow(/^keyframes\[1\]\.time must be greater than/);
    expect(() =>
      morphOf(
        PENCIL,
        [
          [0, 0],
          [1, Number.NaN],
          [2, 2],
          [3, 3],
          [4, 4],
          [5, 5],
        ],
        "linear",
      ),
    ).toThrow(/^keyframes\[1\]\.points\[1\] must be a point/);
  });
});

describe("correspondence", () => {
  const blob: Points = Array.from({ length: 40 }, (_, i) => {
    const a = (2 * Math.PI * i) / 40;
    const r = 100 + 30 * Math.cos(3 * a) + 10 * Math.sin(5 * a);
    return [r * Math.cos(a), r * Math.sin(a)];
  });

  it("finds the start point of a cyclically shifted copy, and of a reversed one", () => {
    for (const shift of [0, 7, 23]) {
      const shifted = [...blob.slice(shift), ...blob.slice(0, shift)];
      const found = bestCyclicAlignment(flat(blob), flat(shifted));
      expect(found).toMatchObject({ offset: (40 - shift) % 40, reversed: false });
      expect(found.cost).toBeLessThan(1e-6);
      const reversed = [...shifted].reverse();
      const back = bestCyclicAlignment(flat(blob), flat(reversed));
      expect(back.reversed).toBe(true);
      expect(back.cost).toBeLessThan(1e-6);
    }
  });

  it("aligns a rotated, shifted, resampled copy automatically", () => {
    const other = rotate([...blob.slice(11), ...blob.slice(0, 11)], 0.05);
    const morph = new Morph(
      [
        { time: 0, points: blob },
        { time: 1, points: other },
      ],
      { closed: true, method: "linear", correspondence: { mode: "auto", samples: 40 } },
    );
    // Matched points are close: the in-between at t = 0.5 keeps the area (no twisting).
    expect(Math.abs(morph.qualityAt(0.5).area / signedArea(flat(blob), true) - 1)).toBeLessThan(0.01);
  });

  it("follows hints over the automatic choice", () => {
    const morph = new Morph(
      [
        { time: 0, points: blob },
        { time: 1, points: blob },
      ],
      { closed: true, method: "linear", correspondence: { mode: "auto", samples: 40, hints: [[0, 10]] } },
    );
    const key0 = morph.keys[0]!.xy;
    const key1 = morph.keys[1]!.xy;
    expect([key1[0], key1[1]]).toEqual([blob[10]![0], blob[10]![1]]);
    expect([key0[0], key0[1]]).toEqual([blob[0]![0], blob[0]![1]]);
  });

  it("computes the cyclic correlation exactly (against the O(n^2) sum)", () => {
    const a = flat(blob.slice(0, 13));
    const b = flat(rotate(blob.slice(5, 18), 0.3));
    const fast = cyclicCorrelation(a, b);
    for (let k = 0; k < 13; k++) {
      let slow = 0;
      for (let i = 0; i < 13; i++) {
        const j = (i + k) % 13;
        slow += a[2 * i]! * b[2 * j]! + a[2 * i + 1]! * b[2 * j + 1]!;
      }
      expect(Math.abs(fast[k]! - slow)).toBeLessThan(1e-9 * Math.abs(slow) + 1e-6);
    }
  });

  it("resamples along the length keeping feature points, and keeps open polylines open", () => {
    const square = flat([
      [0, 0],
      [100, 0],
      [100, 100],
      [0, 100],
    ]);
    const closed = resampleOutline({ xy: square, features: [0, 1, 2, 3] }, true, 12);
    expect(closed.xy.length).toBe(24);
    expect(closed.features).toEqual([0, 3, 6, 9]);
    expect([closed.xy[6], closed.xy[7]]).toEqual([100, 0]);
    const open = resampleOutline({ xy: square, features: [] }, false, 7);
    expect([open.xy[0], open.xy[1]]).toEqual([0, 0]);
    expect([open.xy[12], open.xy[13]]).toEqual([0, 100]);
  });
});

describe("quality figures", () => {
  it("count self-intersections", () => {
    const bowtie = flat([
      [0, 0],
      [100, 100],
      [100, 0],
      [0, 100],
    ]);
    expect(countSelfIntersections(bowtie, true)).toBe(1);
    expect(countSelfIntersections(flat(PENCIL), true)).toBe(0);
    const star = flat(
      Array.from(
        { length: 5 },
        (_, i) => [Math.cos((4 * Math.PI * i) / 5), Math.sin((4 * Math.PI * i) / 5)] as [number, number],
      ),
    );
    expect(countSelfIntersections(star, true)).toBe(5);
  });
});

describe("properties (fast-check)", () => {
  const shape = (n: number) =>
    fc.array(
      fc.tuple(
        fc.double({ min: -1e3, max: 1e3, noNaN: true }),
        fc.double({ min: -1e3, max: 1e3, noNaN: true }),
      ),
      { minLength: n, maxLength: n },
    );
  const pair = fc.integer({ min: 3, max: 12 }).chain((n) => fc.tuple(shape(n), shape(n)));
  const methods: MorphMethodName[] = ["linear", "vector", "intrinsic", "feature-spline"];

  it("never produce NaN on finite input, and reproduce the keys exactly", () => {
    fc.assert(
      fc.property(
        pair,
        fc.constantFrom(...methods),
        fc.boolean(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        ([a, b], method, closed, t) => {
          const morph = morphOf(a as Points, b as Points, method, closed);
          const frame = morph.frameAt(t);
          expect(frame.points.every(Number.isFinite)).toBe(true);
          const q = morph.qualityAt(t);
          for (const v of [q.closureGap, q.edgeLengthDeviation, q.area, q.interpolatedArea])
            expect(Number.isFinite(v)).toBe(true);
          if (method !== "feature-spline") {
            expect(Array.from(morph.frameAt(0).points)).toEqual((a as Points).flat());
            expect(Array.from(morph.frameAt(1).points)).toEqual((b as Points).flat());
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it("interpolating B to A at 1 - t equals A to B at t", () => {
    fc.assert(
      fc.property(
        pair,
        fc.constantFrom<MorphMethodName>("linear", "vector", "intrinsic"),
        fc.boolean(),
        fc.double({ min: 0.01, max: 0.99, noNaN: true }),
        ([a, b], method, closed, t) => {
          // An exact half turn goes counter-clockwise both ways by convention, so it is not symmetric.
          const m = closed ? a.length : a.length - 1;
          const [la, aa, lb, ab] = [
            new Float64Array(m),
            new Float64Array(m),
            new Float64Array(m),
            new Float64Array(m),
          ];
          edgePolar(flat(a as Points), closed, la, aa);
          edgePolar(flat(b as Points), closed, lb, ab);
          // (The same holds edge by edge: an edge half a turn from the mean rotation.)
          const phi = meanRotation(la, aa, lb, ab, false);
          fc.pre(Math.abs(Math.abs(phi) - Math.PI) > 1e-6);
          for (let i = 0; i < m; i++)
            fc.pre(Math.abs(Math.abs(wrapAngle(ab[i]! - aa[i]! - phi)) - Math.PI) > 1e-6);
          // Intrinsic: a vertex that turns back on itself (turning angle of exactly half a turn).
          if (method === "intrinsic") {
            for (const angles of [aa, ab])
              for (let i = 1; i < m; i++)
                fc.pre(Math.abs(Math.abs(wrapAngle(angles[i]! - angles[i - 1]!)) - Math.PI) > 1e-6);
          }
          const forward = morphOf(a as Points, b as Points, method, closed, { anchor: "centroid" }).frameAt(
            t,
          ).points;
          const backward = morphOf(b as Points, a as Points, method, closed, { anchor: "centroid" }).frameAt(
            1 - t,
          ).points;
          const scale = Math.max(1, ...forward.map(Math.abs));
          for (let i = 0; i < forward.length; i++)
            expect(Math.abs(forward[i]! - backward[i]!)).toBeLessThanOrEqual(1e-9 * scale);
        },
      ),
      { numRuns: 300 },
    );
  });
});
