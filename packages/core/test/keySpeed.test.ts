import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  type DistanceTimeKey,
  type KeyInterpolation,
  keySpeed,
  keySpeedIntervals,
  keysWithKeySpeed,
  MonotoneDistanceTime,
  VelocityCurve,
} from "../src/index.js";

/** Keys at increasing times from 0 to 1 with non-decreasing distances from `s0` to `s1`. */
const monotoneKeys = (min = 4, max = 8) =>
  fc
    .record({
      gaps: fc.array(fc.double({ min: 0.05, max: 1, noNaN: true }), {
        minLength: min - 1,
        maxLength: max - 1,
      }),
      steps: fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: max - 1, maxLength: max - 1 }),
      ends: fc.tuple(
        fc.double({ min: 0, max: 0.3, noNaN: true }),
        fc.double({ min: 0.6, max: 1, noNaN: true }),
      ),
    })
    .map(({ gaps, steps, ends }) => {
      const total = gaps.reduce((a, b) => a + b, 0);
      const stepTotal = steps.slice(0, gaps.length).reduce((a, b) => a + b, 0) || 1;
      const keys: DistanceTimeKey[] = [{ t: 0, s: ends[0] }];
      let t = 0;
      let s = ends[0];
      gaps.forEach((gap, j) => {
        t += gap / total;
        s += ((ends[1] - ends[0]) * steps[j]!) / stepTotal;
        keys.push({
          t: j === gaps.length - 1 ? 1 : t,
          s: j === gaps.length - 1 ? ends[1] : Math.min(ends[1], s),
        });
      });
      return keys;
    });

function cardinalAccepts(keys: readonly DistanceTimeKey[]): boolean {
  try {
    new VelocityCurve(keys);
    return true;
  } catch {
    return false;
  }
}

const KEYS: DistanceTimeKey[] = [
  { t: 0, s: 0 },
  { t: 0.25, s: 0.15 },
  { t: 0.45, s: 0.5 },
  { t: 0.6, s: 0.55 },
  { t: 1, s: 1 },
];

describe("speed at a key", () => {
  it("of the Cardinal curve is (s_{k+1} - s_{k-1}) / (t_{k+1} - t_{k-1}) inside and the end chords' slopes, for every tension", () => {
    for (const tension of [0.3, 0.5, 0.8]) {
      const curve = new VelocityCurve(KEYS, tension);
      for (let k = 1; k < KEYS.length - 1; k++) {
        const expected = (KEYS[k + 1]!.s - KEYS[k - 1]!.s) / (KEYS[k + 1]!.t - KEYS[k - 1]!.t);
        expect(keySpeed(KEYS, k, "cardinal", tension)).toBeCloseTo(expected, 12);
        expect(curve.velocity(KEYS[k]!.t)).toBeCloseTo(expected, 12);
      }
      expect(keySpeed(KEYS, 0, "cardinal", tension)).toBeCloseTo(0.15 / 0.25, 12);
      expect(keySpeed(KEYS, 4, "cardinal", tension)).toBeCloseTo(0.45 / 0.4, 12);
    }
  });

  it("of the monotone curve is its pchip slope", () => {
    const curve = new MonotoneDistanceTime(KEYS);
    KEYS.forEach((key, k) => {
      expect(keySpeed(KEYS, k, "monotone")).toBe(curve.velocity(key.t));
    });
    // Inside: the weighted harmonic mean of the chords beside key 1 (0.6 and 1.75).
    const w1 = 2 * 0.2 + 0.25;
    const w2 = 0.2 + 2 * 0.25;
    expect(keySpeed(KEYS, 1, "monotone")).toBeCloseTo((w1 + w2) / (w1 / 0.6 + w2 / 1.75), 14);
  });

  it("depends on the intervals keySpeedIntervals names", () => {
    expect(keySpeedIntervals(5, 2, "cardinal")).toEqual([1, 2]);
    expect(keySpeedIntervals(5, 0, "cardinal")).toEqual([0]);
    expect(keySpeedIntervals(5, 4, "cardinal")).toEqual([3]);
    expect(keySpeedIntervals(5, 0, "monotone")).toEqual([0, 1]);
    expect(keySpeedIntervals(5, 4, "monotone")).toEqual([2, 3]);
    expect(keySpeedIntervals(2, 1, "monotone")).toEqual([0]);
  });
});

