import { el } from "./dom.js";

export type StatusKind = "info" | "warning" | "error";

/**
 * The visible status / error area. Every error the studio meets ends up here (never only in
 * the console). Messages are plain text (textContent), so file names and titles are inert.
 */
export class StatusBar {
  readonly element: HTMLElement;
  private readonly message: HTMLElement;
  private readonly dismiss: HTMLButtonElement;
  private currentKind: StatusKind | null = null;

  constructor() {
    this.message = el("span", { className: "status-message" });
    this.dismiss = el("button", {
      className: "status-dismiss",
      attrs: { type: "button", "aria-label": "Dismiss message", title: "Dismiss" },
    });
    this.dismiss.addEventListener("click", () => this.clear());
    this.element = el("div", { className: "status", testId: "status", attrs: { "aria-live": "polite" } }, [
      this.message,
      this.dismiss,
    ]);
    this.clear();
  }

  get kind(): StatusKind | null {
    return this.currentKind;
  }

  /** The message shown (empty when none). */
  get text(): string {
    return this.message.textContent ?? "";
  }

  info(text: string): void {
    this.show("info", text);
  }

  warning(text: string): void {
    this.show("warning", text);
  }

  error(text: string): void {
    this.show("error", text);
  }

  /** Clears the area, or only a message of the given kind. */
  clear(kind?: StatusKind): void {
    if (kind !== undefined && kind !== this.currentKind) return;
    this.currentKind = null;
    this.message.textContent = "";
    this.element.dataset.kind = "none";
    this.element.setAttribute("role", "status");
    this.dismiss.hidden = true;
  }

  private show(kind: StatusKind, text: string): void {
    this.currentKind = kind;
    this.message.textContent = text;
    this.element.dataset.kind = kind;
    this.element.setAttribute("role", kind === "error" ? "alert" : "status");
    this.dismiss.hidden = false;
  }
}

export function errorMessage(error: unknown): string {
  if (error instanceof Error) return error.message;
  return String(error);
}
