import type { AutosaveConflict, ConflictChoice } from "../state/autosave.js";
import { el } from "./dom.js";
import "./persistence.css";

/** "12:03:15" in the user's locale. */
export function clockTime(ms: number): string {
  return new Date(ms).toLocaleTimeString(undefined, {
    hour: "2-digit",
    minute: "2-digit",
    second: "2-digit",
  });
}

let queue: Promise<unknown> = Promise.resolve();

/**
 * Asks what to keep when another tab saved a lab while this tab had unsaved changes: Take
 * theirs (their scene here, yours one Undo away), Keep mine (yours is saved, theirs kept as a
 * version), Keep both (theirs here, yours kept as a pinned version "Your copy"). A modal
 * dialog; questions about several labs come one after another. Escape is not an answer.
 */
export function askConflict(conflict: AutosaveConflict): Promise<ConflictChoice> {
  const next = queue.then(() => ask(conflict));
  queue = next.catch(() => undefined);
  return next;
}

function ask(conflict: AutosaveConflict): Promise<ConflictChoice> {
  return new Promise((resolve) => {
    const choice = (testId: string, text: string, title: string, value: ConflictChoice) => {
      const button = el("button", { className: "button", text, testId, attrs: { type: "button", title } });
      button.addEventListener("click", () => {
        dialog.close();
        dialog.remove();
        resolve(value);
      });
      return button;
    };
    const dialog = el(
      "dialog",
      {
        className: "persistence-dialog",
        testId: "conflict-dialog",
        attrs: { "aria-labelledby": "conflict-title", role: "alertdialog" },
      },
      [
        el("h2", {
          text: `The ${conflict.labTitle} changed in another tab`,
          attrs: { id: "conflict-title" },
        }),
        el("p", {
          text: `Another tab saved the ${conflict.labTitle} at ${clockTime(conflict.theirsSavedAt)} while this tab had changes of its own. What should the ${conflict.labTitle} keep?`,
        }),
        el("p", {
          className: "version-label",
          text: "Nothing is thrown away: the version you do not keep stays in Versions….",
        }),
        el("div", { className: "conflict-actions" }, [
          choice(
            "conflict-theirs",
            "Take theirs",
            "Show the other tab's scene here (Undo brings yours back)",
            "theirs",
          ),
          choice(
            "conflict-mine",
            "Keep mine",
            "Save this tab's scene over theirs (theirs is kept as a version)",
            "mine",
          ),
          choice("conflict-both", "Keep both", "Show theirs; keep yours as a copy in Versions…", "both"),
        ]),
      ],
    );
    dialog.addEventListener("cancel", (event) => event.preventDefault());
    document.body.append(dialog);
    dialog.showModal();
  });
}
