import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";

/** The button's distance from the drawing's top and right edges (CSS px). */
const INSET_PX = 8;

/**
 * A "Delete Pi" button on the view itself, inside the drawing's top-right corner while a control
 * point of a 2D path is selected: on a phone the parameter panel's Delete button is below the
 * fold and there is no Delete key, so the selected point is deleted where it was tapped. The
 * button is a child of the view's host; `view` is the drawing it sits on (letterboxed in the host).
 */
export class SelectedPointButton {
  readonly element: HTMLButtonElement;
  private view: Element | null = null;
  private readonly resized = new ResizeObserver(() => this.place());

  constructor(onDelete: () => void) {
    this.element = el("button", {
      className: "button small danger view-delete-point",
      testId: "view-delete-point",
      attrs: { type: "button" },
    });
    this.element.hidden = true;
    // A press here is not a press on the view below (no click-to-add through the button).
    this.element.addEventListener("pointerdown", (event) => event.stopPropagation());
    this.element.addEventListener("click", onDelete);
  }

  /**
   * Places the button on the drawing `view` (its box changes with the host's size). The place is
   * read from the layout only when the button is shown or the view or its host is resized, never
   * on an update that only changes the selected point (a layout read after the render's writes
   * would force a layout on every pointer move of a drag).
   */
  attachTo(view: Element): void {
    this.view = view;
    this.resized.observe(view);
    if (view.parentElement) this.resized.observe(view.parentElement);
  }

  /** Shows the button for control point `selected` (hidden for none, or in a 3D view). */
  update(selected: number | null, shown: boolean): void {
    const hidden = selected === null || !shown;
    const appearing = this.element.hidden && !hidden;
    this.element.hidden = hidden;
    if (hidden) return;
    const label = t("studio:view2d.deletePoint", { index: selected });
    if (this.element.textContent !== label) this.element.textContent = label;
    const title = t("studio:view2d.deletePointTitle", { index: selected });
    if (this.element.title !== title) this.element.title = title;
    if (appearing) this.place();
  }

  /** Puts the button INSET_PX inside the drawing's top-right corner, in its host's coordinates. */
  private place(): void {
    const host = this.element.offsetParent;
    if (!this.view || !host || this.element.hidden) return;
    const box = this.view.getBoundingClientRect();
    const hostBox = host.getBoundingClientRect();
    this.element.style.top = `${box.top - hostBox.top - host.clientTop + INSET_PX}px`;
    this.element.style.right = `${hostBox.right - box.right - host.clientLeft + INSET_PX}px`;
  }
}
