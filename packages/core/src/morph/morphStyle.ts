import { formatHexColor, oklabToSrgb, parseHexColor, srgbToOklab } from "../color/oklab.js";
import { AnimlabInputError } from "../errors.js";
import { ChannelTrack } from "../tracks/channelTrack.js";

/**
 * The pen and brush of one keyframe (the course's 画笔 and 画刷): the outline's stroke colour and
 * width and its fill colour (`null`: no fill). Colours are CSS hex strings (#rrggbb, or #rrggbbaa
 * for a partly transparent blend).
 */
export interface MorphStyle {
  stroke: string;
  strokeWidth: number;
  fill: string | null;
}

/** Channels of one key: stroke as premultiplied OKLab + alpha (4), fill the same (4), width (1). */
const CHANNELS = 9;
const STROKE = 0;
const FILL = 4;
const WIDTH = 8;

/** Below this alpha a blended fill is no fill (1/255 would round to fully transparent anyway). */
const MIN_ALPHA = 0.5 / 255;

/**
 * A colour as four channels: OKLab L, a, b multiplied by alpha, then alpha. No colour (`null`) is
 * the zero vector, so blending with it fades the other colour in or out without shifting its hue
 * (premultiplied interpolation, as CSS Color 4 `color-mix(in oklab, …)`).
 */
function premultiplied(color: string | null, field: string, out: Float64Array, at: number): void {
  if (color === null) {
    out.fill(0, at, at + 4);
    return;
  }
  const rgba = parseHexColor(color, field);
  const lab = srgbToOklab(rgba.r, rgba.g, rgba.b);
  out[at] = lab.L * rgba.alpha;
  out[at + 1] = lab.a * rgba.alpha;
  out[at + 2] = lab.b * rgba.alpha;
  out[at + 3] = rgba.alpha;
}

/**
 * Back from four premultiplied channels to a hex colour: alpha clamped to [0, 1] (a smooth track
 * may overshoot), L, a, b divided by it, OKLab → sRGB (clipped to the gamut) → 8-bit hex. `null`
 * when alpha is (about) zero.
 */
function unpremultiplied(values: Float64Array, at: number): string | null {
  const alpha = Math.min(1, values[at + 3]!);
  if (!(alpha >= MIN_ALPHA)) return null;
  const raw = values[at + 3]!;
  const rgb = oklabToSrgb({ L: values[at]! / raw, a: values[at + 1]! / raw, b: values[at + 2]! / raw });
  return formatHexColor({ ...rgb, alpha });
}

/**
 * The pen and brush of a morph over time: each keyframe's style at its time, and between keys a
 * blend that follows the morph's timing (the same ChannelTrack as the shape: piecewise linear in
 * time, or the C1 Hermite spline through the keys with Catmull–Rom tangents).
 *
 * - Stroke and fill colours blend in OKLab (Ottosson 2020, color/oklab.ts), premultiplied by
 *   alpha: with linear timing the in-between at local x is exactly
 *   `mixColorsOklab(key_k, key_k+1, x)` for opaque colours, and a key without fill fades the
 *   other's colour in (alpha = x) instead of blending towards black.
 * - The width is interpolated as a number: w(x) = (1 − x) w_k + x w_k+1 with linear timing
 *   (clamped at 0 where a smooth track overshoots below).
 *
 * At a keyframe's time the keyframe's own style is returned unchanged.
 */
export class MorphStyleTrack {
  readonly times: Float64Array;
  readonly keys: readonly MorphStyle[];
  private readonly track: ChannelTrack;
  private readonly scratch = new Float64Array(CHANNELS);

  /** `times` increasing (one per key), `styles` one per key, `smooth` the morph's C1 timing. */
  constructor(times: ArrayLike<number>, styles: readonly MorphStyle[], smooth = false) {
    if (styles.length !== times.length || styles.length < 2) {
      throw new AnimlabInputError("styles", styles.length, `one style per keyframe (${times.length})`);
    }
    const channels = styles.map((style, k) => {
      const where = `styles[${k}]`;
      if (!(style.strokeWidth >= 0) || !Number.isFinite(style.strokeWidth)) {
        throw new AnimlabInputError(`${where}.strokeWidth`, style.strokeWidth, "a finite number ≥ 0");
      }
      const values = new Float64Array(CHANNELS);
      premultiplied(style.stroke, `${where}.stroke`, values, STROKE);
      premultiplied(style.fill, `${where}.fill`, values, FILL);
      values[WIDTH] = style.strokeWidth;
      return values;
    });
    this.times = Float64Array.from(times);
    this.keys = styles.map((s) => ({ ...s }));
    this.track = new ChannelTrack(this.times, channels, smooth);
  }

  /** The style at `time` (clamped to the keyframe times); a keyframe's own style at its time. */
  styleAt(time: number): MorphStyle {
    const key = this.times.indexOf(time);
    if (key >= 0) return { ...this.keys[key]! };
    const { times } = this;
    if (!(time > times[0]!)) return { ...this.keys[0]! };
    if (time >= times[times.length - 1]!) return { ...this.keys[times.length - 1]! };
    const values = this.track.valueAt(time, this.scratch);
    return {
      // A stroke always has a colour: an overshoot to alpha 0 keeps the nearest key's.
      stroke: unpremultiplied(values, STROKE) ?? this.keys[this.track.locate(time).key]!.stroke,
      strokeWidth: Math.max(0, values[WIDTH]!),
      fill: unpremultiplied(values, FILL),
    };
  }
}
