import { cardinalSpline } from "../curves/cardinal.js";
import { sampleCurve } from "../curves/sampling.js";
import { AnimlabInputError } from "../errors.js";
import { ChannelTrack } from "../tracks/channelTrack.js";
import type { Anchor } from "./anchor.js";
import { applyAlignment, bestCyclicAlignment, type Outline, resampleOutline } from "./correspondence.js";
import { resampleWithHints } from "./hintResample.js";
import { chainEndOfExact, intrinsicMethod, linearMethod, type MorphMethod, vectorMethod } from "./methods.js";
import { type MorphQuality, morphQuality } from "./quality.js";

/**
 * How a Morph interpolates: `linear` (each point on a straight line), `vector` (the course's edge
 * vectors in polar form, chained from the anchor), `intrinsic` (Sederberg et al. 1993: edge lengths
 * and turning angles, closed by a least-squares length correction) or `feature-spline` (the vector
 * method on the feature points only, drawn as a Cardinal spline through them).
 */
export type MorphMethodName = "linear" | "vector" | "intrinsic" | "feature-spline";

/** One keyframe of a Morph: its time and outline. */
export interface MorphKeyframeInput {
  /** Time of the keyframe in seconds; strictly greater than the previous keyframe's. */
  time: number;
  /** The outline's points [x, y], at least 3 for a closed outline and 2 for an open one. */
  points: ReadonlyArray<readonly [number, number] | readonly number[]>;
  /** Indices of feature points. */
  features?: readonly number[];
}

/**
 * Options of a Morph: the outline kind, the interpolation method and its settings, the timing
 * between keys and how the keyframes' points are made to correspond.
 */
export interface MorphOptions {
  /** The outlines are closed polygons (the last point joins the first). */
  closed: boolean;
  /** The interpolation method (see MorphMethodName). */
  method: MorphMethodName;
  /**
   * Where the vector and intrinsic methods pin the chain of edges; default `first` (a point index
   * must be in [0, pointCount)).
   */
  anchor?: Anchor;
  /** Send the mean rotation the other way round (see rotationRule.ts). */
  flip?: boolean;
  /**
   * Between keys: `linear` (default; piecewise linear in time) or `smooth` (C1, cubic Hermite with
   * Catmull-Rom tangents over the key times).
   */
  timing?: "linear" | "smooth";
  /**
   * How the keyframes' points are matched: `index` (default; point i to point i, every key the same
   * count) or `auto` (each key resampled by arc length to `samples` points, default the largest
   * count, and closed outlines cyclically aligned); `hints` pairs [i, j] pin point i of a key to
   * point j of the next.
   */
  correspondence?: {
    mode: "index" | "auto";
    samples?: number;
    hints?: readonly (readonly [number, number])[];
  };
  /**
   * The feature-spline method's Cardinal spline: tension τ and samples per segment (grain); default
   * { tension: 0.5, grain: 12 }.
   */
  spline?: { tension: number; grain: number };
}

/**
 * One in-between of a Morph (Morph.frameAt): its points and where its chain of interpolated edges
 * ends.
 */
export interface MorphFrame {
  /** The in-between outline, flat [x0, y0, ...] (for feature-spline: the spline's samples). */
  points: Float64Array;
  /** |end of the chain of interpolated edges - its start| (0 for methods that close exactly). */
  chainGap: number;
  /**
   * The end of the chain of interpolated edges (of the feature polygon, for feature-spline): P_n
   * for a closed outline, chainGap away from P_0 (P_0 itself at a keyframe and for the linear
   * method); the last point for an open outline.
   */
  chainEnd: [number, number];
}

/**
 * Keyframe shape interpolation: two or more keyframe outlines at increasing times, made to
 * correspond (same point count; start point and direction chosen), encoded by a method into
 * channels, interpolated over time, and decoded into in-betweens. Keys are reproduced exactly at
 * their times (bit for bit: the key's own points are returned).
 */
