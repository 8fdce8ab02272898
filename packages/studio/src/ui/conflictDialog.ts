import type { AutosaveConflict, ConflictChoice } from "../state/autosave.js";
import { el } from "./dom.js";
import "./persistence.css";
import { currentLanguage, t } from "../i18n/index.js";

/** "12:03:15" in the user's locale. */
export function clockTime(ms: number): string {
  return new Date(ms).toLocaleTimeString(currentLanguage(), {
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
          text: t("conflict.title", { lab: conflict.labTitle }),
          attrs: { id: "conflict-title" },
        }),
        el("p", {
          text: t("conflict.text", { lab: conflict.labTitle, time: clockTime(conflict.theirsSavedAt) }),
        }),
        el("p", {
          className: "version-label",
          text: t("conflict.note"),
        }),
        el("div", { className: "conflict-actions" }, [
          choice("conflict-theirs", t("conflict.theirs"), t("conflict.theirsTitle"), "theirs"),
          choice("conflict-mine", t("conflict.mine"), t("conflict.mineTitle"), "mine"),
          choice("conflict-both", t("conflict.both"), t("conflict.bothTitle"), "both"),
        ]),
      ],
    );
    dialog.addEventListener("cancel", (event) => event.preventDefault());
    document.body.append(dialog);
    dialog.showModal();
  });
}
