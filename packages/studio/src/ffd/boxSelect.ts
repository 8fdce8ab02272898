import { boxSelection, type ScreenBox } from "../state/ffdSelection.js";
import { el } from "../ui/dom.js";

/** What a box selection asks of the FFD view. */
export interface BoxSelectHost {
  /** Whether a box may start now (a mesh shown, the lattice visible, no other gesture). */
  canStart(): boolean;
  /** The selection now (flat control-point indices). */
  selection(): readonly number[];
  /** Each control point's position on the canvas (CSS px), null for a hidden one. */
  screenPoints(): (readonly [number, number] | null)[];
  /** The box chose these points (the lab stores the selection). */
  selected(indices: number[]): void;
}

/** A press and release closer than this (CSS px) is a click, not a box. */
const MIN_BOX_PX = 4;

/**
 * Box select in the FFD view: Ctrl+drag (⌘ on a Mac), or B and then a drag (as in Blender),
 * draws a rectangle; on release the control points inside it are the selection, with Shift
 * added to it. Orbit keeps the plain drag (and pans with Shift or Ctrl in OrbitControls; a box
 * press is taken in the capture phase, so orbit and the gizmo never see it). Escape disarms B.
 * The rectangle is drawn in the view (.ffd-box) and published as data-box-select.
 */
export class BoxSelect {
  private armed = false;
  private drag: { pointerId: number; x0: number; y0: number; x1: number; y1: number } | null = null;
  private readonly rectangle = el("div", { className: "ffd-box", testId: "ffd-box", attrs: { hidden: "" } });

  constructor(
    private readonly host: BoxSelectHost,
    private readonly canvas: HTMLCanvasElement,
    private readonly element: HTMLElement,
  ) {
    element.append(this.rectangle);
    window.addEventListener("keydown", (event) => this.key(event));
    canvas.addEventListener("pointerdown", (event) => this.press(event), { capture: true });
    canvas.addEventListener("pointermove", (event) => this.move(event), { capture: true });
    canvas.addEventListener("pointerup", (event) => this.release(event), { capture: true });
    canvas.addEventListener("pointercancel", () => this.stop());
  }

  get active(): boolean {
    return this.drag !== null;
  }

  private key(event: KeyboardEvent): void {
    if (event.defaultPrevented || event.ctrlKey || event.metaKey || event.altKey) return;
    const target = event.target;
    if (
      target instanceof HTMLInputElement ||
      target instanceof HTMLTextAreaElement ||
      target instanceof HTMLSelectElement
    )
      return;
    if (!this.element.isConnected || this.element.getClientRects().length === 0) return;
    if (event.key.toLowerCase() === "b" && !event.repeat && this.host.canStart()) {
      this.setArmed(true);
      event.preventDefault();
    } else if (event.key === "Escape" && this.armed) this.setArmed(false);
  }

  private setArmed(armed: boolean): void {
    this.armed = armed;
    this.canvas.classList.toggle("ffd-box-armed", armed);
  }

  private local(event: PointerEvent): [number, number] {
    const rect = this.canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  }

  private press(event: PointerEvent): void {
    if (event.button !== 0 || !(this.armed || event.ctrlKey || event.metaKey)) return;
    if (!this.host.canStart()) return;
    event.preventDefault();
    event.stopImmediatePropagation();
    const [x, y] = this.local(event);
    this.drag = { pointerId: event.pointerId, x0: x, y0: y, x1: x, y1: y };
    this.canvas.setPointerCapture(event.pointerId);
    this.draw();
  }

  private move(event: PointerEvent): void {
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.stopImmediatePropagation();
    [drag.x1, drag.y1] = this.local(event);
    this.draw();
  }

  private release(event: PointerEvent): void {
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.stopImmediatePropagation();
    [drag.x1, drag.y1] = this.local(event);
    this.stop();
    const box: ScreenBox = { x0: drag.x0, y0: drag.y0, x1: drag.x1, y1: drag.y1 };
    if (Math.abs(box.x1 - box.x0) < MIN_BOX_PX && Math.abs(box.y1 - box.y0) < MIN_BOX_PX) return;
    this.canvas.dataset.boxSelect = JSON.stringify(box);
    this.host.selected(boxSelection(this.host.selection(), this.host.screenPoints(), box, event.shiftKey));
  }

  private stop(): void {
    const drag = this.drag;
    this.drag = null;
    this.setArmed(false);
    this.rectangle.hidden = true;
    if (drag && this.canvas.hasPointerCapture(drag.pointerId))
      this.canvas.releasePointerCapture(drag.pointerId);
  }

  private draw(): void {
    const drag = this.drag;
    if (!drag) return;
    const { style } = this.rectangle;
    // The rectangle is placed over the canvas, which sits at its own offset in the view.
    style.left = `${this.canvas.offsetLeft + Math.min(drag.x0, drag.x1)}px`;
    style.top = `${this.canvas.offsetTop + Math.min(drag.y0, drag.y1)}px`;
    style.width = `${Math.abs(drag.x1 - drag.x0)}px`;
    style.height = `${Math.abs(drag.y1 - drag.y0)}px`;
    this.rectangle.hidden = false;
  }
}
