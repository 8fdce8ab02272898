import { pinchView, type ViewPoint, type ViewTransform } from "@animlab/core";

/** A two-finger gesture on a view: its fingers, where they started, and the view then. */
interface Pinch {
  readonly ids: readonly [number, number];
  readonly start: readonly [ViewPoint, ViewPoint];
  readonly view: ViewTransform;
}

/**
 * The touches on a 2D editing view (the Path, Motion and Morph labs'), by pointer id, in drawing
 * coordinates: one finger is the view's own gesture (tap, drag a point), two fingers pinch to
 * zoom and pan the view (core's pinchView: a change of the view transform, never an edit of the
 * scene). The view calls down / move / ended from its pointer listeners.
 */
export class TouchPinch {
  private readonly touches = new Map<number, ViewPoint>();
  private pinch: Pinch | null = null;

  /**
   * A finger came down at `at` (the view transform being `view`). Returns true when it is a
   * second (or further) finger: the pinch has started from `view`, and the view's one-finger
   * gesture is to be dropped.
   */
  down(event: PointerEvent, at: ViewPoint, view: ViewTransform): boolean {
    if (event.pointerType !== "touch") return false;
    this.touches.set(event.pointerId, at);
    if (this.touches.size === 2 && !this.pinch) {
      const [a, b] = [...this.touches.entries()];
      this.pinch = { ids: [a![0], b![0]], start: [a![1], b![1]], view };
    }
    return this.touches.size > 1;
  }

  /**
   * A pointer moved to `at`: the view transform the pinch gives now, or null when this move is
   * not a pinch's (a mouse, or a single finger: the view's own gesture).
   */
  move(event: PointerEvent, at: ViewPoint): ViewTransform | null {
    if (event.pointerType !== "touch" || !this.touches.has(event.pointerId)) return null;
    this.touches.set(event.pointerId, at);
    const { pinch } = this;
    if (!pinch) return null;
    const [a, b] = pinch.ids;
    return pinchView(pinch.view, pinch.start, [this.touches.get(a)!, this.touches.get(b)!]);
  }

  /** A finger was lifted (pointerup or pointercancel): a pinch ends with either of its fingers. */
  ended(event: PointerEvent): void {
    if (event.pointerType !== "touch") return;
    this.touches.delete(event.pointerId);
    if (this.pinch?.ids.includes(event.pointerId)) this.pinch = null;
  }

  /** Whether two fingers are pinching now. */
  get pinching(): boolean {
    return this.pinch !== null;
  }
}
