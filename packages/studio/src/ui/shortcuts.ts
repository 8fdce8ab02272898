import type { StudioCommands } from "../app/studioCommands.js";

/** Whether keys typed here belong to a text or number box (which has its own undo). */
function isTextEntry(target: EventTarget | null): boolean {
  if (target instanceof HTMLTextAreaElement) return true;
  if (target instanceof HTMLSelectElement) return true;
  if (!(target instanceof HTMLInputElement)) return false;
  return !["checkbox", "radio", "range", "button", "file", "color"].includes(target.type);
}

/**
 * Keyboard shortcuts: Ctrl/Cmd+Z undo, Ctrl/Cmd+Shift+Z and Ctrl+Y redo, Delete/Backspace
 * deletes the selected point, Escape clears the selection.
 */
export function installShortcuts(actions: StudioCommands): void {
  window.addEventListener("keydown", (event) => {
    if (isTextEntry(event.target)) return;
    const mod = event.ctrlKey || event.metaKey;
    const key = event.key.toLowerCase();
    if (mod && key === "z") {
      event.preventDefault();
      if (event.shiftKey) actions.redo();
      else actions.undo();
    } else if (mod && key === "y") {
      event.preventDefault();
      actions.redo();
    } else if (!mod && (event.key === "Delete" || event.key === "Backspace")) {
      if (actions.interaction.selected === null) return;
      event.preventDefault();
      actions.deleteSelected();
    } else if (event.key === "Escape") {
      actions.interaction.select(null);
    }
  });
}
