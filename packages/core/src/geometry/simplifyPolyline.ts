import { AnimlabInputError } from "../errors.js";

/** Options of {@link simplifyPolyline}. */
export interface SimplifyOptions {
  /**
   * Keep every point farther than this from the simplified line (Ramer–Douglas–Peucker's ε, in
   * the points' units). Default 0: stop only at the point budget.
   */
  tolerance?: number;
  /** At most this many points (≥ 2 open, ≥ 3 closed). Default: no budget. */
  maxPoints?: number;
  /** The points form a closed outline (the last joins the first). Default false. */
  closed?: boolean;
}

/**
 * Simplifies a freehand stroke (flat [x0, y0, x1, y1, …]) to its most significant points by
 * Ramer–Douglas–Peucker (Ramer 1972; Douglas and Peucker 1973), taken greedily: starting from
 * the end points (for a closed outline, the first point and the point farthest from it), the
 * point farthest from the chord of its piece is inserted next, over all pieces, until every
 * point is within `tolerance` of the chord of its piece or `maxPoints` are kept. So a budget of
 * k keeps the k points RDP would rank first, and with no budget the result is classic RDP's at
 * ε = tolerance. Distances are to the chord as a segment (its ends when the foot falls outside).
 *
 * Returns the kept indices in increasing order. O(n log n) typical, O(n²) worst case (a
 * spiral), n the number of points; no allocation per inserted point beyond the heap's growth.
 */
export function simplifyPolyline(points: ArrayLike<number>, options: SimplifyOptions = {}): Uint32Array {
  const closed = options.closed ?? false;
  const tolerance = options.tolerance ?? 0;
  if (!(tolerance >= 0) || !Number.isFinite(tolerance))
    throw new AnimlabInputError("tolerance", options.tolerance, "a finite number ≥ 0");
  const n = Math.floor(points.length / 2);
  if (points.length !== 2 * n)
    throw new AnimlabInputError("points", points.length, "an even count of coordinates (x, y pairs)");
  for (let i = 0; i < points.length; i++) {
    if (!Number.isFinite(points[i]!))
      throw new AnimlabInputError(`points[${i}]`, points[i], "a finite number");
  }
  const least = closed ? 3 : 2;
  const budget = options.maxPoints ?? n;
  if (!Number.isInteger(budget) || budget < least)
    throw new AnimlabInputError("maxPoints", options.maxPoints, `an integer ≥ ${least}`);
  if (n <= least || n <= 2) return Uint32Array.from({ length: n }, (_, i) => i);

  const keep = new Uint8Array(n);
  let kept = 0;
  const mark = (i: number) => {
    if (keep[i] === 0) {
      keep[i] = 1;
      kept++;
    }
  };
  // Max-heap of pieces (first, last) keyed by the distance of their farthest interior point.
  const heap = new PieceHeap();
  const push = (first: number, last: number) => {
    if (last - first < 2) return;
    let far = -1;
    let farDistance = -1;
    const ax = points[2 * first]!;
    const ay = points[2 * first + 1]!;
    const bx = points[2 * (last % n)]!;
    const by = points[2 * (last % n) + 1]!;
    for (let i = first + 1; i < last; i++) {
      const d = segmentDistanceSquared(points[2 * i]!, points[2 * i + 1]!, ax, ay, bx, by);
      if (d > farDistance) {
        farDistance = d;
        far = i;
      }
    }
    heap.push(Math.sqrt(farDistance), first, far, last);
  };

  mark(0);
  if (closed) {
    // The point farthest from point 0 splits the outline into two pieces; the wrap-around piece
    // ends at index n (point 0 again).
    let far = 1;
    let best = -1;
    for (let i = 1; i < n; i++) {
      const dx = points[2 * i]! - points[0]!;
      const dy = points[2 * i + 1]! - points[1]!;
      const d = dx * dx + dy * dy;
      if (d > best) {
        best = d;
        far = i;
      }
    }
    mark(far);
    push(0, far);
    push(far, n);
  } else {
    mark(n - 1);
    push(0, n - 1);
  }
  while (kept < budget && heap.size > 0) {
    const { distance, first, far, last } = heap.pop();
    if (distance <= tolerance) break;
    mark(far);
    push(first, far);
    push(far, last);
  }
  const out = new Uint32Array(kept);
  let o = 0;
  for (let i = 0; i < n; i++) if (keep[i] === 1) out[o++] = i;
  return out;
}

/** Squared distance from (px, py) to the segment (ax, ay)–(bx, by). */
function segmentDistanceSquared(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const dx = bx - ax;
  const dy = by - ay;
  const length2 = dx * dx + dy * dy;
  let t = length2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / length2 : 0;
  if (t < 0) t = 0;
  else if (t > 1) t = 1;
  const ex = ax + t * dx - px;
  const ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/** A binary max-heap of RDP pieces in parallel typed arrays (grown by doubling). */
class PieceHeap {
  private distances = new Float64Array(64);
  private firsts = new Uint32Array(64);
  private fars = new Uint32Array(64);
  private lasts = new Uint32Array(64);
  size = 0;
  private readonly top = { distance: 0, first: 0, far: 0, last: 0 };

  push(distance: number, first: number, far: number, last: number): void {
    if (this.size === this.distances.length) this.grow();
    let i = this.size++;
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (this.distances[parent]! >= distance) break;
      this.move(parent, i);
      i = parent;
    }
    this.set(i, distance, first, far, last);
  }

  /** Removes the piece with the largest distance; the returned object is reused by the next pop. */
  pop(): { distance: number; first: number; far: number; last: number } {
    const top = this.top;
    top.distance = this.distances[0]!;
    top.first = this.firsts[0]!;
    top.far = this.fars[0]!;
    top.last = this.lasts[0]!;
    const end = --this.size;
    if (end > 0) {
      const distance = this.distances[end]!;
      const first = this.firsts[end]!;
      const far = this.fars[end]!;
      const last = this.lasts[end]!;
      let i = 0;
      for (;;) {
        let child = 2 * i + 1;
        if (child >= end) break;
        if (child + 1 < end && this.distances[child + 1]! > this.distances[child]!) child++;
        if (this.distances[child]! <= distance) break;
        this.move(child, i);
        i = child;
      }
      this.set(i, distance, first, far, last);
    }
    return top;
  }

  private set(i: number, distance: number, first: number, far: number, last: number): void {
    this.distances[i] = distance;
    this.firsts[i] = first;
    this.fars[i] = far;
    this.lasts[i] = last;
  }

  private move(from: number, to: number): void {
    this.distances[to] = this.distances[from]!;
    this.firsts[to] = this.firsts[from]!;
    this.fars[to] = this.fars[from]!;
    this.lasts[to] = this.lasts[from]!;
  }

  private grow(): void {
    const size = 2 * this.distances.length;
    const distances = new Float64Array(size);
    distances.set(this.distances);
    this.distances = distances;
    for (const key of ["firsts", "fars", "lasts"] as const) {
      const next = new Uint32Array(size);
      next.set(this[key]);
      this[key] = next;
    }
  }
}
