import { AnimlabInputError } from "../errors.js";
import type { Outline } from "./correspondence.js";

/**
 * Segment-wise resampling that forces every correspondence hint to match.
 *
 * Each keyframe is parameterised by its normalised arc length s in [0, 1) (closed, from point 0)
 * or [0, 1] (open). The hints [i, j] of a pair of consecutive keys k, k + 1 define a monotone
 * piecewise-linear map phi_k from key k's s to key k + 1's s through the hinted pairs
 * (s_k(i), s_(k+1)(j)); for an open polyline the ends are extra pairs (0, 0) and (1, 1). Between
 * hints, phi_k is linear in arc length, so each arc of key k between consecutive hints is spread
 * evenly over the matching arc of key k + 1 (the usual "equal fraction of the arc" rule of shape
 * hints). For a closed outline phi_k runs forward, or backwards when key k + 1 goes round the
 * other way: three or more hints decide the direction by their order; with one or two the
 * caller's choice (the best cyclic alignment) is used. Hints whose order differs between the
 * two outlines (crossing hints) cannot be matched by any monotone map: they are refused.
 *
 * Every kept point (hinted points, feature points, point 0 of key 0 for a closed outline, the
 * ends of an open one) is carried to key 0's parameter u by the inverse maps and becomes a
 * breakpoint; a hinted pair is one breakpoint. Breakpoints are sorted by u, and the output
 * samples (`requested`, by default the largest point count or the breakpoint count if larger) are shared among the arcs between consecutive breakpoints: one for the
 * breakpoint itself, the rest in proportion to the arc's normalised length averaged over the
 * keys (largest remainders first), placed at equal steps of the arc inside every key. A
 * breakpoint is written as the key's own point when it is one of the key's kept points (exact,
 * no rounding), otherwise as the point at its mapped arc length. So hinted point i of key k and
 * point j of key k + 1 have the same output index and their exact positions.
 */
