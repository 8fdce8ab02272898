/**
 * How long the GPU-drawn picture must be still before the CPU computes its positions (ms): the
 * fold-over test's wait (ffdFoldOver.ts), so scrubbing and playback stay on the GPU alone.
 */
export const GPU_CATCH_UP_MS = 150;

/**
 * The GPU path's catch-up: after a GPU-drawn step, the CPU's positions (which picking, the
 * hover tooltip's vertex, the Explain panel, fold-over colours and exports read) are those of
 * an earlier step until core's deform runs again on the CPU. `schedule()` runs `run` once no
 * step has come for GPU_CATCH_UP_MS; `pending` is true until then (the view's `busy`), and
 * whoever needs the positions at once (a drag's start, an export) cancels it and evaluates
 * itself (DeformStep.settle).
 */
export class GpuCatchUp {
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly run: () => void) {}

  /** True while a GPU-drawn step's CPU positions are not computed yet. */
  get pending(): boolean {
    return this.timer !== null;
  }

  /** A GPU-drawn step: the catch-up waits for the picture to be still again. */
  schedule(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      this.run();
    }, GPU_CATCH_UP_MS);
  }

  /** The positions are being computed otherwise (or the mesh changed): no catch-up. */
  cancel(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }
}
