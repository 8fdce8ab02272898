import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  accelerateCruiseDecelerate,
  constantSpeed,
  cruiseSpeed,
  type DistanceTimeFunction,
  sineEase,
  sineEaseWithCruise,
  VelocityCurve,
} from "../src/index.js";

/** Fourth-order central difference, for checking the analytic derivatives. */
function derivative(f: (t: number) => number, t: number, h = 1e-4): number {
  return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}

const profiles: [string, DistanceTimeFunction][] = [
  ["constant", constantSpeed()],
  ["sine", sineEase()],
  ["sine with cruise", sineEaseWithCruise(0.2, 0.7)],
  ["accelerate-cruise-decelerate", accelerateCruiseDecelerate(0.25, 0.8)],
  [
    "velocity curve",
    new VelocityCurve([
      { t: 0, s: 0 },
      { t: 0.3, s: 0.1 },
      { t: 0.7, s: 0.8 },
      { t: 1, s: 1 },
    ]),
  ],
];

describe.each(profiles)("profile %s", (_name, profile) => {
  it("starts at 0 and ends at 1 exactly", () => {
    expect(profile.distance(0)).toBe(0);
    expect(profile.distance(1)).toBe(1);
  });

  it("has analytic velocity and acceleration that match finite differences", () => {
    for (const t of [0.05, 0.13, 0.33, 0.5, 0.61, 0.9]) {
      expect(Math.abs(profile.velocity(t) - derivative((x) => profile.distance(x), t))).toBeLessThan(1e-6);
      // Skip points next to a jump of the acceleration (piecewise profiles).
      const left = profile.acceleration(t - 3e-4);
      const right = profile.acceleration(t + 3e-4);
      if (Math.abs(left - right) < 1e-2) {
        expect(Math.abs(profile.acceleration(t) - derivative((x) => profile.velocity(x), t))).toBeLessThan(
          1e-4,
        );
      }
    }
  });

  it("is monotone (never goes back), or says where it does", () => {
    if (profile instanceof VelocityCurve) {
      // Cardinal keys (0, 0), (0.3, 0.1), (0.7, 0.8): s'(u) = 0.75u^2 - 0.4u + 0.05 < 0 on (0.2, 1/3).
      expect(profile.backwardSegments()).toEqual([0]);
      expect(profile.distance(0.074)).toBeLessThan(profile.distance(0.04));
      return;
    }
    let previous = 0;
    for (let k = 1; k <= 1000; k++) {
      const s = profile.distance(k / 1000);
      expect(s).toBeGreaterThanOrEqual(previous - 1e-15);
      previous = s;
    }
  });
});

describe("accelerate, cruise, decelerate (Parent's parabolic ease)", () => {
  const t1 = 0.25;
  const t2 = 0.8;
  const profile = accelerateCruiseDecelerate(t1, t2);
  const v0 = cruiseSpeed(t1, t2);

  it("starts at rest, accelerates uniformly to v0, cruises, and stops at the end", () => {
    expect(v0).toBe(2 / (t2 - t1 + 1));
    expect(profile.velocity(0)).toBe(0);
    expect(Math.abs(profile.velocity(t1) - v0)).toBeLessThan(1e-15);
    for (const t of [0.3, 0.5, 0.79]) expect(profile.velocity(t)).toBe(v0);
    expect(profile.velocity(1)).toBe(0);
    expect(profile.acceleration(0.1)).toBe(v0 / t1);
    expect(profile.acceleration(0.5)).toBe(0);
    expect(profile.acceleration(0.9)).toBe(-v0 / (1 - t2));
    // Distance covered in each phase: v0 t1 / 2, v0 (t2 - t1), v0 (1 - t2) / 2.
    expect(Math.abs(profile.distance(t1) - (v0 * t1) / 2)).toBeLessThan(1e-15);
    expect(Math.abs(profile.distance(t2) - (v0 * t1) / 2 - v0 * (t2 - t1))).toBeLessThan(1e-15);
  });

  it("degenerates to constant speed with no ramps and to a triangle with no cruise", () => {
    const flat = accelerateCruiseDecelerate(0, 1);
    for (const t of [0, 0.3, 1]) expect(flat.distance(t)).toBe(t);
    const triangle = accelerateCruiseDecelerate(0.5, 0.5);
    expect(triangle.velocity(0.5)).toBe(2);
    expect(Math.abs(triangle.distance(0.5) - 0.5)).toBeLessThan(1e-15);
  });

  it("keeps s(1) = 1 for every t1 <= t2 (property)", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b) => {
          const p = accelerateCruiseDecelerate(Math.min(a, b), Math.max(a, b));
          expect(p.distance(1)).toBe(1);
          expect(Math.abs(p.distance(1 - 1e-12) - 1)).toBeLessThan(1e-9);
          for (let k = 0; k <= 50; k++) expect(Number.isFinite(p.distance(k / 50))).toBe(true);
        },
      ),
    );
  });

  it("rejects t1 > t2 and values outside [0, 1]", () => {
    expect(() => accelerateCruiseDecelerate(0.8, 0.2)).toThrow(
      /^decelerateFrom must be at least accelerateUntil \(0.8\); got 0.2/,
    );
    expect(() => accelerateCruiseDecelerate(-0.1, 0.5)).toThrow(AnimlabInputError);
  });
});