export class Morph {
  readonly closed: boolean;
  readonly method: MorphMethodName;
  readonly times: Float64Array;
  /** The keyframes after correspondence (all the same point count). */
  readonly keys: Outline[];
  private readonly codec: MorphMethod;
  private readonly track: ChannelTrack;
  private readonly channels: Float64Array[];
  private readonly encoded: Float64Array[];
  private readonly spline: { tension: number; grain: number };
  private readonly scratch: Float64Array;
  private readonly end = new Float64Array(2);

  constructor(keyframes: readonly MorphKeyframeInput[], options: MorphOptions) {
    if (!Array.isArray(keyframes) || keyframes.length < 2) {
      throw new AnimlabInputError("keyframes", keyframes, "an array of at least 2 keyframes");
    }
    this.closed = options.closed;
    this.method = options.method;
    this.spline = options.spline ?? { tension: 0.5, grain: 12 };
    keyframes.forEach((key, k) => {
      if (typeof key.time !== "number" || !Number.isFinite(key.time))
        throw new AnimlabInputError(`keyframes[${k}].time`, key.time, "a finite number");
      if (k > 0 && !(key.time > keyframes[k - 1]!.time)) {
        throw new AnimlabInputError(
          `keyframes[${k}].time`,
          key.time,
          `greater than keyframes[${k - 1}].time (${keyframes[k - 1]!.time})`,
        );
      }
    });
    this.times = Float64Array.from(keyframes, (k) => k.time);
    let outlines = keyframes.map((key, k) => toOutline(key, k, this.closed));
    outlines = matchOutlines(outlines, this.closed, options.correspondence ?? { mode: "index" });
    if (this.method === "feature-spline") outlines = featureOutlines(outlines);
    this.keys = outlines;
    const methodOptions = {
      closed: this.closed,
      anchor: options.anchor ?? "first",
      flip: options.flip ?? false,
    };
    const n = outlines[0]!.xy.length / 2;
    if (typeof methodOptions.anchor === "number" && (methodOptions.anchor < 0 || methodOptions.anchor >= n)) {
      throw new AnimlabInputError("anchor", methodOptions.anchor, `a point index in [0, ${n - 1}]`);
    }
    this.codec =
      this.method === "linear"
        ? linearMethod(this.closed)
        : this.method === "intrinsic"
          ? intrinsicMethod(methodOptions)
          : vectorMethod(methodOptions);
    this.encoded = [];
    outlines.forEach((outline, k) => {
      const previous = k > 0 ? { xy: outlines[k - 1]!.xy, channels: this.encoded[k - 1]! } : undefined;
      this.encoded.push(this.codec.encode(outline.xy, previous));
    });
    this.channels = this.encoded;
    this.track = new ChannelTrack(this.times, this.channels, options.timing === "smooth");
    this.scratch = new Float64Array(this.channels[0]!.length);
  }

  /**
   * The keyframe pair (key, key + 1) whose interval holds `time` (clamped to the keyframe times)
   * and the local x = (time − t_key) / (t_(key+1) − t_key) in [0, 1].
   */
  keyIntervalAt(time: number): { key: number; x: number } {
    return this.track.locate(time);
  }

  /** Points per in-between outline (before the feature-spline's spline sampling). */
  get pointCount(): number {
    return this.keys[0]!.xy.length / 2;
  }

