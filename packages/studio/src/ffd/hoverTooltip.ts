import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";

/** Gap (CSS px) between the pointer and the tooltip's nearest corner, so it never covers what it explains. */
const POINTER_GAP = 14;

/**
 * A small tooltip beside the pointer in the FFD view: for the vertex of the mesh under the
 * pointer its lattice coordinates (s, t, u) from core's binding, for a control point its name
 * and what a click does. It sits below and to the right of the pointer, flipped to the other
 * side where the view's edge is near, so it stays inside the view and within 40 px of the
 * pointer. It never takes pointer events (the view keeps its gestures).
 */
export class HoverTooltip {
  readonly element: HTMLElement;
  private readonly title = el("span", { className: "ffd-tooltip-title", testId: "ffd-tooltip-title" });
  private readonly body = el("span", { className: "ffd-tooltip-body", testId: "ffd-tooltip-body" });

  /** `container` is the positioned element the tooltip is placed in (the view). */
  constructor(private readonly container: HTMLElement) {
    this.element = el("div", {
      className: "ffd-tooltip",
      testId: "ffd-tooltip",
      attrs: { role: "tooltip", hidden: "" },
    });
    this.element.append(this.title, this.body);
    container.append(this.element);
  }

  /** The vertex `vertex` with lattice coordinates `local` = (s, t, u), beside the pointer at (clientX, clientY). */
  showVertex(vertex: number, local: readonly number[], clientX: number, clientY: number): void {
    this.title.textContent = `vertex ${vertex}`;
    this.body.textContent = `(s, t, u) = (${local.map((v) => formatFixed(v, 3)).join(", ")})`;
    this.place(clientX, clientY);
  }

  /** Control point `name` ("P141"), and what a click on it does. */
  showControlPoint(name: string, selected: boolean, clientX: number, clientY: number): void {
    this.title.textContent = name;
    this.body.textContent = selected ? "selected · the arrows move it" : "click to select (Shift: add)";
    this.place(clientX, clientY);
  }

  hide(): void {
    this.element.hidden = true;
  }

  private place(clientX: number, clientY: number): void {
    this.element.hidden = false;
    const view = this.container.getBoundingClientRect();
    const { offsetWidth: width, offsetHeight: height } = this.element;
    const x = clientX - view.left;
    const y = clientY - view.top;
    // Below and right of the pointer; to its left / above it where the view would cut it off.
    const left = x + POINTER_GAP + width <= view.width ? x + POINTER_GAP : x - POINTER_GAP - width;
    const top = y + POINTER_GAP + height <= view.height ? y + POINTER_GAP : y - POINTER_GAP - height;
    this.element.style.left = `${Math.max(0, left)}px`;
    this.element.style.top = `${Math.max(0, top)}px`;
  }
}
