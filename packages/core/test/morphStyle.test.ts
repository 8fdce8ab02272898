import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { mixColorsOklab, parseHexColor } from "../src/color/oklab.js";
import { type MorphStyle, MorphStyleTrack } from "../src/morph/morphStyle.js";
import { ChannelTrack } from "../src/tracks/channelTrack.js";

/**
 * The pens and brushes of a morph (morph/morphStyle.ts): keys exact at their times, OKLab blends
 * of stroke and fill with known midpoints, the width linear in the morph's timing, and a missing
 * fill fading the other in.
 */

const hex = fc
  .tuple(fc.integer({ min: 0, max: 255 }), fc.integer({ min: 0, max: 255 }), fc.integer({ min: 0, max: 255 }))
  .map(([r, g, b]) => `#${[r, g, b].map((c) => c.toString(16).padStart(2, "0")).join("")}`);
const style: fc.Arbitrary<MorphStyle> = fc.record({
  stroke: hex,
  strokeWidth: fc.double({ min: 0, max: 64, noNaN: true }),
  fill: fc.option(hex, { nil: null }),
});
/** Increasing key times, at least 1e-3 apart. */
const times = (count: number) =>
  fc
    .array(fc.double({ min: 1e-3, max: 10, noNaN: true }), { minLength: count - 1, maxLength: count - 1 })
    .chain((gaps) =>
      fc.double({ min: -10, max: 10, noNaN: true }).map((start) => {
        const out = [start];
        for (const gap of gaps) out.push(out[out.length - 1]! + gap);
        return out;
      }),
    );