  /**
   * The in-between at `time` (clamped to the keyframe times). With `out` (2 * pointCount
   * numbers; not for feature-spline, whose spline has its own length) the points are written
   * there and returned in the frame: a playback loop then allocates nothing per frame.
   */
  frameAt(time: number, out?: Float64Array): MorphFrame {
    const size = this.keys[0]!.xy.length;
    if (out !== undefined && (out.length !== size || this.method === "feature-spline")) {
      throw new AnimlabInputError(
        "out",
        out,
        this.method === "feature-spline"
          ? "omitted for the feature-spline method (its frames are spline samples)"
          : `a Float64Array of ${size} numbers (2 * pointCount)`,
      );
    }
    const keyIndex = this.times.indexOf(time);
    let points: Float64Array;
    let chainGap = 0;
    if (keyIndex >= 0) {
      points = out ?? new Float64Array(size);
      points.set(this.keys[keyIndex]!.xy);
      chainEndOfExact(points, this.closed, this.end);
    } else {
      const { key } = this.track.locate(time);
      this.track.valueAt(time, this.scratch);
      points = out ?? new Float64Array(size);
      chainGap = this.codec.decode(
        this.scratch,
        points,
        { a: this.channels[key]!, b: this.channels[key + 1]! },
        this.end,
      );
    }
    const chainEnd: [number, number] = [this.end[0]!, this.end[1]!];
    if (this.method === "feature-spline") points = this.splineThrough(points);
    return { points, chainGap, chainEnd };
  }

  /** Quality figures of the in-between at `time` against the bracketing keyframes. */
  qualityAt(time: number): MorphQuality {
    const { key, x } = this.track.locate(time);
    const frame = this.frameAt(time);
    if (this.method === "feature-spline") {
      // Measured on the interpolated feature polygon, before the spline.
      const features = new Float64Array(this.keys[0]!.xy.length);
      const keyIndex = this.times.indexOf(time);
      let gap = 0;
      if (keyIndex >= 0) features.set(this.keys[keyIndex]!.xy);
      else {
        this.track.valueAt(time, this.scratch);
        gap = this.codec.decode(
          this.scratch,
          features,
          { a: this.channels[key]!, b: this.channels[key + 1]! },
          this.end,
        );
      }
      return morphQuality(features, this.keys[key]!.xy, this.keys[key + 1]!.xy, x, this.closed, gap);
    }
    return morphQuality(
      frame.points,
      this.keys[key]!.xy,
      this.keys[key + 1]!.xy,
      x,
      this.closed,
      frame.chainGap,
    );
  }

  private splineThrough(features: Float64Array): Float64Array {
    const n = features.length / 2;
    if (n < (this.closed ? 3 : 2)) return features;
    const points: number[][] = [];
    for (let i = 0; i < n; i++) points.push([features[2 * i]!, features[2 * i + 1]!]);
    return sampleCurve(
      cardinalSpline(points, { tension: this.spline.tension, closed: this.closed }),
      this.spline.grain,
    ).coords;
  }
}

function toOutline(key: MorphKeyframeInput, k: number, closed: boolean): Outline {
  const points = key.points;
  if (!Array.isArray(points) || points.length < (closed ? 3 : 2)) {
    throw new AnimlabInputError(`keyframes[${k}].points`, points, `at least ${closed ? 3 : 2} points`);
  }
  const xy = new Float64Array(points.length * 2);
  points.forEach((p, i) => {
    for (let axis = 0; axis < 2; axis++) {
      const v = p?.[axis];
      if (typeof v !== "number" || !Number.isFinite(v) || p.length !== 2) {
        throw new AnimlabInputError(`keyframes[${k}].points[${i}]`, p, "a point [x, y] of finite numbers");
      }
      xy[2 * i + axis] = v;
    }
  });
  const features = [...(key.features ?? [])];
  features.forEach((f, i) => {
    if (!Number.isInteger(f) || f < 0 || f >= points.length) {
      throw new AnimlabInputError(
        `keyframes[${k}].features[${i}]`,
        f,
        `a point index in [0, ${points.length - 1}]`,
      );
    }
  });
  return { xy, features: [...new Set(features)].sort((a, b) => a - b) };
}