export function resampleWithHints(
  outlines: readonly Outline[],
  closed: boolean,
  hints: readonly (readonly [number, number])[],
  /** Output points; default the largest point count, or the count of breakpoints if that is more. */
  requested: number | undefined,
  /** For closed outlines with fewer than three hints: whether key k + 1 runs the other way (per pair). */
  reversedGuess: readonly boolean[],
): Outline[] {
  const keys = outlines.map((o) => new ArcLength(o.xy, closed));
  const pairs = dedupeHints(hints);
  const maps: PiecewiseMap[] = [];
  for (let k = 0; k + 1 < outlines.length; k++) {
    maps.push(pairMap(keys[k]!, keys[k + 1]!, pairs, closed, reversedGuess[k] ?? false, k));
  }
  // Kept points of each key, and their classes (a hinted pair is one class): union-find on (key, point).
  const id = (k: number, p: number) => `${k}:${p}`;
  const parent = new Map<string, string>();
  const find = (x: string): string => {
    let r = x;
    while (parent.get(r) !== r) r = parent.get(r)!;
    parent.set(x, r);
    return r;
  };
  const keep = (k: number, p: number) => {
    if (!parent.has(id(k, p))) parent.set(id(k, p), id(k, p));
  };
  const union = (a: string, b: string) => {
    const ra = find(a);
    const rb = find(b);
    if (ra !== rb) parent.set(rb, ra);
  };
  outlines.forEach((o, k) => {
    for (const f of o.features) keep(k, f);
    const n = o.xy.length / 2;
    if (!closed) {
      keep(k, 0);
      keep(k, n - 1);
      if (k > 0) {
        union(id(k - 1, 0), id(k, 0));
        union(id(k - 1, outlines[k - 1]!.xy.length / 2 - 1), id(k, n - 1));
      }
    }
  });
  if (closed) keep(0, 0);
  for (let k = 0; k + 1 < outlines.length; k++) {
    for (const [i, j] of pairs) {
      keep(k, i);
      keep(k + 1, j);
      union(id(k, i), id(k + 1, j));
    }
  }
  // One breakpoint per class: its parameter u on key 0, and its members per key.
  const classes = new Map<string, { u: number; members: Map<number, number> }>();
  for (const member of parent.keys()) {
    const root = find(member);
    const [k, p] = member.split(":").map(Number) as [number, number];
    let entry = classes.get(root);
    if (!entry) {
      entry = { u: Number.NaN, members: new Map() };
      classes.set(root, entry);
    }
    entry.members.set(k, p);
  }
  for (const entry of classes.values()) {
    const k = Math.min(...entry.members.keys());
    let s = keys[k]!.s(entry.members.get(k)!);
    for (let q = k - 1; q >= 0; q--) s = maps[q]!.inverse(s);
    entry.u = closed ? s - Math.floor(s) : s;
  }
  const breakpoints = [...classes.values()].sort((a, b) => a.u - b.u);
  const b = breakpoints.length;
  const count = requested ?? Math.max(b, ...outlines.map((o) => o.xy.length / 2));
  if (count < b) {
    throw new AnimlabInputError(
      "correspondence.samples",
      count,
      `at least ${b} (the hinted, feature and end points that are kept)`,
    );
  }
  // s of every breakpoint on every key: exact for the key's own kept points, mapped otherwise.
  const sOf = breakpoints.map((bp) => {
    const out = new Float64Array(outlines.length);
    let s = bp.u;
    for (let k = 0; k < outlines.length; k++) {
      if (k > 0) s = maps[k - 1]!.forward(s);
      const own = bp.members.get(k);
      if (own !== undefined) s = keys[k]!.s(own);
      out[k] = s;
    }
    return out;
  });
  // Direction of each key relative to key 0.
  const direction = [1];
  for (let k = 0; k < maps.length; k++) direction.push(direction[k]! * maps[k]!.direction);
  // Arc a runs from breakpoint a to a + 1 (cyclically when closed); its length on key k, >= 0.
  const arcs = closed ? b : b - 1;
  const arcLength = (a: number, k: number) => {
    const from = sOf[a]![k]!;
    const to = sOf[(a + 1) % b]![k]!;
    let d = direction[k]! * (to - from);
    if (closed) {
      d -= Math.floor(d);
      // Two breakpoints at the same place, a rounding apart, are an empty arc, not a whole turn.
      if (b === 1) d = 1;
      else if (1 - d < 1e-12) d = 0;
    }
    return Math.max(0, d);
  };
  const weights = new Float64Array(arcs);
  for (let a = 0; a < arcs; a++) {
    for (let k = 0; k < outlines.length; k++) weights[a]! += arcLength(a, k) / outlines.length;
  }
  const inside = largestRemainder(weights, count - b);
  return outlines.map((outline, k) => {
    const key = keys[k]!;
    const xy = new Float64Array(2 * count);
    const features: number[] = [];
    let w = 0;
    const writeBreakpoint = (a: number) => {
      features.push(w);
      const own = breakpoints[a]!.members.get(k);
      if (own !== undefined) {
        xy[2 * w] = outline.xy[2 * own]!;
        xy[2 * w + 1] = outline.xy[2 * own + 1]!;
      } else key.pointAt(sOf[a]![k]!, xy, w);
      w++;
    };
    for (let a = 0; a < arcs; a++) {
      writeBreakpoint(a);
      const length = arcLength(a, k);
      const from = sOf[a]![k]!;
      const steps = inside[a]! + 1;
      for (let j = 1; j < steps; j++) {
        key.pointAt(from + (direction[k]! * length * j) / steps, xy, w);
        w++;
      }
    }
    if (!closed) writeBreakpoint(b - 1);
    return { xy, features };
  });
}

/** Hints without repeats; a point hinted twice with different partners is refused. */
function dedupeHints(hints: readonly (readonly [number, number])[]): Hint[] {
  const out: Hint[] = [];
  const byFirst = new Map<number, number>();
  const bySecond = new Map<number, number>();
  hints.forEach(([i, j], h) => {
    const a = byFirst.get(i);
    const b = bySecond.get(j);
    if (a !== undefined || b !== undefined) {
      const other = a ?? b!;
      if (hints[other]![0] === i && hints[other]![1] === j) return;
      throw new AnimlabInputError(
        `correspondence.hints[${h}]`,
        [i, j],
        `a pair whose points are not already hinted (hints[${other}] is [${hints[other]![0]}, ${hints[other]![1]}]); got [${i}, ${j}]`,
      );
    }
    byFirst.set(i, h);
    bySecond.set(j, h);
    out.push([i, j, h]);
  });
  return out;
}

