import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  cubicBezierEase,
  EASE_NAMES,
  easeByName,
  formatHexColor,
  MonotoneDistanceTime,
  mixColorsOklab,
  oklabToSrgb,
  parseHexColor,
  pchipSlopes,
  simplifyPolyline,
  srgbToOklab,
} from "../src/index.js";

// Core math for authoring in the studio (issue 15): freehand simplification, OKLab colour
// blending, a monotone distance-time curve and the standard eases.

describe("simplifyPolyline (greedy Ramer–Douglas–Peucker)", () => {
  const squareWithMidpoints = [0, 0, 1, 0, 2, 0, 2, 1, 2, 2, 1, 2, 0, 2, 0, 1];

  it("keeps the corners of a closed square and drops its edge midpoints", () => {
    expect([...simplifyPolyline(squareWithMidpoints, { closed: true, tolerance: 1e-9 })]).toEqual([
      0, 2, 4, 6,
    ]);
  });

  it("collinear points of an open stroke reduce to the two ends", () => {
    const line = Array.from({ length: 50 }, (_, i) => [i, 2 * i + 1]).flat();
    expect([...simplifyPolyline(line, { tolerance: 1e-9 })]).toEqual([0, 49]);
  });

  it("a budget keeps the points RDP ranks first: a spike is kept before small wiggles", () => {
    const stroke = [0, 0, 1, 0.1, 2, -0.1, 3, 5, 4, 0.05, 5, 0, 6, 0];
    expect([...simplifyPolyline(stroke, { maxPoints: 3 })]).toEqual([0, 3, 6]);
  });

  it("every dropped point lies within the tolerance of the simplified line; ends kept; budget kept (property)", () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: -100, max: 100, noNaN: true }),
            fc.double({ min: -100, max: 100, noNaN: true }),
          ),
          {
            minLength: 3,
            maxLength: 80,
          },
        ),
        fc.double({ min: 0, max: 20, noNaN: true }),
        (pairs, tolerance) => {
          const flat = pairs.flat();
          const kept = [...simplifyPolyline(flat, { tolerance })];
          expect(kept[0]).toBe(0);
          expect(kept.at(-1)).toBe(pairs.length - 1);
          for (let p = 0; p + 1 < kept.length; p++) {
            const a = kept[p]!;
            const b = kept[p + 1]!;
            for (let i = a + 1; i < b; i++) {
              expect(segmentDistance(pairs[i]!, pairs[a]!, pairs[b]!)).toBeLessThanOrEqual(tolerance + 1e-9);
            }
          }
          const budget = Math.max(2, Math.floor(pairs.length / 3));
          expect(simplifyPolyline(flat, { maxPoints: budget }).length).toBeLessThanOrEqual(budget);
        },
      ),
    );
  });

  it("refuses odd coordinate counts, non-finite values and a budget below 2 (3 closed), naming the field", () => {
    expect(() => simplifyPolyline([0, 0, 1])).toThrow(/points/);
    expect(() => simplifyPolyline([0, 0, Number.NaN, 1, 2, 2])).toThrow(/points\[2\]/);
    expect(() => simplifyPolyline(squareWithMidpoints, { closed: true, maxPoints: 2 })).toThrow(
      /maxPoints.*≥ 3/,
    );
    expect(() => simplifyPolyline(squareWithMidpoints, { tolerance: -1 })).toThrow(/tolerance/);
  });
});

function segmentDistance(p: [number, number], a: [number, number], b: [number, number]): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0;
  return Math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
}

