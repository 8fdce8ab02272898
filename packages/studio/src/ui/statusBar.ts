import { el } from "./dom.js";
import { INFO_TOAST_MS, Toast, type ToastKind } from "./toast.js";

export type StatusKind = ToastKind;

/** How long an info message stays before the lab's hint line comes back (ms). */
export const INFO_MESSAGE_MS = INFO_TOAST_MS;

/**
 * The visible status / error area under the open lab's view. Every error the studio meets ends
 * up here (never only in the console), as the studio's toast (ui/toast.ts): info messages
 * expire after INFO_MESSAGE_MS, warnings and errors stay until dismissed, replaced, or the lab
 * changes (the studio calls `clear()` on a switch, so one lab's message never shows in
 * another). With no message it shows the open lab's hint line (`setHint`).
 */
export class StatusBar {
  readonly element: HTMLElement;
  private readonly hintLine: HTMLElement;
  private readonly toast: Toast;

  constructor() {
    this.hintLine = el("span", { className: "status-hint", testId: "status-hint" });
    this.toast = new Toast(() => this.showHint());
    this.element = el("div", { className: "status", testId: "status" }, [this.hintLine, this.toast.element]);
    this.showHint();
  }

  get kind(): StatusKind | null {
    return this.toast.kind;
  }

  /** The message shown (empty when none). */
  get text(): string {
    return this.toast.text;
  }

  /** A transient message (it expires). `fix`: what to do next, if anything. */
  info(text: string, fix?: string): void {
    this.show("info", text, fix);
  }

  /** A message that stays until dismissed; `fix` names what to do about it. */
  warning(text: string, fix?: string): void {
    this.show("warning", text, fix);
  }

  /** An error: it stands out and stays until dismissed; `fix` names what to do about it. */
  error(text: string, fix?: string): void {
    this.show("error", text, fix);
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
    this.toast.clear(kind);
    if (this.toast.kind === null) this.showHint();
  }

  private showHint(): void {
    this.element.dataset.kind = "none";
    this.hintLine.hidden = false;
  }

  private show(kind: StatusKind, text: string, fix?: string): void {
    this.toast.show(kind, text, fix);
    this.hintLine.hidden = true;
    this.element.dataset.kind = kind;
  }
}

export function errorMessage(error: unknown): string {
  if (error instanceof Error) return error.message;
  return String(error);
}
