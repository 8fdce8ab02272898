import { type Anchor, anchorPoint, moveAnchorTo } from "./anchor.js";
import { closeByLengthCorrection, closureWeights } from "./closure.js";
import { edgeCount, edgePolar, wrapAngle } from "./polygon.js";
import { meanRotation, unwrapTowards } from "./rotationRule.js";

/**
 * A morphing method as a codec: a keyframe shape is encoded as a vector of channels, channels
 * are interpolated over time (ChannelTrack), and an in-between is decoded from them. Angles of
 * a keyframe are unwrapped against the previous keyframe (rotationRule.ts), so that several
 * keyframes turn continuously.
 */
export interface MorphMethod {
  readonly name: "linear" | "vector" | "intrinsic";
  channelCount(points: number): number;
  encode(xy: Float64Array, previous?: { xy: Float64Array; channels: Float64Array }): Float64Array;
  /**
   * Writes the in-between into `out` (2n numbers) and the end of its chain of edges into `end`
   * (2 numbers: P_n for a closed outline, the last point for an open one), and returns the
   * closure gap |P_n − P_0| (0 if it closes, and for an open outline).
   */
  decode(
    channels: Float64Array,
    out: Float64Array,
    bracket: { a: Float64Array; b: Float64Array },
    end: Float64Array,
  ): number;
}

export interface MethodOptions {
  closed: boolean;
  anchor: Anchor;
  flip: boolean;
}

/** Linear interpolation of corresponding points: P_i(t) = (1 - t) P0_i + t P1_i. */
export function linearMethod(closed: boolean): MorphMethod {
  return {
    name: "linear",
    channelCount: (n) => 2 * n,
    encode: (xy) => Float64Array.from(xy),
    decode(channels, out, _bracket, end) {
      out.set(channels);
      chainEndOfExact(out, closed, end);
      return 0;
    },
  };
}

/**
 * The course's vector linear interpolation: each edge P(i+1) - P(i) in polar form (r_i,
 * theta_i); r and theta are interpolated linearly (theta unwrapped by the mean-rotation rule)
 * and the edges are chained head to tail from the anchor, itself interpolated linearly.
 * Channels: [anchor x, anchor y, r_0 .. r_(m-1), theta_0 .. theta_(m-1)], m edges (n for a
 * closed outline, n - 1 open). A closed outline is drawn from the first n chained points; the
 * chain of all n edges ends at P_n, and the closure gap is |P_n - P_0|, how far it misses its start.
 */
export function vectorMethod(options: MethodOptions): MorphMethod {
  const { closed, anchor, flip } = options;
  return {
    name: "vector",
    channelCount: (n) => 2 + 2 * edgeCount(n, closed),
    encode(xy, previous) {
      const n = xy.length / 2;
      const m = edgeCount(n, closed);
      const channels = new Float64Array(2 + 2 * m);
      const [ax, ay] = anchorPoint(xy, anchor);
      channels[0] = ax;
      channels[1] = ay;
      const lengths = channels.subarray(2, 2 + m);
      const angles = channels.subarray(2 + m, 2 + 2 * m);
      edgePolar(xy, closed, lengths, angles);
      if (previous) {
        const pl = previous.channels.subarray(2, 2 + m);
        const pa = previous.channels.subarray(2 + m, 2 + 2 * m);
        const phi = meanRotation(pl, pa, lengths, angles, flip);
        unwrapTowards(pa, Float64Array.from(angles), phi, angles);
      }
      return channels;
    },
    decode(channels, out, _bracket, end) {
      const n = out.length / 2;
      const m = edgeCount(n, closed);
      let x = 0;
      let y = 0;
      out[0] = 0;
      out[1] = 0;
      for (let i = 0; i < m; i++) {
        x += channels[2 + i]! * Math.cos(channels[2 + m + i]!);
        y += channels[2 + i]! * Math.sin(channels[2 + m + i]!);
        if (i + 1 < n) {
          out[2 * (i + 1)] = x;
          out[2 * (i + 1) + 1] = y;
        }
      }
      const gap = closed ? Math.hypot(x, y) : 0;
      moveAnchorTo(out, anchor, channels[0]!, channels[1]!);
      // The chain was built from P_0 = (0, 0): the anchor's translation is where P_0 went.
      end[0] = x + out[0]!;
      end[1] = y + out[1]!;
      return gap;
    },
  };
}