describe("OKLab (Ottosson 2020)", () => {
  it("gives the published OKLab of sRGB red, green, blue and white", () => {
    const cases: [number[], number[]][] = [
      [
        [1, 0, 0],
        [0.627955, 0.224863, 0.125846],
      ],
      [
        [0, 1, 0],
        [0.86644, -0.233888, 0.179498],
      ],
      [
        [0, 0, 1],
        [0.452014, -0.032457, -0.311528],
      ],
      [
        [1, 1, 1],
        [1, 0, 0],
      ],
    ];
    for (const [rgb, lab] of cases) {
      const got = srgbToOklab(rgb[0]!, rgb[1]!, rgb[2]!);
      expect(got.L).toBeCloseTo(lab[0]!, 5);
      expect(got.a).toBeCloseTo(lab[1]!, 5);
      expect(got.b).toBeCloseTo(lab[2]!, 5);
    }
  });

  // The inverse matrices are computed in double precision (the post's 10-digit inverses
  // round-trip only to about 2e-6); the worst of 300,000 random colours was 5.6e-14.
  it("round-trips sRGB through OKLab to 1e-12 (property)", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (r, g, b) => {
          const back = oklabToSrgb(srgbToOklab(r, g, b));
          expect(Math.abs(back.r - r)).toBeLessThan(1e-12);
          expect(Math.abs(back.g - g)).toBeLessThan(1e-12);
          expect(Math.abs(back.b - b)).toBeLessThan(1e-12);
        },
      ),
    );
  });

  it("blends red to green through yellow (OKLab), not the dark brown of sRGB, and keeps the ends", () => {
    expect(mixColorsOklab("#ff0000", "#00ff00", 0)).toBe("#ff0000");
    expect(mixColorsOklab("#ff0000", "#00ff00", 1)).toBe("#00ff00");
    const middle = parseHexColor(mixColorsOklab("#ff0000", "#00ff00", 0.5));
    const lightness = srgbToOklab(middle.r, middle.g, middle.b).L;
    // Halfway in OKLab lightness between red (0.628) and green (0.866); sRGB's #808000 is 0.58.
    expect(lightness).toBeCloseTo((0.627955 + 0.86644) / 2, 2);
    expect(srgbToOklab(128 / 255, 128 / 255, 0).L).toBeLessThan(0.6);
  });

  it("blends alpha linearly and premultiplied: a transparent end keeps the other's colour", () => {
    expect(mixColorsOklab("#1f77b4", "#1f77b400", 0.5)).toBe("#1f77b480");
  });

  it("reads #rgb, #rgba, #rrggbb, #rrggbbaa and names the field of a bad colour", () => {
    expect(formatHexColor(parseHexColor("#f80"))).toBe("#ff8800");
    expect(formatHexColor(parseHexColor("#f808"))).toBe("#ff880088");
    expect(() => parseHexColor("red", "keyframes[1].fill")).toThrow(/keyframes\[1\]\.fill/);
  });
});

