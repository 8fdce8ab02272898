import { t } from "../i18n/index.js";
import type { LabKind } from "../state/editableScene.js";
import { el } from "./dom.js";

/** The labs whose first-step hint was dismissed (a JSON array of kinds). */
export const FIRST_STEP_MEMORY_KEY = "animlab.studio.firstStepDismissed.v1";

/** What to do first in each lab, on its default example. */
export const FIRST_STEPS: Readonly<Record<LabKind, string>> = {
  path: t("firstStep.path"),
  motion: t("firstStep.motion"),
  morph: t("firstStep.morph"),
  ffd: t("firstStep.ffd"),
};

function readDismissed(storage: Storage | null): Set<string> {
  try {
    const parsed: unknown = JSON.parse(storage?.getItem(FIRST_STEP_MEMORY_KEY) ?? "[]");
    return new Set(Array.isArray(parsed) ? parsed.filter((kind) => typeof kind === "string") : []);
  } catch {
    return new Set();
  }
}

/**
 * A one-line hint above the canvas on a lab's first visit, saying what to do first; its ×
 * dismisses it for good in that lab (remembered in `storage`).
 */
export class FirstStepHint {
  readonly element: HTMLElement;
  private readonly text: HTMLElement;
  private kind: LabKind | null = null;

  constructor(private readonly storage: Storage | null) {
    this.text = el("span", { className: "first-step-text" });
    const dismiss = el("button", {
      className: "first-step-dismiss",
      testId: "first-step-dismiss",
      attrs: { type: "button", "aria-label": t("firstStep.dismissLabel"), title: t("firstStep.dismiss") },
    });
    dismiss.addEventListener("click", () => this.dismiss());
    this.element = el("div", { className: "first-step", testId: "first-step", attrs: { role: "note" } }, [
      this.text,
      dismiss,
    ]);
    this.element.hidden = true;
  }

  /** Shows the hint of `kind` unless it was dismissed. */
  show(kind: LabKind): void {
    this.kind = kind;
    this.text.textContent = FIRST_STEPS[kind];
    this.element.hidden = readDismissed(this.storage).has(kind);
  }

  private dismiss(): void {
    if (this.kind === null) return;
    const dismissed = readDismissed(this.storage);
    dismissed.add(this.kind);
    try {
      this.storage?.setItem(FIRST_STEP_MEMORY_KEY, JSON.stringify([...dismissed]));
    } catch {
      // Storage refused: dismissed for this visit only.
    }
    this.element.hidden = true;
    window.dispatchEvent(new Event("resize"));
  }
}
