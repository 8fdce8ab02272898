import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { AnimlabInputError, Morph, type MorphMethodName, type MorphOptions } from "../src/index.js";

type Points = [number, number][];

/** A star-shaped blob of n points, counter-clockwise, starting at angle `phase`. */
const blob = (n: number, phase = 0, scale = 1): Points =>
  Array.from({ length: n }, (_, i) => {
    const a = phase + (2 * Math.PI * i) / n;
    const r = scale * (100 + 30 * Math.cos(3 * a) + 10 * Math.sin(5 * a));
    return [r * Math.cos(a), r * Math.sin(a)];
  });
const rotate = (points: Points, angle: number): Points =>
  points.map(([x, y]) => [
    Math.cos(angle) * x - Math.sin(angle) * y,
    Math.sin(angle) * x + Math.cos(angle) * y,
  ]);

const build = (keys: Points[], options: Partial<MorphOptions> & { hints: [number, number][] }) =>
  new Morph(
    keys.map((points, k) => ({ time: k, points })),
    {
      closed: options.closed ?? true,
      method: options.method ?? "linear",
      correspondence: {
        mode: options.correspondence?.mode ?? "auto",
        ...(options.correspondence?.samples ? { samples: options.correspondence.samples } : {}),
        hints: options.hints,
      },
    },
  );

/** Output indices where key k holds exactly the point p. */
const indicesOf = (morph: Morph, k: number, [x, y]: readonly number[]) => {
  const xy = morph.keys[k]!.xy;
  const out: number[] = [];
  for (let o = 0; o < xy.length / 2; o++) if (xy[2 * o] === x && xy[2 * o + 1] === y) out.push(o);
  return out;
};

/** Every hint [i, j] of every pair of keys: point i of key k and point j of key k + 1 share one output index. */
const expectHintsMatched = (morph: Morph, keys: Points[], hints: [number, number][]) => {
  for (let k = 0; k + 1 < keys.length; k++) {
    for (const [i, j] of hints) {
      const a = indicesOf(morph, k, keys[k]![i]!);
      const b = indicesOf(morph, k + 1, keys[k + 1]![j]!);
      expect(a.length).toBeGreaterThan(0);
      expect(a.filter((o) => b.includes(o)).length).toBeGreaterThan(0);
    }
  }
};