describe("MonotoneDistanceTime (Fritsch–Carlson / pchip)", () => {
  it("computes pchip's slopes by hand for three keys", () => {
    const d = pchipSlopes(Float64Array.of(0, 0.25, 1), Float64Array.of(0, 0.5, 1));
    expect(d[0]).toBeCloseTo(7 / 3, 14);
    expect(d[1]).toBeCloseTo(12 / 11, 14);
    expect(d[2]).toBe(0); // the one-sided slope −1/3 has the wrong sign: set to 0
  });

  it("passes through every key exactly and is s = t for keys on the diagonal", () => {
    const keys = [
      { t: 0, s: 0 },
      { t: 0.3, s: 0.05 },
      { t: 0.5, s: 0.5 },
      { t: 0.9, s: 0.95 },
      { t: 1, s: 1 },
    ];
    const curve = new MonotoneDistanceTime(keys);
    for (const key of keys) expect(curve.distance(key.t)).toBe(key.s);
    const diagonal = new MonotoneDistanceTime([
      { t: 0, s: 0 },
      { t: 0.5, s: 0.5 },
      { t: 1, s: 1 },
    ]);
    for (let i = 0; i <= 10; i++)
      expect(Math.abs(diagonal.distance(i / 10) - i / 10)).toBeLessThanOrEqual(1e-15);
  });

  it("never runs backwards for non-decreasing keys, even where a Cardinal spline would (property)", () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 8 }),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 10, maxLength: 10 }),
        (rawS, rawT) => {
          const n = rawS.length + 1;
          const s = [0, ...rawS].sort((a, b) => a - b);
          const t = [...new Set(rawT.slice(0, n - 1).map((x) => Math.round(x * 1e6) / 1e6))]
            .filter((x) => x > 0 && x < 1)
            .sort((a, b) => a - b);
          const times = [0, ...t.slice(0, n - 2), 1];
          const keys = times.map((time, i) => ({ t: time, s: s[Math.min(i, s.length - 1)]! }));
          const curve = new MonotoneDistanceTime(keys);
          let previous = curve.distance(0);
          for (let i = 1; i <= 200; i++) {
            const value = curve.distance(i / 200);
            expect(value).toBeGreaterThanOrEqual(previous - 1e-15);
            expect(curve.velocity(i / 200)).toBeGreaterThanOrEqual(-1e-12);
            previous = value;
          }
        },
      ),
    );
  });

  it("velocity and acceleration are the derivatives of distance (central differences)", () => {
    const curve = new MonotoneDistanceTime([
      { t: 0, s: 0 },
      { t: 0.4, s: 0.2 },
      { t: 0.7, s: 0.9 },
      { t: 1, s: 1 },
    ]);
    const h = 1e-6;
    for (const t of [0.1, 0.25, 0.55, 0.8, 0.95]) {
      expect(curve.velocity(t)).toBeCloseTo((curve.distance(t + h) - curve.distance(t - h)) / (2 * h), 6);
      expect(curve.acceleration(t)).toBeCloseTo((curve.velocity(t + h) - curve.velocity(t - h)) / (2 * h), 4);
    }
  });

  it("refuses keys that do not start at 0, end at 1 or increase in t, naming the key", () => {
    expect(
      () =>
        new MonotoneDistanceTime([
          { t: 0.1, s: 0 },
          { t: 1, s: 1 },
        ]),
    ).toThrow(/keys\[0\]\.t/);
    expect(
      () =>
        new MonotoneDistanceTime([
          { t: 0, s: 0 },
          { t: 0, s: 0.5 },
          { t: 1, s: 1 },
        ]),
    ).toThrow(/keys\[1\]\.t/);
    expect(
      () =>
        new MonotoneDistanceTime([
          { t: 0, s: 0 },
          { t: 1, s: 2 },
        ]),
    ).toThrow(/keys\[1\]\.s/);
  });
});

describe("standard eases", () => {
  it("cubic-bezier(0, 0, 1, 1) is the identity and every ease maps 0 → 0, 1 → 1", () => {
    const identity = cubicBezierEase(0, 0, 1, 1);
    for (let i = 0; i <= 20; i++) expect(Math.abs(identity(i / 20) - i / 20)).toBeLessThan(1e-13);
    for (const name of EASE_NAMES) {
      expect(easeByName(name)(0)).toBe(0);
      expect(easeByName(name)(1)).toBe(1);
    }
  });

  it("ease-out is ease-in reflected, ease-in-out is symmetric, all increase (property)", () => {
    const easeIn = easeByName("ease-in");
    const easeOut = easeByName("ease-out");
    const inOut = easeByName("ease-in-out");
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (x, y) => {
          expect(Math.abs(easeOut(x) - (1 - easeIn(1 - x)))).toBeLessThan(1e-12);
          expect(Math.abs(inOut(x) + inOut(1 - x) - 1)).toBeLessThan(1e-12);
          for (const name of EASE_NAMES) {
            const ease = easeByName(name);
            if (x < y) expect(ease(x)).toBeLessThanOrEqual(ease(y) + 1e-13);
          }
        },
      ),
    );
  });

  it("smooth is the sine ease; bad control points name the field", () => {
    expect(easeByName("smooth")(0.25)).toBe((1 - Math.cos(Math.PI / 4)) / 2);
    expect(() => cubicBezierEase(1.2, 0, 0.5, 1)).toThrow(/x1/);
  });
});
