import { t } from "../i18n/index.js";
import { el } from "./dom.js";

export type ToastKind = "info" | "warning" | "error";

/** How long an info toast stays before it goes by itself (ms); the pointer on it holds it. */
export const INFO_TOAST_MS = 6000;

/** What the toast says to read it aloud and in its title (kind first, as a screen reader hears it). */

/**
 * The studio's one transient message (every lab's status messages go through it, via
 * ui/statusBar.ts): an icon, the text (plain textContent, so file names are inert), what to do
 * next when the caller names it, and a dismiss button. Info toasts expire after INFO_TOAST_MS
 * (held while the pointer is on them); warnings and errors stay until dismissed or replaced,
 * and stand out (their own colours, role="alert" for errors).
 */
export class Toast {
  readonly element: HTMLElement;
  private readonly icon: HTMLElement;
  private readonly textLine: HTMLElement;
  private readonly fixLine: HTMLElement;
  private readonly dismiss: HTMLButtonElement;
  private currentKind: ToastKind | null = null;
  private expiry: ReturnType<typeof setTimeout> | null = null;
  private held = false;

  /** `cleared` runs when the toast goes (expired, dismissed or cleared). */
  constructor(private readonly cleared: () => void = () => {}) {
    // The icon's glyph is CSS (by data-kind), so it is not part of the message's text.
    this.icon = el("span", { className: "toast-icon", attrs: { "aria-hidden": "true" } });
    this.textLine = el("span", { className: "toast-text status-message", testId: "toast-text" });
    this.fixLine = el("span", { className: "toast-fix", testId: "toast-fix" });
    this.dismiss = el("button", {
      className: "toast-dismiss status-dismiss",
      testId: "toast-dismiss",
      attrs: { type: "button", "aria-label": t("toast.dismissLabel"), title: t("toast.dismiss") },
    });
    this.dismiss.addEventListener("click", () => this.clear());
    this.element = el("div", { className: "toast", testId: "toast" }, [
      this.icon,
      // The space keeps text and fix apart in the message's text (screen readers, tests).
      el("span", { className: "toast-body" }, [this.textLine, " ", this.fixLine]),
      this.dismiss,
    ]);
    this.element.addEventListener("pointerenter", () => {
      this.held = true;
      this.stopExpiry();
    });
    this.element.addEventListener("pointerleave", () => {
      this.held = false;
      if (this.currentKind === "info") this.startExpiry();
    });
    this.clear();
  }

  /** The kind shown, or null when no toast is. */
  get kind(): ToastKind | null {
    return this.currentKind;
  }

  /** The message shown (empty when none). */
  get text(): string {
    return this.textLine.textContent ?? "";
  }

  /**
   * Shows `text` (and `fix`, what to do about it, on its own emphasised line) as a toast of
   * `kind`, replacing any toast shown.
   */
  show(kind: ToastKind, text: string, fix?: string): void {
    this.stopExpiry();
    this.currentKind = kind;
    this.element.dataset.kind = kind;
    this.element.hidden = false;
    this.element.setAttribute("role", kind === "error" ? "alert" : "status");
    this.textLine.textContent = text;
    this.fixLine.textContent = fix ?? "";
    this.fixLine.hidden = fix === undefined;
    this.element.title = t("toast.titled", {
      kind: t(`toast.${kind}`),
      text: fix ? `${text} ${fix}` : text,
    });
    if (kind === "info" && !this.held) this.startExpiry();
  }

  /** Removes the toast, or only a toast of the given kind. */
  clear(kind?: ToastKind): void {
    if (kind !== undefined && kind !== this.currentKind) return;
    this.stopExpiry();
    const had = this.currentKind !== null;
    this.currentKind = null;
    this.element.dataset.kind = "none";
    this.element.hidden = true;
    this.element.removeAttribute("title");
    this.textLine.textContent = "";
    this.fixLine.textContent = "";
    if (had) this.cleared();
  }

  private startExpiry(): void {
    this.stopExpiry();
    this.expiry = setTimeout(() => this.clear("info"), INFO_TOAST_MS);
  }

  private stopExpiry(): void {
    if (this.expiry !== null) clearTimeout(this.expiry);
    this.expiry = null;
  }
}
