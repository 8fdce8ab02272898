/**
 * How the FFD lab splits a large mesh's deformation step between the main thread and a worker
 * (deformPipeline.ts): the vertex ranges, the order of the steps (which results are shown and
 * which are dropped); each range's bounds are core's growBounds. No DOM, no Worker; unit-tested in
 * packages/studio/test/ffdDeformSplit.test.ts.
 */

import { t } from "../i18n/index.js";

/** Meshes with more vertices than this split core's evaluation between the main thread and a worker. */
export const SPLIT_DEFORM_VERTICES = 50_000;

/**
 * The vertex ranges [first, last) of `count` vertices in `parts` contiguous parts whose sizes
 * differ by at most one (the first parts get the extra vertex); together they cover [0, count)
 * once, in order. Part 0 is the main thread's, the others the workers'.
 */
export function splitRanges(count: number, parts: number): [number, number][] {
  if (!Number.isInteger(count) || count < 0) throw new RangeError(t("ffd:split.vertexCount", { count }));
  if (!Number.isInteger(parts) || parts < 1) throw new RangeError(t("ffd:split.parts", { parts }));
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
