import { AnimlabInputError } from "../errors.js";

/**
 * Colours for in-betweens: a keyframe's stroke and fill blend in OKLab (Björn Ottosson, "A
 * perceptual color space for image processing", 2020, https://bottosson.github.io/posts/oklab/),
 * where a straight line between two colours passes through colours that look evenly spaced
 * (red → green goes through a muddy yellow, not the dark brown of a blend in sRGB; blue → white
 * stays blue instead of turning purple). CSS Color 4 uses the same space for `color-mix(in oklab)`.
 *
 * Pipeline: sRGB (gamma-encoded, 0–1) → linear sRGB (IEC 61966-2-1 transfer) → LMS (Ottosson's
 * M1) → cube root → OKLab (M2); and back through the inverses. M1 and M2 are Ottosson's published
 * values; their inverses are computed here in double precision instead of taken from the post,
 * whose 10-digit inverses round-trip only to about 2e-6 (color.js computes them the same way for
 * the same reason), so sRGB → OKLab → sRGB returns the input to about 1e-15.
 */

type Matrix3 = readonly [number, number, number, number, number, number, number, number, number];

/** Linear sRGB → LMS (Ottosson's M1, rows). */
const M1: Matrix3 = [
  0.4122214708, 0.5363325363, 0.0514459929, 0.2119034982, 0.6806995451, 0.1073969566, 0.0883024619,
  0.2817188376, 0.6299787005,
];
/** Cube-rooted LMS → OKLab (Ottosson's M2, rows). */
const M2: Matrix3 = [
  0.2104542553, 0.793617785, -0.0040720468, 1.9779984951, -2.428592205, 0.4505937099, 0.0259040371,
  0.7827717662, -0.808675766,
];

/** The inverse of a 3 × 3 matrix (adjugate over determinant). */
function invert3(m: Matrix3): Matrix3 {
  const [a, b, c, d, e, f, g, h, i] = m;
  const A = e * i - f * h;
  const B = -(d * i - f * g);
  const C = d * h - e * g;
  const det = a * A + b * B + c * C;
  return [
    A / det,
    -(b * i - c * h) / det,
    (b * f - c * e) / det,
    B / det,
    (a * i - c * g) / det,
    -(a * f - c * d) / det,
    C / det,
    -(a * h - b * g) / det,
    (a * e - b * d) / det,
  ];
}

const M1_INVERSE = invert3(M1);
const M2_INVERSE = invert3(M2);

/** A colour in OKLab: lightness L (0 black … 1 white) and the opponent axes a (green–red), b (blue–yellow). */
export interface Oklab {
  L: number;
  a: number;
  b: number;
}

/** A colour in sRGB, each channel gamma-encoded in [0, 1]; alpha in [0, 1]. */
export interface Rgba {
  r: number;
  g: number;
  b: number;
  alpha: number;
}

/** sRGB transfer function, encoded → linear (IEC 61966-2-1). */
function toLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** Its inverse, linear → encoded. */
function toEncoded(c: number): number {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055;
}

/** sRGB (encoded, 0–1) to OKLab. */
export function srgbToOklab(r: number, g: number, b: number): Oklab {
  const lr = toLinear(r);
  const lg = toLinear(g);
  const lb = toLinear(b);
  const l = Math.cbrt(M1[0] * lr + M1[1] * lg + M1[2] * lb);
  const m = Math.cbrt(M1[3] * lr + M1[4] * lg + M1[5] * lb);
  const s = Math.cbrt(M1[6] * lr + M1[7] * lg + M1[8] * lb);
  return {
    L: M2[0] * l + M2[1] * m + M2[2] * s,
    a: M2[3] * l + M2[4] * m + M2[5] * s,
    b: M2[6] * l + M2[7] * m + M2[8] * s,
  };
}

