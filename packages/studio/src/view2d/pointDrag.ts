import { SVG_NS } from "../ui/svg.js";
import { clientToDrawing, drawingUnitsPerPixel } from "./pointerMapping.js";

/** A press that moves less than this (CSS px) is a click. */
const CLICK_SLOP_PX = 4;
/** Points are grabbed within this radius (CSS px) of their centre. */
export const GRAB_RADIUS_PX = 10;
/** A finger covers more than a mouse pointer: touches grab within this radius (CSS px). */
export const TOUCH_GRAB_RADIUS_PX = 22;

/**
 * An editing view's <svg> (the Path lab's and the Morph lab's): focusable, announced as an
 * application with `label` saying what the gestures do.
 */
export function editorSvg(className: string, testId: string, label: string): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, "svg");
  svg.setAttribute("xmlns", SVG_NS);
  svg.setAttribute("class", className);
  svg.dataset.testid = testId;
  svg.setAttribute("role", "application");
  svg.setAttribute("tabindex", "0");
  svg.setAttribute("aria-label", label);
  return svg;
}

/** The grab radius in drawing units: `radiusPx` on screen, at least 1 drawing unit per pixel. */
export function grabRadius(svg: SVGSVGElement, radiusPx = GRAB_RADIUS_PX): number {
  return radiusPx * Math.max(1, drawingUnitsPerPixel(svg));
}

/**
 * The point of `points` (their centres in drawing coordinates, by `centreOf`) nearest to the
 * drawing position (x, y) within the grab radius (`radiusPx` on screen), the last of equally
 * near ones; or null.
 */
export function pointWithinGrab(
  svg: SVGSVGElement,
  count: number,
  centreOf: (index: number) => readonly [number, number],
  x: number,
  y: number,
  radiusPx = GRAB_RADIUS_PX,
): number | null {
  let best: number | null = null;
  let bestDistance = grabRadius(svg, radiusPx);
  for (let index = 0; index < count; index++) {
    const [vx, vy] = centreOf(index);
    const distance = Math.hypot(vx - x, vy - y);
    if (distance <= bestDistance) {
      bestDistance = distance;
      best = index;
    }
  }
  return best;
}

/** What a view does with the gestures on its points (positions in drawing coordinates). */
export interface PointDragHandler {
  /** The point a press at (x, y) grabs, or null (the press may then become a click). */
  pointAt(x: number, y: number): number | null;
  /** Point `index`'s centre. */
  centreOf(index: number): readonly [number, number];
  /** A drag of point `index` started (the pointer is captured). */
  dragStarted(index: number): void;
  /** The dragged point's centre is to go to `centre`; the moves of one drag share `mergeKey`. */
  dragged(index: number, centre: [number, number], mergeKey: string): void;
  /** The drag ended (release or cancel). */
  dragEnded(): void;
  /** A click off the points (press and release within the click slop) at `at`. */
  clicked(at: [number, number], shift: boolean): void;
}

let dragCounter = 0;

/**
 * Press, drag and click on the points of an SVG editing view: a press on a point drags it
 * (pointer captured, the point keeps its offset under the pointer, one merge key per drag so
 * the drag is one undo step); a press elsewhere released within the click slop is a click. The
 * view calls down / move / up / cancel from its pointer listeners.
 */
export class PointDragGesture {
  private drag: {
    pointerId: number;
    index: number;
    offset: [number, number];
    mergeKey: string;
    start: [number, number];
    moved: boolean;
  } | null = null;
  /** Escape during a drag cancels it (ui/shortcuts.ts: Escape leaves any mode). */
  private readonly onKey = (event: KeyboardEvent) => {
    if (event.key !== "Escape" || !this.drag) return;
    event.preventDefault();
    event.stopPropagation(); // the drag's Escape only: the selection stays
    this.cancelDrag();
  };
  private press: { pointerId: number; clientX: number; clientY: number; shift: boolean } | null = null;

  /** Merge keys are "`keyPrefix`:<n>". */
  constructor(
    private readonly svg: SVGSVGElement,
    private readonly keyPrefix: string,
    private readonly handler: PointDragHandler,
  ) {}

  get dragging(): boolean {
    return this.drag !== null;
  }

  /** A primary-button press at drawing position `at`: grabs the point there, or may become a click. */
  down(event: PointerEvent, at: [number, number]): void {
    const index = this.handler.pointAt(at[0], at[1]);
    if (index !== null) {
      const [cx, cy] = this.handler.centreOf(index);
      dragCounter += 1;
      this.drag = {
        pointerId: event.pointerId,
        index,
        offset: [at[0] - cx, at[1] - cy],
        mergeKey: `${this.keyPrefix}:${dragCounter}`,
        start: [cx, cy],
        moved: false,
      };
      this.svg.setPointerCapture(event.pointerId);
      window.addEventListener("keydown", this.onKey, true);
      this.handler.dragStarted(index);
    } else {
      this.press = {
        pointerId: event.pointerId,
        clientX: event.clientX,
        clientY: event.clientY,
        shift: event.shiftKey,
      };
    }
    event.preventDefault();
  }

  /** A pointer move at drawing position `at`: moves the dragged point; true if it was this drag's. */
  move(event: PointerEvent, at: [number, number]): boolean {
    const { drag } = this;
    if (!drag || drag.pointerId !== event.pointerId) return false;
    drag.moved = true;
    this.handler.dragged(drag.index, [at[0] - drag.offset[0], at[1] - drag.offset[1]], drag.mergeKey);
    return true;
  }

  up(event: PointerEvent): void {
    if (this.drag?.pointerId === event.pointerId) {
      this.endDrag(event.pointerId);
      return;
    }
    const press = this.press;
    this.press = null;
    if (!press || press.pointerId !== event.pointerId) return;
    if (Math.hypot(event.clientX - press.clientX, event.clientY - press.clientY) > CLICK_SLOP_PX) return;
    const at = clientToDrawing(this.svg, event.clientX, event.clientY);
    if (at) this.handler.clicked(at, press.shift);
  }

  /**
   * Drops the gesture in progress without a click (a second finger came down: a pinch of the
   * view starts). A drag that moved its point keeps the move, as one undo step.
   */
  abandon(): void {
    this.press = null;
    if (this.drag) this.endDrag(this.drag.pointerId);
  }

  cancel(event: PointerEvent): void {
    if (this.drag?.pointerId === event.pointerId) this.endDrag(event.pointerId);
    this.press = null;
  }

  /**
   * Escape: the dragged point goes back where it was (in the drag's own undo step, so the step
   * changes nothing) and the drag ends; the pointer's further moves and release do nothing.
   */
  private cancelDrag(): void {
    const drag = this.drag;
    if (!drag) return;
    if (drag.moved) this.handler.dragged(drag.index, drag.start, drag.mergeKey);
    this.endDrag(drag.pointerId);
  }

  private endDrag(pointerId: number): void {
    window.removeEventListener("keydown", this.onKey, true);
    if (this.svg.hasPointerCapture(pointerId)) this.svg.releasePointerCapture(pointerId);
    this.drag = null;
    this.handler.dragEnded();
  }
}
