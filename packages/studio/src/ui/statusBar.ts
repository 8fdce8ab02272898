import { el } from "./dom.js";

export type StatusKind = "info" | "warning" | "error";

/** How long an info message stays before the lab's hint line comes back (ms). */
export const INFO_MESSAGE_MS = 6000;

/**
 * The visible status / error area. Every error the studio meets ends up here (never only in
 * the console). Messages are plain text (textContent), so file names and titles are inert.
 * With no message it shows the open lab's hint line (`setHint`). Info messages are transient
 * (they expire after INFO_MESSAGE_MS); warnings and errors stay until dismissed, replaced, or
 * the lab changes (the studio calls `clear()` on a switch, so one lab's message never shows in
 * another).
 */
export class StatusBar {
  readonly element: HTMLElement;
  private readonly message: HTMLElement;
  private readonly hintLine: HTMLElement;
  private readonly dismiss: HTMLButtonElement;
  private currentKind: StatusKind | null = null;
  private expiry: ReturnType<typeof setTimeout> | null = null;

  constructor() {
    this.message = el("span", { className: "status-message" });
    this.hintLine = el("span", { className: "status-hint", testId: "status-hint" });
    this.dismiss = el("button", {
      className: "status-dismiss",
      attrs: { type: "button", "aria-label": "Dismiss message", title: "Dismiss" },
    });
    this.dismiss.addEventListener("click", () => this.clear());
    this.element = el("div", { className: "status", testId: "status", attrs: { "aria-live": "polite" } }, [
      this.hintLine,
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

  /** The hint line shown while there is no message (the open lab's own). */
  get hint(): string {
    return this.hintLine.textContent ?? "";
  }

  setHint(text: string): void {
    this.hintLine.textContent = text;
    this.hintLine.title = text;
  }

  /** Clears the area, or only a message of the given kind. */
  clear(kind?: StatusKind): void {
    if (kind !== undefined && kind !== this.currentKind) return;
    this.stopExpiry();
    this.currentKind = null;
    this.message.textContent = "";
    this.element.dataset.kind = "none";
    this.element.setAttribute("role", "status");
    this.dismiss.hidden = true;
    this.hintLine.hidden = false;
  }

  private stopExpiry(): void {
    if (this.expiry !== null) clearTimeout(this.expiry);
    this.expiry = null;
  }

  private show(kind: StatusKind, text: string): void {
    this.stopExpiry();
    if (kind === "info") this.expiry = setTimeout(() => this.clear("info"), INFO_MESSAGE_MS);
    this.hintLine.hidden = true;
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