/**
 * Intrinsic shape blending (Sederberg, Gao, Wang, Mu, "2-D shape blending: an intrinsic
 * solution to the vertex path problem", SIGGRAPH 1993): interpolate the edge lengths L_i and
 * the turning angles tau_i at the vertices (tau_i = wrap(alpha_i - alpha_(i-1))), with the
 * first edge's direction alpha_0 unwrapped by the mean-rotation rule; rebuild the edge
 * directions alpha_i = alpha_0 + tau_1 + ... + tau_i; for a closed outline adjust the lengths by
 * the paper's least-squares correction so that the polygon closes (closure.ts).
 * Channels: [anchor x, anchor y, alpha_0, L_0 .. L_(m-1), tau_1 .. tau_(m-1)].
 */
export function intrinsicMethod(options: MethodOptions): MorphMethod {
  const { closed, anchor, flip } = options;
  let scratch = intrinsicScratch(0);
  return {
    name: "intrinsic",
    channelCount: (n) => 3 + 2 * edgeCount(n, closed) - 1,
    encode(xy, previous) {
      const n = xy.length / 2;
      const m = edgeCount(n, closed);
      const channels = new Float64Array(3 + 2 * m - 1);
      const [ax, ay] = anchorPoint(xy, anchor);
      channels[0] = ax;
      channels[1] = ay;
      const lengths = channels.subarray(3, 3 + m);
      const angles = new Float64Array(m);
      edgePolar(xy, closed, lengths, angles);
      for (let i = 1; i < m; i++) channels[3 + m + i - 1] = wrapAngle(angles[i]! - angles[i - 1]!);
      let alpha0 = angles[0]!;
      if (previous) {
        const previousAngles = new Float64Array(m);
        const previousLengths = new Float64Array(m);
        edgePolar(previous.xy, closed, previousLengths, previousAngles);
        const phi = meanRotation(previousLengths, previousAngles, lengths, angles, flip);
        // The previous key's alpha_0 may itself be unwrapped (several keyframes): continue from it.
        alpha0 = previous.channels[2]! + phi + wrapAngle(angles[0]! - previousAngles[0]! - phi);
      }
      channels[2] = alpha0;
      return channels;
    },
    decode(channels, out, bracket, end) {
      const n = out.length / 2;
      const m = edgeCount(n, closed);
      if (scratch.lengths.length !== m) scratch = intrinsicScratch(m);
      const { lengths, cos, sin } = scratch;
      lengths.set(channels.subarray(3, 3 + m));
      // alpha_i = alpha_0 + tau_1 + ... + tau_i; cos and sin once per edge, shared by the closure and the chain.
      let alpha = channels[2]!;
      for (let i = 0; i < m; i++) {
        if (i > 0) alpha += channels[3 + m + i - 1]!;
        cos[i] = Math.cos(alpha);
        sin[i] = Math.sin(alpha);
      }
      let gap = 0;
      if (closed) {
        // The weights depend only on the bracketing keys: cached per pair.
        if (scratch.pairA !== bracket.a || scratch.pairB !== bracket.b) {
          closureWeights(bracket.a.subarray(3, 3 + m), bracket.b.subarray(3, 3 + m), scratch.weights);
          scratch.pairA = bracket.a;
          scratch.pairB = bracket.b;
        }
        gap = closeByLengthCorrection(lengths, cos, sin, scratch.weights);
      }
      let x = 0;
      let y = 0;
      out[0] = 0;
      out[1] = 0;
      for (let i = 0; i < m; i++) {
        x += lengths[i]! * cos[i]!;
        y += lengths[i]! * sin[i]!;
        if (i + 1 < n) {
          out[2 * (i + 1)] = x;
          out[2 * (i + 1) + 1] = y;
        }
      }
      moveAnchorTo(out, anchor, channels[0]!, channels[1]!);
      end[0] = x + out[0]!;
      end[1] = y + out[1]!;
      return gap;
    },
  };
}

/** Per-frame work arrays of the intrinsic decoder (allocated once per point count). */
interface IntrinsicScratch {
  lengths: Float64Array;
  cos: Float64Array;
  sin: Float64Array;
  weights: Float64Array;
  pairA: Float64Array | null;
  pairB: Float64Array | null;
}

function intrinsicScratch(m: number): IntrinsicScratch {
  return {
    lengths: new Float64Array(m),
    cos: new Float64Array(m),
    sin: new Float64Array(m),
    weights: new Float64Array(m),
    pairA: null,
    pairB: null,
  };
}

/**
 * The chain end of an outline that closes exactly (a keyframe, a linear in-between): P_0 for a
 * closed outline, the last point for an open one.
 */
export function chainEndOfExact(xy: Float64Array, closed: boolean, end: Float64Array): void {
  const k = closed ? 0 : xy.length - 2;
  end[0] = xy[k]!;
  end[1] = xy[k + 1]!;
}
