import { signedArea, vertexCentroid } from "./polygon.js";

/**
 * One outline of an SVG shape as interpolatePaths works on it: flat points [x0, y0, ...] and
 * whether the last point joins the first (a closed ring does not repeat its first point).
 */
export interface PathRing {
  xy: Float64Array;
  closed: boolean;
}

/** Edge i of a ring runs from point i to point i + 1 (to point 0 for the closing edge). */
function edgeLength(ring: PathRing, i: number, n: number): number {
  const j = i + 1 === n ? 0 : i + 1;
  return Math.hypot(ring.xy[2 * j]! - ring.xy[2 * i]!, ring.xy[2 * j + 1]! - ring.xy[2 * i + 1]!);
}

/**
 * The ring with `extra[i]` points inserted on edge i at equal steps, p_i + (p_(i+1) - p_i) k / (extra[i] + 1):
 * every original point kept, every new point on an original edge, so the geometry is unchanged.
 */
function insertPoints(ring: PathRing, extra: ArrayLike<number>): PathRing {
  const n = ring.xy.length / 2;
  const edges = ring.closed ? n : n - 1;
  let total = n;
  for (let i = 0; i < edges; i++) total += extra[i]!;
  const out = new Float64Array(2 * total);
  let w = 0;
  for (let i = 0; i < n; i++) {
    const x0 = ring.xy[2 * i]!;
    const y0 = ring.xy[2 * i + 1]!;
    out[w++] = x0;
    out[w++] = y0;
    if (i >= edges) continue;
    const j = i + 1 === n ? 0 : i + 1;
    const dx = ring.xy[2 * j]! - x0;
    const dy = ring.xy[2 * j + 1]! - y0;
    const parts = extra[i]! + 1;
    for (let k = 1; k < parts; k++) {
      out[w++] = x0 + (dx * k) / parts;
      out[w++] = y0 + (dy * k) / parts;
    }
  }
  return { xy: out, closed: ring.closed };
}

/** Splits every edge longer than maxSegmentLength into ceil(length / maxSegmentLength) equal parts (flubber's bisect, without its halving). */
export function densifyRing(ring: PathRing, maxSegmentLength: number): PathRing {
  if (!(maxSegmentLength > 0) || maxSegmentLength === Number.POSITIVE_INFINITY) return ring;
  const n = ring.xy.length / 2;
  const edges = ring.closed ? n : n - 1;
  const extra = new Float64Array(Math.max(edges, 0));
  for (let i = 0; i < edges; i++)
    extra[i] = Math.max(0, Math.ceil(edgeLength(ring, i, n) / maxSegmentLength) - 1);
  return insertPoints(ring, extra);
}

/**
 * The ring with `count` points (count ≥ its own): the points to add are shared among the edges in
 * proportion to their lengths (largest remainders first, then the lower index), and inserted at
 * equal steps on each edge. A ring of one point (or of zero length) repeats its first point.
 */
export function ringWithCount(ring: PathRing, count: number): PathRing {
  const n = ring.xy.length / 2;
  const add = count - n;
  if (add <= 0) return ring;
  const edges = ring.closed ? n : n - 1;
  const lengths = new Float64Array(Math.max(edges, 1));
  let total = 0;
  for (let i = 0; i < edges; i++) {
    lengths[i] = edgeLength(ring, i, n);
    total += lengths[i]!;
  }
  if (edges === 0 || total === 0) {
    const out = new Float64Array(2 * count);
    for (let i = 0; i < count; i++) {
      out[2 * i] = ring.xy[0]!;
      out[2 * i + 1] = ring.xy[1]!;
    }
    return { xy: out, closed: ring.closed };
  }
  const extra = new Float64Array(edges);
  const remainders: [number, number][] = [];
  let given = 0;
  for (let i = 0; i < edges; i++) {
    const share = (add * lengths[i]!) / total;
    extra[i] = Math.floor(share);
    given += extra[i]!;
    remainders.push([share - extra[i]!, i]);
  }
  remainders.sort((a, b) => b[0] - a[0] || a[1] - b[1]);
  for (let k = 0; given < add; k++, given++) extra[remainders[k % edges]![1]]!++;
  return insertPoints(ring, extra);
}

/** The same ring the other way round (point order reversed; same geometry). */
export function reverseRing(ring: PathRing): PathRing {
  const n = ring.xy.length / 2;
  const out = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    out[2 * i] = ring.xy[2 * (n - 1 - i)]!;
    out[2 * i + 1] = ring.xy[2 * (n - 1 - i) + 1]!;
  }
  return { xy: out, closed: ring.closed };
}

/** The ring turned counter-clockwise (signed area ≥ 0) when `counterClockwise`, clockwise otherwise. */
export function orientRing(ring: PathRing, counterClockwise: boolean): PathRing {
  if (!ring.closed) return ring;
  const area = signedArea(ring.xy, true);
  return area !== 0 && area > 0 !== counterClockwise ? reverseRing(ring) : ring;
}

/** A closed ring opened at point `start`: start, start + 1, ..., start − 1, start again (the same outline as a polyline). */
export function openRingAt(ring: PathRing, start: number): PathRing {
  const n = ring.xy.length / 2;
  const out = new Float64Array(2 * (n + 1));
  for (let i = 0; i <= n; i++) {
    const j = (start + i) % n;
    out[2 * i] = ring.xy[2 * j]!;
    out[2 * i + 1] = ring.xy[2 * j + 1]!;
  }
  return { xy: out, closed: false };
}

/** `count` copies of one point: the ring a hole grows from or shrinks to. */
export function pointRing(x: number, y: number, count: number, closed: boolean): PathRing {
  const xy = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    xy[2 * i] = x;
    xy[2 * i + 1] = y;
  }
  return { xy, closed };
}

/** The ring's vertex centroid (the mean of its points). */
export function ringCentroid(ring: PathRing): [number, number] {
  return vertexCentroid(ring.xy);
}