/** A hint [i, j] and its index in the scene's list. */
type Hint = [i: number, j: number, index: number];

/** Cumulative arc length of an outline, normalised to [0, 1] (uniform in the index if all points coincide). */
class ArcLength {
  private readonly cumulative: Float64Array;
  private readonly n: number;

  constructor(
    private readonly xy: Float64Array,
    private readonly closed: boolean,
  ) {
    const n = xy.length / 2;
    this.n = n;
    const edges = closed ? n : n - 1;
    const cumulative = new Float64Array(edges + 1);
    for (let e = 0; e < edges; e++) {
      const q = (e + 1) % n;
      cumulative[e + 1] =
        cumulative[e]! + Math.hypot(xy[2 * q]! - xy[2 * e]!, xy[2 * q + 1]! - xy[2 * e + 1]!);
    }
    const total = cumulative[edges]!;
    for (let e = 0; e <= edges; e++) cumulative[e] = total > 0 ? cumulative[e]! / total : e / edges;
    this.cumulative = cumulative;
  }

  /** Normalised arc length of point p. */
  s(p: number): number {
    return this.cumulative[p]!;
  }

  /** Writes the point at normalised arc length s (taken mod 1 when closed) into out[2w], out[2w + 1]. */
  pointAt(s: number, out: Float64Array, w: number): void {
    const c = this.cumulative;
    const edges = c.length - 1;
    let t = this.closed ? s - Math.floor(s) : Math.min(1, Math.max(0, s));
    if (t > 1) t = 1;
    // The edge e with c[e] <= t < c[e + 1] (binary search).
    let lo = 0;
    let hi = edges - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (c[mid]! <= t) lo = mid;
      else hi = mid - 1;
    }
    const span = c[lo + 1]! - c[lo]!;
    const x = span > 0 ? Math.min(1, (t - c[lo]!) / span) : 0;
    const p = lo;
    const q = (lo + 1) % this.n;
    const { xy } = this;
    out[2 * w] = xy[2 * p]! + x * (xy[2 * q]! - xy[2 * p]!);
    out[2 * w + 1] = xy[2 * p + 1]! + x * (xy[2 * q + 1]! - xy[2 * p + 1]!);
  }
}

/**
 * A monotone piecewise-linear map through knots (x_m, y_m), x increasing over one period
 * [x_0, x_0 + 1] when closed (y then spans y_0 to y_0 + direction), or over [0, 1] when open.
 */
class PiecewiseMap {
  constructor(
    private readonly x: Float64Array,
    private readonly y: Float64Array,
    readonly direction: 1 | -1,
    private readonly closed: boolean,
  ) {}

  forward(s: number): number {
    return this.evaluate(this.x, this.y, s, 1);
  }

  inverse(s: number): number {
    return this.evaluate(this.y, this.x, s, this.direction);
  }

  private evaluate(from: Float64Array, to: Float64Array, s: number, sign: 1 | -1): number {
    const last = from.length - 1;
    let v = s;
    if (this.closed) {
      // Bring v into the period that starts at from[0] (from runs in the direction `sign`).
      const d = sign * (v - from[0]!);
      v = from[0]! + sign * (d - Math.floor(d));
    }
    let m = 0;
    while (m < last - 1 && sign * (from[m + 1]! - v) <= 0) m++;
    const span = from[m + 1]! - from[m]!;
    const x = span !== 0 ? (v - from[m]!) / span : 0;
    const out = to[m]! + x * (to[m + 1]! - to[m]!);
    return this.closed ? out - Math.floor(out) : out;
  }
}