describe("sine ease", () => {
  it("is (1 - cos(pi t)) / 2 with peak speed pi / 2", () => {
    const p = sineEase();
    expect(Math.abs(p.distance(0.5) - 0.5)).toBeLessThan(1e-16);
    expect(p.velocity(0.5)).toBe(Math.PI / 2);
    // ease-in-out symmetry: s(1 - t) = 1 - s(t)
    for (const t of [0.1, 0.2, 0.37])
      expect(Math.abs(p.distance(1 - t) - (1 - p.distance(t)))).toBeLessThan(1e-15);
  });

  it("with a cruise has constant speed 1/f between k1 and k2", () => {
    const k1 = 0.2;
    const k2 = 0.7;
    const p = sineEaseWithCruise(k1, k2);
    const f = (2 * k1) / Math.PI + (k2 - k1) + (2 * (1 - k2)) / Math.PI;
    for (const t of [0.25, 0.5, 0.69]) expect(p.velocity(t)).toBe(1 / f);
    expect(p.velocity(0)).toBe(0);
    expect(Math.abs(p.velocity(1))).toBeLessThan(1e-16);
    expect(() => sineEaseWithCruise(0.6, 0.4)).toThrow(/^easeOut must be at least easeIn/);
  });
});

describe("VelocityCurve V(u) = (T(u), s(u))", () => {
  it("passes through its keys", () => {
    const keys = [
      { t: 0, s: 0 },
      { t: 0.2, s: 0.05 },
      { t: 0.6, s: 0.7 },
      { t: 1, s: 1 },
    ];
    const curve = new VelocityCurve(keys);
    for (const key of keys) expect(Math.abs(curve.distance(key.t) - key.s)).toBeLessThan(1e-12);
  });

  it("is linear for keys on a line (constant speed)", () => {
    const curve = new VelocityCurve([
      { t: 0, s: 0 },
      { t: 0.5, s: 0.5 },
      { t: 1, s: 1 },
    ]);
    for (const t of [0.1, 0.45, 0.8]) {
      expect(Math.abs(curve.distance(t) - t)).toBeLessThan(1e-12);
      expect(Math.abs(curve.velocity(t) - 1)).toBeLessThan(1e-12);
    }
  });

  it("rejects keys whose spline makes time go back, naming them", () => {
    // Keys close in time with a big jump in distance: the Cardinal spline through them loops
    // back in t at tension 1.
    expect(
      () =>
        new VelocityCurve(
          [
            { t: 0, s: 0 },
            { t: 0.45, s: 0 },
            { t: 0.5, s: 1 },
            { t: 1, s: 1 },
          ],
          1,
        ),
    ).toThrow(/^keys\[\d\.\.\d\] must be keys whose spline keeps time increasing/);
  });

  it("rejects bad keys with the field named", () => {
    expect(() => new VelocityCurve([{ t: 0, s: 0 }])).toThrow(/^keys must be an array of at least 2/);
    expect(
      () =>
        new VelocityCurve([
          { t: 0.1, s: 0 },
          { t: 1, s: 1 },
        ]),
    ).toThrow(/^keys\[0\]\.t must be 0/);
    expect(
      () =>
        new VelocityCurve([
          { t: 0, s: 0 },
          { t: 0.9, s: 1 },
        ]),
    ).toThrow(/^keys\[1\]\.t must be 1/);
    expect(
      () =>
        new VelocityCurve([
          { t: 0, s: 0 },
          { t: 0, s: 0.5 },
          { t: 1, s: 1 },
        ]),
    ).toThrow(/^keys\[1\]\.t must be greater than keys\[0\]\.t/);
    expect(
      () =>
        new VelocityCurve([
          { t: 0, s: 0 },
          { t: 1, s: 2 },
        ]),
    ).toThrow(/^keys\[1\]\.s must be a finite number in \[0, 1\]; got 2/);
  });
});
