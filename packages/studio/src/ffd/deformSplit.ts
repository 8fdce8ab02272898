/**
 * How the FFD lab splits a large mesh's deformation step between the main thread and a worker
 * (deformPipeline.ts): the vertex ranges, the order of the steps (which results are shown and
 * which are dropped), and the bounds of a range. Pure: no DOM, no Worker; unit-tested in
 * packages/studio/test/ffdDeformSplit.test.ts.
 */

/** Meshes with more vertices than this split core's evaluation between the main thread and a worker. */
export const SPLIT_DEFORM_VERTICES = 50_000;

/**
 * The vertex ranges [first, last) of `count` vertices in `parts` contiguous parts whose sizes
 * differ by at most one (the first parts get the extra vertex); together they cover [0, count)
 * once, in order. Part 0 is the main thread's, the others the workers'.
 */
export function splitRanges(count: number, parts: number): [number, number][] {
  if (!Number.isInteger(count) || count < 0) throw new RangeError(`count: ${count} is not a vertex count`);
  if (!Number.isInteger(parts) || parts < 1)
    throw new RangeError(`parts: ${parts} is not a positive integer`);
  const ranges: [number, number][] = [];
  const size = Math.floor(count / parts);
  const extra = count - size * parts;
  let first = 0;
  for (let p = 0; p < parts; p++) {
    const last = first + size + (p < extra ? 1 : 0);
    ranges.push([first, last]);
    first = last;
  }
  return ranges;
}

/** [x0, y0, z0, x1, y1, z1] of nothing: +∞ minima and −∞ maxima (ready for rangeBounds). */
export function emptyBounds(out = new Float64Array(6)): Float64Array {
  out.fill(Number.POSITIVE_INFINITY, 0, 3);
  out.fill(Number.NEGATIVE_INFINITY, 3, 6);
  return out;
}

/**
 * Grows `bounds` ([x0, y0, z0, x1, y1, z1]) by the vertices [first, last) of flat xyz
 * `positions`: one pass, no allocation. Bounds of two ranges grown into one array are the
 * bounds of their union, so each thread bounds its own range.
 */
export function rangeBounds(
  positions: ArrayLike<number>,
  first: number,
  last: number,
  bounds: Float64Array,
): Float64Array {
  let x0 = bounds[0]!;
  let y0 = bounds[1]!;
  let z0 = bounds[2]!;
  let x1 = bounds[3]!;
  let y1 = bounds[4]!;
  let z1 = bounds[5]!;
  for (let o = 3 * first, end = 3 * last; o < end; o += 3) {
    const x = positions[o]!;
    const y = positions[o + 1]!;
    const z = positions[o + 2]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
    if (z < z0) z0 = z;
    if (z > z1) z1 = z;
  }
  bounds[0] = x0;
  bounds[1] = y0;
  bounds[2] = z0;
  bounds[3] = x1;
  bounds[4] = y1;
  bounds[5] = z1;
  return bounds;
}

/**
 * The order of split steps. At most one step is out (sent to the worker, its main-thread part
 * done); a step asked for meanwhile waits, and only the latest waiting one is sent when the
 * step out comes back (a fast scrub or drag shows every state it can keep up with, never an
 * old one after a newer). cancel() drops the step out and the waiting one: a reply that comes
 * back after it is stale and is not shown (the mesh or lattice changed, or the positions were
 * computed synchronously meanwhile).
 */
export class StepSequencer {
  private nextId = 1;
  private out: number | null = null;
  private waiting = false;

  /** A step is asked for: its id if it is to be sent now, or null if it waits for the step out. */
  request(): number | null {
    if (this.out !== null) {
      this.waiting = true;
      return null;
    }
    this.out = this.nextId++;
    return this.out;
  }

  /**
   * The reply of step `id` came back: `show` it if it is the step out (not cancelled), and the
   * id of the waiting step to send now (or null).
   */
  reply(id: number): { show: boolean; next: number | null } {
    if (id !== this.out) return { show: false, next: null };
    this.out = null;
    if (!this.waiting) return { show: true, next: null };
    this.waiting = false;
    this.out = this.nextId++;
    return { show: true, next: this.out };
  }

  /** Drops the step out and the waiting one (their replies will not be shown). */
  cancel(): void {
    this.out = null;
    this.waiting = false;
  }

  /** True while a step is out or waiting: the shown positions are not the latest asked for. */
  get busy(): boolean {
    return this.out !== null || this.waiting;
  }
}