describe("keysWithKeySpeed (dragging a key of v(t))", () => {
  it("gives the example curve the speed asked for at key 2 and keeps times and both ends", () => {
    for (const interpolation of ["cardinal", "monotone"] as const) {
      const keys = keysWithKeySpeed(KEYS, 2, 0.8, interpolation, 0.3);
      expect(keys.map((k) => k.t)).toEqual(KEYS.map((k) => k.t));
      expect(keys[0]).toEqual(KEYS[0]);
      expect(keys[4]).toEqual(KEYS[4]);
      expect(keySpeed(keys, 2, interpolation, 0.3)).toBeCloseTo(0.8, 12);
    }
  });

  it("property: the speed at the key is the one asked for; times, s_0, s_n kept; monotone keys stay monotone", () => {
    fc.assert(
      fc.property(
        monotoneKeys(),
        fc.nat(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.constantFrom<KeyInterpolation>("cardinal", "monotone"),
        (keys, pick, fraction, interpolation) => {
          const index = pick % keys.length;
          // The Cardinal spline refuses keys whose time would run back (T'(u) > 0 fails).
          if (interpolation === "cardinal") fc.pre(cardinalAccepts(keys));
          const n = keys.length;
          // The fastest allowed: the key's intervals cover the whole distance.
          const local = keySpeedIntervals(n, index, interpolation);
          const localDistance = local.reduce((sum, j) => sum + keys[j + 1]!.s - keys[j]!.s, 0);
          const current = keySpeed(keys, index, interpolation);
          const S = keys[n - 1]!.s - keys[0]!.s;
          const localTime = local.reduce((sum, j) => sum + keys[j + 1]!.t - keys[j]!.t, 0);
          const fastest = current > 0 && localDistance > 0 ? (current * S) / localDistance : S / localTime;
          const speed = fraction * fastest;
          const next = keysWithKeySpeed(keys, index, speed, interpolation);
          expect(next.map((k) => k.t)).toEqual(keys.map((k) => k.t));
          expect(next[0]!.s).toBe(keys[0]!.s);
          expect(next[n - 1]!.s).toBe(keys[n - 1]!.s);
          for (let j = 1; j < n; j++) expect(next[j]!.s).toBeGreaterThanOrEqual(next[j - 1]!.s - 1e-15);
          expect(Math.abs(keySpeed(next, index, interpolation) - speed)).toBeLessThan(1e-9 * (1 + speed));
          // The monotone curve through them never runs backwards.
          const curve = new MonotoneDistanceTime(next);
          let previous = curve.distance(0);
          for (let i = 1; i <= 200; i++) {
            const s = curve.distance(i / 200);
            expect(s).toBeGreaterThanOrEqual(previous - 1e-12);
            previous = s;
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it("clamps a speed beyond the whole distance: the other intervals stop", () => {
    const keys = keysWithKeySpeed(KEYS, 2, 50, "monotone");
    expect(keys[0]!.s).toBe(0);
    expect(keys[1]!.s).toBe(0);
    expect(keys[3]!.s).toBeCloseTo(1, 15);
    expect(keys[4]!.s).toBe(1);
  });

  it("gives a key at rest its speed (both intervals beside it at that slope)", () => {
    const resting: DistanceTimeKey[] = [
      { t: 0, s: 0 },
      { t: 0.3, s: 0.4 },
      { t: 0.5, s: 0.4 },
      { t: 0.7, s: 0.4 },
      { t: 1, s: 1 },
    ];
    expect(keySpeed(resting, 2, "monotone")).toBe(0);
    const keys = keysWithKeySpeed(resting, 2, 0.5, "monotone");
    expect(keys[2]!.s - keys[1]!.s).toBeCloseTo(0.1, 15);
    expect(keys[3]!.s - keys[2]!.s).toBeCloseTo(0.1, 15);
    expect(keySpeed(keys, 2, "monotone")).toBeCloseTo(0.5, 14);
    expect(keys[4]!.s).toBe(1);
  });

  it("refuses a negative speed, a key that is not one, and keys with no other interval", () => {
    expect(() => keysWithKeySpeed(KEYS, 2, -1, "monotone")).toThrow(AnimlabInputError);
    expect(() => keysWithKeySpeed(KEYS, 2, Number.NaN, "monotone")).toThrow(/finite speed/);
    expect(() => keysWithKeySpeed(KEYS, 5, 1, "monotone")).toThrow(/key index from 0 to 4/);
    const two = [
      { t: 0, s: 0 },
      { t: 1, s: 1 },
    ];
    expect(() => keysWithKeySpeed(two, 0, 2, "cardinal")).toThrow(/add a key/);
    const three = [...two.slice(0, 1), { t: 0.5, s: 0.5 }, two[1]!];
    expect(() => keysWithKeySpeed(three, 1, 2, "cardinal")).toThrow(/add a key/);
    expect(() => keysWithKeySpeed(three, 0, 2, "monotone")).toThrow(/add a key/);
    // The Cardinal end key's speed is its own interval's: the other one takes up the change.
    expect(keySpeed(keysWithKeySpeed(three, 0, 0.5, "cardinal"), 0, "cardinal")).toBeCloseTo(0.5, 14);
  });
});
