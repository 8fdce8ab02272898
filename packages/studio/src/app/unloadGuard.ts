import type { StudioPersistence } from "../state/persistence.js";

/**
 * Asks before the tab closes or reloads when that would lose work: a lab's conflict with
 * another tab is unanswered, or storage refused a save (the work is only in this tab), or
 * `unstored` says so (no storage at all and something was edited). With
 * autosave working nothing is lost on close, so the browser is not asked to prompt.
 */
export function installUnloadGuard(
  persistence: StudioPersistence,
  unstored: () => boolean = () => false,
): void {
  window.addEventListener("beforeunload", (event) => {
    if (!persistence.atRisk && !unstored()) return;
    event.preventDefault();
    event.returnValue = ""; // older Chromium prompts only with returnValue set
  });
}