/**
 * OKLab to sRGB (encoded). Colours outside the sRGB gamut (a blend never leaves it by more than
 * rounding, but a hand-made OKLab value may) are clipped per channel to [0, 1].
 */
export function oklabToSrgb(color: Oklab): { r: number; g: number; b: number } {
  const q = M2_INVERSE;
  const l = (q[0] * color.L + q[1] * color.a + q[2] * color.b) ** 3;
  const m = (q[3] * color.L + q[4] * color.a + q[5] * color.b) ** 3;
  const s = (q[6] * color.L + q[7] * color.a + q[8] * color.b) ** 3;
  const p = M1_INVERSE;
  const clip = (x: number) => (x <= 0 ? 0 : x >= 1 ? 1 : x);
  return {
    r: clip(toEncoded(p[0] * l + p[1] * m + p[2] * s)),
    g: clip(toEncoded(p[3] * l + p[4] * m + p[5] * s)),
    b: clip(toEncoded(p[6] * l + p[7] * m + p[8] * s)),
  };
}

const HEX = /^#([0-9a-f]{3}|[0-9a-f]{4}|[0-9a-f]{6}|[0-9a-f]{8})$/i;

/**
 * Reads a CSS hex colour (#rgb, #rgba, #rrggbb, #rrggbbaa). Throws AnimlabInputError naming
 * `field` and the value otherwise.
 */
export function parseHexColor(value: string, field = "color"): Rgba {
  const match = typeof value === "string" ? HEX.exec(value.trim()) : null;
  if (!match) throw new AnimlabInputError(field, value, 'a hex colour such as "#1f77b4" or "#1f77b480"');
  let hex = match[1]!;
  if (hex.length <= 4) hex = [...hex].map((c) => c + c).join("");
  const channel = (i: number) => Number.parseInt(hex.slice(2 * i, 2 * i + 2), 16) / 255;
  return { r: channel(0), g: channel(1), b: channel(2), alpha: hex.length === 8 ? channel(3) : 1 };
}

/** Writes a colour as #rrggbb (alpha 1) or #rrggbbaa, each channel rounded to 8 bits. */
export function formatHexColor(color: Rgba): string {
  const byte = (x: number) =>
    Math.round(Math.min(1, Math.max(0, x)) * 255)
      .toString(16)
      .padStart(2, "0");
  const rgb = `#${byte(color.r)}${byte(color.g)}${byte(color.b)}`;
  return color.alpha >= 1 ? rgb : `${rgb}${byte(color.alpha)}`;
}

/**
 * The colour a fraction t ∈ [0, 1] of the way from `from` to `to` (hex strings), blended in
 * OKLab: each of L, a, b linearly, alpha linearly (premultiplied, as CSS color-mix does, so a
 * transparent end does not drag the other's colour towards black). t = 0 gives `from` and t = 1
 * gives `to` exactly (as 8-bit hex).
 */
export function mixColorsOklab(from: string, to: string, t: number): string {
  if (!(t >= 0 && t <= 1)) throw new AnimlabInputError("t", t, "a number in [0, 1]");
  const a = parseHexColor(from, "from");
  const b = parseHexColor(to, "to");
  if (t === 0) return formatHexColor(a);
  if (t === 1) return formatHexColor(b);
  const la = srgbToOklab(a.r, a.g, a.b);
  const lb = srgbToOklab(b.r, b.g, b.b);
  const alpha = a.alpha + (b.alpha - a.alpha) * t;
  // Premultiplied: channels weighted by alpha, divided by the mixed alpha.
  const wa = a.alpha * (1 - t);
  const wb = b.alpha * t;
  const sum = wa + wb;
  const mix = (x: number, y: number) => (sum > 0 ? (x * wa + y * wb) / sum : x + (y - x) * t);
  const rgb = oklabToSrgb({ L: mix(la.L, lb.L), a: mix(la.a, lb.a), b: mix(la.b, lb.b) });
  return formatHexColor({ ...rgb, alpha });
}
