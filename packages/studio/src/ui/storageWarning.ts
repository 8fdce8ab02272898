import { el } from "./dom.js";
import "./persistence.css";

/**
 * The line under the toolbar while the browser refuses the studio's saves (storage full,
 * private mode): the work goes on in this tab's memory, and Save keeps it as a file.
 */
export class StorageWarning {
  readonly element: HTMLElement;
  private readonly text: HTMLElement;

  constructor(save: () => void) {
    this.text = el("span", { testId: "storage-warning-text" });
    const button = el("button", {
      className: "button",
      text: "Save to file",
      testId: "storage-warning-save",
      attrs: { type: "button" },
    });
    button.addEventListener("click", save);
    this.element = el(
      "div",
      { className: "storage-warning", testId: "storage-warning", attrs: { role: "alert" } },
      [this.text, button],
    );
    this.element.hidden = true;
  }

  show(reason: string): void {
    this.text.textContent = `Your work is not being saved in this browser (${reason}). You can go on editing: it is kept in this tab until you close it. Save it to a file to keep it.`;
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }

  get shown(): boolean {
    return !this.element.hidden;
  }
}
