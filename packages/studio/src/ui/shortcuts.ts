import type { StudioCommands } from "../app/studioCommands.js";
import { t } from "../i18n/index.js";
import { el } from "./dom.js";

/** Whether keys typed here belong to a text or number box (which has its own undo). */
function isTextEntry(target: EventTarget | null): boolean {
  if (target instanceof HTMLTextAreaElement) return true;
  if (target instanceof HTMLSelectElement) return true;
  if (!(target instanceof HTMLInputElement)) return false;
  return !["checkbox", "radio", "range", "button", "file", "color"].includes(target.type);
}

/**
 * Whether a key with a meaning of its own on this element (Space presses a button, arrows move
 * a slider or a tab) should be left to it.
 */
function ownsKey(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  if (target instanceof HTMLInputElement || target instanceof HTMLSelectElement) return true;
  if (target instanceof HTMLButtonElement || target instanceof HTMLTextAreaElement) return true;
  if (target.closest('[role="tablist"], summary, [contenteditable="true"]')) return true;
  return false;
}

/** The shortcuts, as the `?` sheet lists them. */
const SHORTCUT_IDS = [
  "space",
  "arrows",
  "homeEnd",
  "delete",
  "undo",
  "redo",
  "escape",
  "penClose",
  "penBack",
  "boxSelect",
  "grabRotateScale",
  "constrain",
  "gestureNumber",
  "gestureEnd",
  "help",
] as const;

export const SHORTCUTS: readonly { keys: string; what: string }[] = SHORTCUT_IDS.map((id) => ({
  keys: t(`shortcuts.keys.${id}`),
  what: t(`shortcuts.what.${id}`),
}));

/** The `?` sheet: a modal <dialog> listing the shortcuts (Escape or its button closes it). */
export class ShortcutsSheet {
  readonly element: HTMLDialogElement;

  constructor() {
    const close = el("button", {
      className: "button",
      text: t("shortcuts.close"),
      testId: "shortcuts-close",
      attrs: { type: "button" },
    });
    this.element = el(
      "dialog",
      { className: "shortcuts-sheet", testId: "shortcuts", attrs: { "aria-labelledby": "shortcuts-title" } },
      [
        el("h2", { text: t("shortcuts.title"), attrs: { id: "shortcuts-title" } }),
        el("table", { className: "shortcuts-table" }, [
          el(
            "tbody",
            {},
            SHORTCUTS.map((shortcut) =>
              el("tr", {}, [
                el("th", { text: shortcut.keys, attrs: { scope: "row" } }),
                el("td", { text: shortcut.what }),
              ]),
            ),
          ),
        ]),
        el("div", { className: "dialog-actions" }, [close]),
      ],
    );
    close.addEventListener("click", () => this.element.close());
    this.element.addEventListener("click", (event) => {
      if (event.target === this.element) this.element.close(); // a click on the backdrop
    });
  }

  get open(): boolean {
    return this.element.open;
  }

  show(): void {
    if (!this.element.isConnected) document.body.append(this.element);
    if (!this.element.open) this.element.showModal();
  }
}

/**
 * Keyboard shortcuts (SHORTCUTS): Ctrl/Cmd+Z undo, Ctrl/Cmd+Shift+Z and Ctrl+Y redo,
 * Delete/Backspace deletes the selected point, Escape clears the selection (a lab's own mode,
 * such as the Morph lab's hint placing, handles Escape itself), Space/←/→/Home/End drive the
 * open lab's timeline (Lab.playback), `?` opens the list. Keys that belong to the focused
 * control (typing in a box, Space on a button, arrows on a slider) are left to it.
 */
export function installShortcuts(actions: StudioCommands, sheet = new ShortcutsSheet()): ShortcutsSheet {
  window.addEventListener("keydown", (event) => {
    if (event.defaultPrevented || isTextEntry(event.target)) return;
    if (sheet.open) return; // the modal sheet has the keyboard (Escape closes it natively)
    const mod = event.ctrlKey || event.metaKey;
    const key = event.key.toLowerCase();
    const playback = actions.lab.playback;
    if (mod && key === "z") {
      event.preventDefault();
      if (event.shiftKey) actions.redo();
      else actions.undo();
    } else if (mod && key === "y") {
      event.preventDefault();
      actions.redo();
    } else if (mod || event.altKey) {
      return;
    } else if (event.key === "Delete" || event.key === "Backspace") {
      if (actions.interaction.selected === null) return;
      event.preventDefault();
      actions.deleteSelected();
    } else if (event.key === "Escape") {
      actions.interaction.select(null);
    } else if (event.key === "?") {
      event.preventDefault();
      sheet.show();
    } else if (playback && !ownsKey(event.target)) {
      const step = { ArrowLeft: -1, ArrowRight: 1 }[event.key];
      if (event.key === " ") playback.toggle();
      else if (step !== undefined) playback.step(step);
      else if (event.key === "Home") playback.seek("start");
      else if (event.key === "End") playback.seek("end");
      else return;
      event.preventDefault();
    }
  });
  return sheet;
}
