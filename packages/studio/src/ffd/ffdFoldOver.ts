import type { FfdScene } from "@animlab/core";
import { FOLD_OVER_COLOR } from "@animlab/three";
import { Color } from "three";
import type { Built } from "./ffdViewState.js";

/** The shared picture's fold-over red (@animlab/three), as the CLI draws it. */
const FOLD_COLOR = new Color(FOLD_OVER_COLOR);
/** A fold-over test cheaper than this (ms) runs in every step; a dearer one once the mesh is still. */
const FOLD_INLINE_MS = 4;
/** How long the mesh must be still before a dear fold-over test runs (ms). */
const FOLD_SETTLE_MS = 150;

/**
 * The FFD view's fold-over test and vertex colours: red where core's Jacobian determinant
 * det J <= 0 (when the scene shows fold-over), else the mesh colour. The test (several times the
 * cost of the deformation itself) runs in the step while it is cheap (FOLD_INLINE_MS); for a
 * larger mesh it is scheduled once the mesh has been still for FOLD_SETTLE_MS, so drags and
 * playback stay fluid.
 */
export class FoldOver {
  /** Per vertex: 1 folded (red), 0 not, 2 colour not written yet. */
  private flags = new Uint8Array(0);
  private determinants = new Float64Array(0);
  private colorKey = "";
  /** Folded vertices at the last test. */
  folded = 0;
  /** The last test's milliseconds (0 before the first, which then runs in the step). */
  private lastMs = 0;
  private timer = 0;

  /** A new mesh of `vertices` vertices: every colour to be written, no test timed yet. */
  reset(vertices: number): void {
    this.flags = new Uint8Array(vertices).fill(2);
    this.determinants = new Float64Array(vertices);
    this.lastMs = 0;
    this.folded = 0;
  }

  /** True when the test runs in this step: cheap so far, or an exported frame (`exporting`). */
  inline(exporting: boolean): boolean {
    return exporting || this.lastMs <= FOLD_INLINE_MS;
  }

  /** Runs `test` once the mesh has been still for FOLD_SETTLE_MS (a newer step cancels it). */
  later(test: () => void): void {
    this.timer = window.setTimeout(test, FOLD_SETTLE_MS);
  }

  /** Cancels a scheduled test. */
  cancel(): void {
    clearTimeout(this.timer);
  }

  /**
   * The test and the colours into `colors`: only the vertices whose colour changes are written
   * (and then `uploaded` is called). Returns the milliseconds of the test and of the colours.
   */
  update(scene: FfdScene, built: Built, colors: Float32Array, uploaded: () => void): [number, number] {
    const count = built.binding.count;
    const t0 = performance.now();
    const dets = scene.display.showFoldOver
      ? built.animation.ffd.jacobianDeterminants(built.binding, this.determinants)
      : null;
    const t1 = performance.now();
    if (dets) this.lastMs = t1 - t0;
    if (this.colorKey !== scene.display.meshColor) {
      this.colorKey = scene.display.meshColor;
      this.flags.fill(2); // every vertex is written below
    }
    const base = new Color(scene.display.meshColor);
    const flags = this.flags;
    let folded = 0;
    let changed = false;
    for (let v = 0; v < count; v++) {
      const flag = dets !== null && dets[v]! <= 0 ? 1 : 0;
      folded += flag;
      if (flag === flags[v]) continue;
      flags[v] = flag;
      changed = true;
      const c = flag === 1 ? FOLD_COLOR : base;
      colors[3 * v] = c.r;
      colors[3 * v + 1] = c.g;
      colors[3 * v + 2] = c.b;
    }
    if (changed) uploaded();
    this.folded = folded;
    return [t1 - t0, performance.now() - t1];
  }
}
