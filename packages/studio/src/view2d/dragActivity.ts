/** Point drags in progress in every editing view (a press on a point until its release or cancel). */
let dragsInProgress = 0;
/** Called once the last drag in progress has ended (DeferredWhileDragging). */
const whenEnded = new Set<() => void>();

/** A view's point drag started (PointDragHandler.dragStarted). */
export function pointDragStarted(): void {
  dragsInProgress += 1;
}

/** A view's point drag ended (PointDragHandler.dragEnded); the deferred work runs now if no other drag goes on. */
export function pointDragEnded(): void {
  dragsInProgress = Math.max(0, dragsInProgress - 1);
  if (dragsInProgress > 0) return;
  const pending = [...whenEnded];
  whenEnded.clear();
  for (const run of pending) run();
}

/**
 * Whether a point is being dragged in some editing view: work that costs more than a frame and
 * is not the picture under the pointer (the Explain panels' whole-path figures) waits for the
 * release instead of running between two moves (docs/performance.md, "Studio editing").
 */
export function pointDragInProgress(): boolean {
  return dragsInProgress > 0;
}

/**
 * Work that follows the scene but is not the picture under the pointer (the parameter fields,
 * the Explain readouts and figures, the Morph lab's quality figures): `run(work)` does it now
 * when no point is being dragged; during a drag it keeps only the latest `work` and does it
 * once, when the drag ends. A drag's pointer moves then change only the picture, and at the
 * release every panel shows what it would have shown had it followed every move
 * (docs/performance.md, "Studio editing").
 */
export class DeferredWhileDragging {
  private pending: (() => void) | null = null;
  private readonly flush = () => {
    const work = this.pending;
    this.pending = null;
    work?.();
  };

  run(work: () => void): void {
    if (dragsInProgress === 0) {
      this.pending = null;
      work();
      return;
    }
    if (!this.pending) whenEnded.add(this.flush);
    this.pending = work;
  }
}
