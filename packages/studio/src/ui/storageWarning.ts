import { el } from "./dom.js";
import "./persistence.css";
import { t } from "../i18n/index.js";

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
      text: t("storageWarning.save"),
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
    this.text.textContent = t("storageWarning.text", { reason });
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }

  get shown(): boolean {
    return !this.element.hidden;
  }
}
