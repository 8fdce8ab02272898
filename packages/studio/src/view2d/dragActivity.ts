/** Point drags in progress in every editing view (a press on a point until its release or cancel). */
let dragsInProgress = 0;

/** A view's point drag started (PointDragHandler.dragStarted). */
export function pointDragStarted(): void {
  dragsInProgress += 1;
}

/** A view's point drag ended (PointDragHandler.dragEnded). */
export function pointDragEnded(): void {
  dragsInProgress = Math.max(0, dragsInProgress - 1);
}

/**
 * Whether a point is being dragged in some editing view: work that costs more than a frame and
 * is not the picture under the pointer (the Explain panels' whole-path figures) waits for the
 * release instead of running between two moves (docs/performance.md, "Studio: editing cost").
 */
export function pointDragInProgress(): boolean {
  return dragsInProgress > 0;
}
