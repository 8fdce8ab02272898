import { AnimlabInputError } from "../errors.js";

/**
 * Interpolation over time of keyframe states stored as channel vectors (all keys the same
 * length): piecewise linear, or C1 smooth by cubic Hermite segments with Catmull-Rom tangents
 * for non-uniform key times, m_k = (v_(k+1) - v_(k-1)) / (t_(k+1) - t_(k-1)) (one-sided at the
 * first and last key). Both reproduce every key exactly at its time (the Hermite basis is
 * 1, 0, 0, 0 at x = 0 and 0, 0, 1, 0 at x = 1).
 */
export class ChannelTrack {
  readonly times: Float64Array;
  readonly keys: Float64Array[];
  readonly smooth: boolean;
  private readonly tangents: Float64Array[];

  constructor(times: ArrayLike<number>, keys: Float64Array[], smooth: boolean) {
    if (times.length !== keys.length || keys.length < 2) {
      throw new AnimlabInputError("keyframes", keys.length, "at least 2 keyframes, one time each");
    }
    this.times = Float64Array.from(times);
    this.keys = keys;
    this.smooth = smooth;
    const count = keys.length;
    const width = keys[0]!.length;
    this.tangents = keys.map((_, k) => {
      const m = new Float64Array(width);
      const lo = Math.max(0, k - 1);
      const hi = Math.min(count - 1, k + 1);
      const dt = this.times[hi]! - this.times[lo]!;
      for (let c = 0; c < width; c++) m[c] = (keys[hi]![c]! - keys[lo]![c]!) / dt;
      return m;
    });
  }

  /** The key interval [k, k+1] holding `time` (clamped) and the local x in [0, 1]. */
  locate(time: number): { key: number; x: number } {
    const { times } = this;
    const last = times.length - 1;
    if (!(time > times[0]!)) return { key: 0, x: 0 };
    if (time >= times[last]!) return { key: last - 1, x: 1 };
    let key = 0;
    while (key < last - 1 && times[key + 1]! <= time) key++;
    return { key, x: (time - times[key]!) / (times[key + 1]! - times[key]!) };
  }

  /** The state at `time`, written into `out`. */
  valueAt(time: number, out: Float64Array): Float64Array {
    const { key, x } = this.locate(time);
    const a = this.keys[key]!;
    const b = this.keys[key + 1]!;
    if (!this.smooth) {
      for (let c = 0; c < a.length; c++) out[c] = (1 - x) * a[c]! + x * b[c]!;
      return out;
    }
    const h = this.times[key + 1]! - this.times[key]!;
    const ma = this.tangents[key]!;
    const mb = this.tangents[key + 1]!;
    const x2 = x * x;
    const x3 = x2 * x;
    const h00 = 2 * x3 - 3 * x2 + 1;
    const h10 = x3 - 2 * x2 + x;
    const h01 = -2 * x3 + 3 * x2;
    const h11 = x3 - x2;
    for (let c = 0; c < a.length; c++)
      out[c] = h00 * a[c]! + h10 * h * ma[c]! + h01 * b[c]! + h11 * h * mb[c]!;
    return out;
  }
}