describe("correspondence hints are forced (segment-wise resampling)", () => {
  const A = blob(40);

  it("matches three and four hints on a rotated copy with a different point count and start", () => {
    const B = rotate(blob(57, 0.4, 1.3), 0.7);
    for (const hints of [
      [
        [0, 5],
        [13, 20],
        [27, 38],
      ],
      [
        [3, 2],
        [10, 14],
        [22, 30],
        [35, 52],
      ],
    ] as [number, number][][]) {
      const morph = build([A, B], { hints });
      expect(morph.pointCount).toBe(57);
      expectHintsMatched(morph, [A, B], hints);
      // The in-between at t = 0.5 at a hinted index is exactly the midpoint of the two hinted points.
      for (const [i, j] of hints) {
        const o = indicesOf(morph, 0, A[i]!)[0]!;
        const mid = morph.frameAt(0.5).points;
        expect(mid[2 * o]).toBeCloseTo((A[i]![0] + B[j]![0]) / 2, 12);
        expect(mid[2 * o + 1]).toBeCloseTo((A[i]![1] + B[j]![1]) / 2, 12);
      }
    }
  });

  it("shares the samples among the arcs between hints in proportion to their mean length, evenly inside each", () => {
    const square: Points = [
      [0, 0],
      [100, 0],
      [100, 100],
      [0, 100],
    ];
    const tall: Points = [
      [0, 0],
      [100, 0],
      [100, 300],
      [0, 300],
    ];
    const hints: [number, number][] = [
      [0, 0],
      [1, 1],
      [2, 2],
    ];
    const morph = build([square, tall], { hints, correspondence: { mode: "auto", samples: 40 } });
    // Arcs 0-1, 1-2, 2-0 cover 1/4, 1/4, 1/2 of the square and 1/8, 3/8, 1/2 of the rectangle: mean
    // 0.1875, 0.3125, 0.5; the 37 free samples get 6.94, 11.56, 18.5 -> 7, 12, 18 (largest remainders).
    expect(indicesOf(morph, 0, square[1]!)).toEqual([8]);
    expect(indicesOf(morph, 1, tall[1]!)).toEqual([8]);
    expect(indicesOf(morph, 0, square[2]!)).toEqual([21]);
    expect(indicesOf(morph, 1, tall[2]!)).toEqual([21]);
    const a = morph.keys[0]!.xy;
    const b = morph.keys[1]!.xy;
    for (let o = 0; o <= 8; o++) {
      expect(a[2 * o]).toBeCloseTo((100 * o) / 8, 12);
      expect(b[2 * o]).toBeCloseTo((100 * o) / 8, 12);
    }
    for (let o = 8; o <= 21; o++) {
      expect(a[2 * o + 1]).toBeCloseTo((100 * (o - 8)) / 13, 12);
      expect(b[2 * o + 1]).toBeCloseTo((300 * (o - 8)) / 13, 12);
    }
  });

  it("follows a reversed copy when three hints run the other way round", () => {
    const B = [...rotate(blob(33, 0.2), -0.5)].reverse();
    // Point i of A sits near angle 2 pi i / 40; in the reversed B point j sits near -(2 pi (32 - j) / 33 + 0.2 - 0.5).
    const hints: [number, number][] = [
      [0, 30],
      [10, 22],
      [20, 14],
    ];
    const morph = build([A, B], { hints });
    expectHintsMatched(morph, [A, B], hints);
    // Consecutive output points of key 1 are neighbours along B (no jumps across the shape).
    const xy = morph.keys[1]!.xy;
    const perimeterB = B.reduce(
      (s, p, i) => s + Math.hypot(p[0] - B[(i + 1) % 33]![0], p[1] - B[(i + 1) % 33]![1]),
      0,
    );
    for (let o = 0; o < 40; o++) {
      const q = (o + 1) % 40;
      expect(Math.hypot(xy[2 * q]! - xy[2 * o]!, xy[2 * q + 1]! - xy[2 * o + 1]!)).toBeLessThan(
        perimeterB / 10,
      );
    }
  });

  it("keeps both keys exactly at t = 0 and 1, and closes with the intrinsic method", () => {
    const B = rotate(blob(50, 0.1, 0.8), 1.1);
    const hints: [number, number][] = [
      [5, 9],
      [18, 25],
      [30, 37],
    ];
    const morph = build([A, B], { hints, method: "intrinsic" });
    expect(Array.from(morph.frameAt(0).points)).toEqual(Array.from(morph.keys[0]!.xy));
    expect(Array.from(morph.frameAt(1).points)).toEqual(Array.from(morph.keys[1]!.xy));
    for (const t of [0.25, 0.5, 0.75]) expect(morph.qualityAt(t).closureGap).toBeLessThan(1e-12);
  });

  it("refuses crossing hints, naming the hint and its values", () => {
    const B = blob(40);
    const crossing: [number, number][] = [
      [0, 0],
      [10, 20],
      [20, 10],
      [30, 30],
    ];
    const attempt = () => build([A, B], { hints: crossing });
    expect(attempt).toThrow(AnimlabInputError);
    expect(attempt).toThrow(/correspondence\.hints\[3\].*\[30, 30\] crosses/);
    // Three hints in the reverse cyclic order are a reversal, not a crossing; a fourth out of that order crosses.
    expect(() =>
      build([A, B], {
        hints: [
          [0, 0],
          [10, 30],
          [20, 20],
        ],
      }),
    ).not.toThrow();
    expect(() =>
      build([A, B], {
        hints: [
          [0, 0],
          [10, 30],
          [20, 20],
          [30, 35],
        ],
      }),
    ).toThrow(/correspondence\.hints\[3\].*\[30, 35\] crosses/);
  });

  it("refuses a point hinted twice with different partners, and out-of-range hints", () => {
    expect(() =>
      build([A, A], {
        hints: [
          [1, 2],
          [1, 3],
        ],
      }),
    ).toThrow(/correspondence\.hints\[1\].*hints\[0\] is \[1, 2\]/);
    expect(() => build([A, blob(20)], { hints: [[3, 25]] })).toThrow(
      /correspondence\.hints\[0\]\[1\] must be a point index below 20 \(keyframe 1 has 20 points\); got 25/,
    );
    // A repeated identical hint is the same hint.
    const morph = build([A, A], {
      hints: [
        [4, 9],
        [4, 9],
      ],
    });
    expectHintsMatched(morph, [A, A], [[4, 9]]);
    // More kept points than samples (three hints and key 0's start point).
    expect(() =>
      build([A, A], {
        hints: [
          [1, 1],
          [10, 10],
          [20, 20],
        ],
        correspondence: { mode: "auto", samples: 3 },
      }),
    ).toThrow(/correspondence\.samples must be at least 4/);
  });

  it("forces hints on open polylines, ends staying ends, and refuses crossing or end-moving hints", () => {
    const P: Points = Array.from({ length: 12 }, (_, i) => [10 * i, Math.sin(i)]);
    const Q: Points = Array.from({ length: 19 }, (_, i) => [5 * i, 30 + Math.cos(i)]);
    const hints: [number, number][] = [
      [3, 4],
      [7, 15],
    ];
    const morph = build([P, Q], { hints, closed: false });
    expectHintsMatched(morph, [P, Q], hints);
    const n = morph.pointCount;
    expect(indicesOf(morph, 0, P[0]!)).toContain(0);
    expect(indicesOf(morph, 1, Q[0]!)).toContain(0);
    expect(indicesOf(morph, 0, P[11]!)).toContain(n - 1);
    expect(indicesOf(morph, 1, Q[18]!)).toContain(n - 1);
    expect(() =>
      build([P, Q], {
        closed: false,
        hints: [
          [3, 15],
          [7, 4],
        ],
      }),
    ).toThrow(/correspondence\.hints\[1\].*\[7, 4\] crosses/);
    expect(() => build([P, Q], { closed: false, hints: [[0, 5]] })).toThrow(
      /correspondence\.hints\[0\].*ends stay ends/,
    );
  });

  it("forces hints between every pair of three keyframes", () => {
    const keys = [A, rotate(blob(45, 0.3), 0.4), rotate(blob(31, 0.1, 1.2), 0.9)];
    const hints: [number, number][] = [
      [2, 4],
      [12, 16],
      [25, 28],
    ];
    const morph = build(keys, { hints, correspondence: { mode: "auto", samples: 60 } });
    expect(morph.pointCount).toBe(60);
    expectHintsMatched(morph, keys, hints);
  });

  it("in index mode, resamples to the same count and forces the hints", () => {
    const B = rotate(blob(40, 0.05), 0.3);
    const hints: [number, number][] = [
      [0, 3],
      [15, 17],
      [28, 31],
    ];
    const morph = build([A, B], { hints, correspondence: { mode: "index" } });
    expect(morph.pointCount).toBe(40);
    expectHintsMatched(morph, [A, B], hints);
  });

  it("grows the default count to hold every kept point (feature points of both keys and the hints)", () => {
    const B = rotate(blob(40, 0.05), 2);
    const features = [0, 4, 9, 15, 22, 30, 35];
    const morph = new Morph(
      [
        { time: 0, points: A, features },
        { time: 1, points: B, features },
      ],
      { closed: true, method: "vector", correspondence: { mode: "index", hints: [[0, 20]] } },
    );
    // Key 0's 7 features (point 0 among them, with the hint), key 1's 7 (point 20 is not one): 14 breakpoints.
    expect(morph.pointCount).toBe(40);
    expectHintsMatched(morph, [A, B], [[0, 20]]);
    for (const [k, key] of [A, B].entries())
      for (const f of features) expect(indicesOf(morph, k, key[f]!).length).toBe(1);
    const few = Array.from({ length: 12 }, (_, i) => i);
    const small = new Morph(
      [
        { time: 0, points: blob(12), features: few },
        { time: 1, points: rotate(blob(12), 1), features: few },
      ],
      { closed: true, method: "linear", correspondence: { mode: "index", hints: [[0, 6]] } },
    );
    // Every point of both keys is kept, and only the hinted pair coincides: 12 + 12 - 1 samples.
    expect(small.pointCount).toBe(23);
    expectHintsMatched(small, [blob(12), rotate(blob(12), 1)], [[0, 6]]);
  });

  it("property: every consistent set of hints lands pairwise on one index, positions exact", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 8, max: 60 }),
        fc.integer({ min: 8, max: 60 }),
        fc.double({ min: 0, max: 6.28, noNaN: true }),
        fc.boolean(),
        fc.uniqueArray(fc.integer({ min: 0, max: 1000 }), { minLength: 1, maxLength: 6 }),
        fc.uniqueArray(fc.integer({ min: 0, max: 1000 }), { minLength: 6, maxLength: 6 }),
        fc.integer({ min: 0, max: 5 }),
        (na, nb, angle, reversed, ra, rb, shift) => {
          const a = blob(na);
          let b = rotate(blob(nb, 0.2, 0.9), angle);
          if (reversed) b = b.reverse();
          const m = Math.min(ra.length, na, nb);
          const is = [...new Set(ra.slice(0, m).map((x) => x % na))].sort((p, q) => p - q);
          const js = [...new Set(rb.map((x) => x % nb))].sort((p, q) => p - q).slice(0, is.length);
          if (js.length < is.length) return;
          // Same cyclic order on both (js rotated by `shift`), forward or reversed.
          const order = reversed ? [...js].reverse() : js;
          const hints = is.map((i, h) => [i, order[(h + shift) % order.length]!] as [number, number]);
          const morph = build([a, b], { hints });
          expectHintsMatched(morph, [a, b], hints);
          for (const v of morph.frameAt(0.37).points) expect(Number.isFinite(v)).toBe(true);
        },
      ),
      { numRuns: 200 },
    );
  });

  it("property: open polylines, increasing hints land on one index, ends stay ends", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 4, max: 50 }),
        fc.integer({ min: 4, max: 50 }),
        fc.uniqueArray(fc.integer({ min: 1, max: 1000 }), { minLength: 1, maxLength: 5 }),
        fc.uniqueArray(fc.integer({ min: 1, max: 1000 }), { minLength: 5, maxLength: 5 }),
        (na, nb, ra, rb) => {
          const p: Points = Array.from({ length: na }, (_, i) => [7 * i, 10 * Math.sin(i)]);
          const q: Points = Array.from({ length: nb }, (_, i) => [3 * i + 1, 40 + 5 * Math.cos(2 * i)]);
          const is = [...new Set(ra.map((x) => 1 + (x % (na - 2))))].sort((x, y) => x - y);
          const js = [...new Set(rb.map((x) => 1 + (x % (nb - 2))))]
            .sort((x, y) => x - y)
            .slice(0, is.length);
          if (js.length < is.length) return;
          const hints = is.map((i, h) => [i, js[h]!] as [number, number]);
          const morph = build([p, q], { hints, closed: false });
          expectHintsMatched(morph, [p, q], hints);
          const last = morph.pointCount - 1;
          expect(indicesOf(morph, 0, p[0]!)).toContain(0);
          expect(indicesOf(morph, 1, q[nb - 1]!)).toContain(last);
        },
      ),
      { numRuns: 200 },
    );
  });

  it("property: any hints on any outlines (repeated points too) give a clear error or matched, finite frames", () => {
    const coordinate = fc.integer({ min: -5, max: 5 }).map((v) => v * 10);
    const outline = fc.array(fc.tuple(coordinate, coordinate), { minLength: 3, maxLength: 12 });
    let accepted = 0;
    let refused = 0;
    fc.assert(
      fc.property(
        fc.array(outline, { minLength: 2, maxLength: 3 }),
        fc.array(fc.tuple(fc.nat(1000), fc.nat(1000)), { minLength: 1, maxLength: 4 }),
        fc.boolean(),
        fc.constantFrom("index", "auto"),
        fc.constantFrom<MorphMethodName>("linear", "vector", "intrinsic"),
        (outlines, raw, closed, mode, method) => {
          // Indices within the smallest outline (out-of-range ones are tested above); with index
          // correspondence every outline cut to that count.
          const n = Math.min(...outlines.map((k) => k.length));
          const keys = mode === "index" ? outlines.map((k) => k.slice(0, n)) : outlines;
          const hints = raw.map(([i, j]) => [i % n, j % n] as [number, number]);
          let morph: Morph;
          try {
            morph = new Morph(
              keys.map((points, k) => ({ time: k, points })),
              { closed, method, correspondence: { mode, hints } },
            );
          } catch (error) {
            expect(error).toBeInstanceOf(AnimlabInputError);
            refused++;
            return;
          }
          for (const t of [0.5, keys.length - 1.5]) {
            for (const v of morph.frameAt(t).points) expect(Number.isFinite(v)).toBe(true);
          }
          const unique = hints.filter(([i, j], h) => hints.findIndex(([p, q]) => p === i && q === j) === h);
          expectHintsMatched(morph, keys as Points[], unique);
          accepted++;
        },
      ),
      { numRuns: 400 },
    );
    // Both outcomes are exercised (about 150 and 250 of the 400).
    expect(accepted).toBeGreaterThan(40);
    expect(refused).toBeGreaterThan(40);
  });
});