/**
 * Makes the keyframes correspond point for point. `index`: as given (equal counts required);
 * `auto`: every key resampled along its length to the same count with its feature points kept,
 * then, for closed outlines, each key's start point and direction chosen to best match the
 * previous key (bestCyclicAlignment, O(n log n)). Hints [i, j] (point i of a key matches point j
 * of the next), in either mode, are all forced: the arcs between hints are resampled separately
 * so that every hinted pair lands on one output index (hintResample.ts); the count is
 * `samples` (default the largest point count, or more if there are more kept points). With fewer than three hints on closed outlines
 * the direction is the best alignment's (auto) or as given (index).
 */
function matchOutlines(
  outlines: Outline[],
  closed: boolean,
  correspondence: NonNullable<MorphOptions["correspondence"]>,
): Outline[] {
  const hints = correspondence.hints ?? [];
  hints.forEach((hint, h) => {
    if (!Array.isArray(hint) || hint.length !== 2)
      throw new AnimlabInputError(`correspondence.hints[${h}]`, hint, "a pair [i, j] of point indices");
    hint.forEach((value, side) => {
      if (!Number.isInteger(value) || value < 0)
        throw new AnimlabInputError(`correspondence.hints[${h}][${side}]`, value, "a point index");
      // Point i is a point of every key but the last, j of every key but the first.
      outlines.forEach((o, k) => {
        if ((side === 0 && k === outlines.length - 1) || (side === 1 && k === 0)) return;
        const count = o.xy.length / 2;
        if (value >= count)
          throw new AnimlabInputError(
            `correspondence.hints[${h}][${side}]`,
            value,
            `a point index below ${count} (keyframe ${k} has ${count} points)`,
          );
      });
    });
  });
  const count = correspondence.samples ?? Math.max(...outlines.map((o) => o.xy.length / 2));
  if (correspondence.mode === "index") {
    const n = outlines[0]!.xy.length;
    outlines.forEach((o, k) => {
      if (o.xy.length !== n) {
        throw new AnimlabInputError(
          `keyframes[${k}].points`,
          o.xy.length / 2,
          `${n / 2} points like keyframe 0 (or correspondence "auto")`,
        );
      }
    });
    if (hints.length === 0) return outlines;
    return resampleWithHints(outlines, closed, hints, correspondence.samples, []);
  }
  if (hints.length === 0) {
    const result = outlines.map((o) => resampleOutline(o, closed, count));
    if (closed) {
      for (let k = 1; k < result.length; k++)
        result[k] = applyAlignment(result[k]!, bestCyclicAlignment(result[k - 1]!.xy, result[k]!.xy));
    }
    return result;
  }
  // One or two hints leave a closed outline's direction open: take the best alignment's
  // (between the keys as given, resampled to the same count).
  const reversed: boolean[] = [];
  if (closed && new Set(hints.map(([i, j]) => `${i},${j}`)).size < 3) {
    const plain = outlines.map((o) => resampleOutline(o, closed, count));
    for (let k = 1; k < plain.length; k++)
      reversed.push(bestCyclicAlignment(plain[k - 1]!.xy, plain[k]!.xy).reversed);
  }
  return resampleWithHints(outlines, closed, hints, correspondence.samples, reversed);
}

/** The feature-spline method interpolates only the feature points (all points if none are marked). */
function featureOutlines(outlines: Outline[]): Outline[] {
  const counts = outlines.map((o) => (o.features.length > 0 ? o.features.length : o.xy.length / 2));
  counts.forEach((c, k) => {
    if (c !== counts[0])
      throw new AnimlabInputError(
        `keyframes[${k}].features`,
        c,
        `${counts[0]} feature points like keyframe 0`,
      );
  });
  return outlines.map((o) => {
    if (o.features.length === 0) return o;
    const xy = new Float64Array(o.features.length * 2);
    o.features.forEach((f, i) => {
      xy[2 * i] = o.xy[2 * f]!;
      xy[2 * i + 1] = o.xy[2 * f + 1]!;
    });
    return { xy, features: o.features.map((_, i) => i) };
  });
}