/** phi_k for keys a -> b from the hints; refuses crossing hints at their index. */
function pairMap(
  a: ArcLength,
  b: ArcLength,
  hints: readonly Hint[],
  closed: boolean,
  reversedGuess: boolean,
  k: number,
): PiecewiseMap {
  const crossing = (h: number) =>
    new AnimlabInputError(
      `correspondence.hints[${hints[h]![2]}]`,
      hints[h]!.slice(0, 2),
      `in the same order along keyframes[${k}] and keyframes[${k + 1}] as the hints before it ([${hints[h]![0]}, ${hints[h]![1]}] crosses them; hints may not cross)`,
    );
  if (!closed) {
    const knots: [number, number, number][] = [
      [0, 0, -1],
      [1, 1, -1],
    ];
    for (let h = 0; h < hints.length; h++) {
      const [i, j] = hints[h]!;
      const knot: [number, number, number] = [a.s(i), b.s(j), h];
      const isEnd = (s: number) => s === 0 || s === 1;
      if ((isEnd(knot[0]) || isEnd(knot[1])) && knot[0] !== knot[1]) {
        throw new AnimlabInputError(
          `correspondence.hints[${hints[h]![2]}]`,
          [i, j],
          `an end of an open polyline matched to the same end of the next keyframe, or two inner points (ends stay ends; [${i}, ${j}] on keyframes[${k}] and keyframes[${k + 1}])`,
        );
      }
      if (isEnd(knot[0])) continue;
      knots.push(knot);
      knots.sort((p, q) => p[0] - q[0]);
      for (let m = 1; m < knots.length; m++) if (knots[m]![1] < knots[m - 1]![1]) throw crossing(h);
    }
    return new PiecewiseMap(
      Float64Array.from(knots, (q) => q[0]),
      Float64Array.from(knots, (q) => q[1]),
      1,
      false,
    );
  }
  // Closed: pick the direction in which every hint prefix is cyclically monotone.
  let direction: 1 | -1 = reversedGuess ? -1 : 1;
  const ordered = (count: number, dir: 1 | -1) => {
    const knots = hints.slice(0, count).map(([i, j]) => [a.s(i), b.s(j)] as const);
    knots.sort((p, q) => p[0] - q[0]);
    let turns = 0;
    for (let m = 0; m < knots.length; m++) {
      const next = knots[(m + 1) % knots.length]!;
      if (dir * (next[1] - knots[m]![1]) < 0) turns++;
    }
    return knots.length <= 1 || turns <= 1;
  };
  for (let h = 2; h < hints.length; h++) {
    const forward = ordered(h + 1, 1);
    const backward = ordered(h + 1, -1);
    if (!forward && !backward) throw crossing(h);
    if (h === 2) direction = forward ? 1 : -1;
    else if ((direction === 1 && !forward) || (direction === -1 && !backward)) throw crossing(h);
  }
  const knots = hints.map(([i, j]) => [a.s(i), b.s(j)] as const).sort((p, q) => p[0] - q[0]);
  const x = new Float64Array(knots.length + 1);
  const y = new Float64Array(knots.length + 1);
  knots.forEach(([s, t], m) => {
    x[m] = s;
    if (m === 0) y[m] = t;
    else {
      // Continue y from the previous knot in the chosen direction, within one turn.
      let d = direction * (t - y[m - 1]!);
      d -= Math.floor(d);
      y[m] = y[m - 1]! + direction * d;
    }
  });
  x[knots.length] = x[0]! + 1;
  y[knots.length] = y[0]! + direction;
  return new PiecewiseMap(x, y, direction, true);
}

/** Shares `total` integer samples among arcs in proportion to their weights (largest remainders first). */
function largestRemainder(weights: Float64Array, total: number): Int32Array {
  const sum = weights.reduce((s, v) => s + v, 0);
  const shares = Array.from(weights, (w) => (sum > 0 ? (total * w) / sum : total / weights.length));
  const out = Int32Array.from(shares, Math.floor);
  let left = total - out.reduce((s, v) => s + v, 0);
  const order = shares
    .map((s, i) => [s - Math.floor(s), i] as const)
    .sort((p, q) => q[0] - p[0] || p[1] - q[1]);
  for (let m = 0; left > 0; m = (m + 1) % order.length, left--) out[order[m]![1]]!++;
  return out;
}
