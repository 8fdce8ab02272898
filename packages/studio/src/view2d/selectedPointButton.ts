import { el } from "../ui/dom.js";

/**
 * A "Delete Pi" button on the view itself, over its top-right corner while a control point of a
 * 2D path is selected: on a phone the parameter panel's Delete button is below the fold and there
 * is no Delete key, so the selected point is deleted where it was tapped.
 */
export class SelectedPointButton {
  readonly element: HTMLButtonElement;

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

  /** Shows the button for control point `selected` (hidden for none, or in a 3D view). */
  update(selected: number | null, shown: boolean): void {
    const hidden = selected === null || !shown;
    this.element.hidden = hidden;
    if (hidden) return;
    const label = `Delete P${selected}`;
    if (this.element.textContent !== label) this.element.textContent = label;
    this.element.title = `Delete the selected control point P${selected} (Delete / Backspace)`;
  }
}