describe("MorphStyleTrack", () => {
  it("gives the OKLab midpoints of known pairs at t = 0.5 (Ottosson's published matrices, computed independently)", () => {
    // The references come from Ottosson's post with its own forward and inverse matrices (an
    // independent Python script); CSS color-mix(in oklab, red, blue) is the same #8c53a2.
    const cases: [string, string, string][] = [
      ["#ff0000", "#0000ff", "#8c53a2"],
      ["#ffffff", "#000000", "#636363"],
      ["#e377c2", "#1f77b4", "#937cbb"],
      ["#ff0000", "#00ff00", "#d0a800"],
      ["#c0392b", "#27ae60", "#967e46"],
    ];
    for (const [a, b, middle] of cases) {
      const track = new MorphStyleTrack(
        [0, 2],
        [
          { stroke: a, strokeWidth: 1, fill: b },
          { stroke: b, strokeWidth: 3, fill: a },
        ],
      );
      const at = track.styleAt(1);
      expect(at.stroke, `${a} → ${b}`).toBe(middle);
      expect(at.fill, `${b} → ${a}`).toBe(middle);
      expect(at.strokeWidth).toBe(2);
    }
    // A quarter of the way, at local x = 0.25 of a key interval [1, 5] (time 2).
    const quarter = new MorphStyleTrack(
      [1, 5],
      [
        { stroke: "#ffcc00", strokeWidth: 0, fill: null },
        { stroke: "#2266aa", strokeWidth: 8, fill: null },
      ],
    ).styleAt(2);
    expect(quarter).toEqual({ stroke: "#c9b666", strokeWidth: 2, fill: null });
  });

  it("returns each keyframe's own style at its time and clamps outside (property)", () => {
    fc.assert(
      fc.property(
        fc
          .integer({ min: 2, max: 5 })
          .chain((n) => fc.tuple(times(n), fc.array(style, { minLength: n, maxLength: n }))),
        fc.boolean(),
        ([keyTimes, styles], smooth) => {
          const track = new MorphStyleTrack(keyTimes, styles, smooth);
          keyTimes.forEach((time, k) => {
            expect(track.styleAt(time)).toEqual(styles[k]);
          });
          expect(track.styleAt(keyTimes[0]! - 1)).toEqual(styles[0]);
          expect(track.styleAt(keyTimes[keyTimes.length - 1]! + 1)).toEqual(styles[styles.length - 1]);
        },
      ),
    );
  });

  it("blends opaque colours exactly as mixColorsOklab at the local x of linear timing (property)", () => {
    fc.assert(
      fc.property(
        fc
          .integer({ min: 2, max: 5 })
          .chain((n) => fc.tuple(times(n), fc.array(style, { minLength: n, maxLength: n }))),
        fc.double({ min: 0, max: 1, noNaN: true }),
        ([keyTimes, styles], where) => {
          const track = new MorphStyleTrack(keyTimes, styles);
          const t0 = keyTimes[0]!;
          const time = t0 + (keyTimes[keyTimes.length - 1]! - t0) * where;
          if (keyTimes.includes(time)) return;
          const { key, x } = new ChannelTrack(
            keyTimes,
            keyTimes.map(() => new Float64Array(1)),
            false,
          ).locate(time);
          const a = styles[key]!;
          const b = styles[key + 1]!;
          const at = track.styleAt(time);
          expect(at.stroke).toBe(mixColorsOklab(a.stroke, b.stroke, x));
          // Width: (1 − x) w_a + x w_b, the linear channel of the track.
          expect(
            Math.abs(at.strokeWidth - ((1 - x) * a.strokeWidth + x * b.strokeWidth)),
          ).toBeLessThanOrEqual(1e-12 * Math.max(1, a.strokeWidth, b.strokeWidth));
          if (a.fill !== null && b.fill !== null) expect(at.fill).toBe(mixColorsOklab(a.fill, b.fill, x));
        },
      ),
    );
  });

  it("fades a fill in from a key without one: the same colour, alpha = x (premultiplied)", () => {
    const track = new MorphStyleTrack(
      [0, 1],
      [
        { stroke: "#000000", strokeWidth: 1, fill: null },
        { stroke: "#000000", strokeWidth: 1, fill: "#1f77b4" },
      ],
    );
    expect(track.styleAt(0.5).fill).toBe("#1f77b480");
    expect(track.styleAt(0.25).fill).toBe("#1f77b440");
    expect(track.styleAt(0.001).fill).toBeNull(); // alpha 0.255/255 rounds to nothing
    // Same as CSS color-mix with a transparent end.
    expect(track.styleAt(0.5).fill).toBe(mixColorsOklab("#1f77b400", "#1f77b4", 0.5));
    const both = new MorphStyleTrack(
      [0, 1],
      [
        { stroke: "#000000", strokeWidth: 1, fill: null },
        { stroke: "#000000", strokeWidth: 1, fill: null },
      ],
    );
    expect(both.styleAt(0.5).fill).toBeNull();
  });

  it("follows smooth timing: the same C1 Hermite track as the shape, widths clamped at 0", () => {
    const keyTimes = [0, 1, 3];
    const widths = [0, 10, 0];
    const styles = widths.map((strokeWidth) => ({ stroke: "#336699", strokeWidth, fill: "#ffffff" }));
    const track = new MorphStyleTrack(keyTimes, styles, true);
    const widthTrack = new ChannelTrack(
      keyTimes,
      widths.map((w) => Float64Array.of(w)),
      true,
    );
    for (const time of [0.25, 0.5, 0.9, 1.5, 2, 2.75]) {
      const expected = widthTrack.valueAt(time, new Float64Array(1))[0]!;
      expect(track.styleAt(time).strokeWidth).toBeCloseTo(Math.max(0, expected), 12);
      // Equal colours at every key stay that colour (to 8 bits).
      expect(track.styleAt(time).stroke).toBe("#336699");
      expect(track.styleAt(time).fill).toBe("#ffffff");
    }
    // Catmull–Rom tangent at key 1 is (0 − 0) / 3 = 0: the width peaks at the key, no overshoot.
    expect(track.styleAt(1).strokeWidth).toBe(10);
  });

  it("keeps every blended colour a valid hex colour and every width between the keys' (linear; property)", () => {
    fc.assert(
      fc.property(style, style, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, x) => {
        const at = new MorphStyleTrack([0, 1], [a, b]).styleAt(x);
        expect(at.stroke).toMatch(/^#[0-9a-f]{6}$/);
        if (at.fill !== null) expect(at.fill).toMatch(/^#[0-9a-f]{6}([0-9a-f]{2})?$/);
        expect(at.strokeWidth).toBeGreaterThanOrEqual(Math.min(a.strokeWidth, b.strokeWidth) - 1e-12);
        expect(at.strokeWidth).toBeLessThanOrEqual(Math.max(a.strokeWidth, b.strokeWidth) + 1e-12);
        // A fill with one end missing has alpha x; with both present it is opaque.
        if (a.fill !== null && b.fill !== null) expect(parseHexColor(at.fill!).alpha).toBe(1);
      }),
    );
  });

  it("refuses a style list of the wrong length, a bad colour and a negative width, naming the field", () => {
    const ok: MorphStyle = { stroke: "#000000", strokeWidth: 1, fill: null };
    expect(() => new MorphStyleTrack([0, 1], [ok])).toThrow(/styles/);
    expect(() => new MorphStyleTrack([0, 1], [ok, { ...ok, fill: "red" }])).toThrow(/styles\[1\]\.fill/);
    expect(() => new MorphStyleTrack([0, 1], [{ ...ok, strokeWidth: -1 }, ok])).toThrow(
      /styles\[0\]\.strokeWidth/,
    );
  });
});
