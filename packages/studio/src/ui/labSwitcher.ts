import { t } from "../i18n/index.js";
import type { LabKind } from "../state/editableScene.js";
import { el } from "./dom.js";

export interface LabTab {
  kind: LabKind;
  title: string;
  summary: string;
}

/**
 * The lab switcher in the header: one tab per lab (ARIA tabs: arrow keys move between them,
 * the selected one is in the tab order). Choosing a tab calls `onSelect`; `show` marks the
 * open lab.
 */
export class LabSwitcher {
  readonly element: HTMLElement;
  private readonly tabs: Map<LabKind, HTMLButtonElement>;

  constructor(labs: readonly LabTab[], panelId: string, onSelect: (kind: LabKind) => void) {
    this.tabs = new Map(
      labs.map((lab) => {
        // "Path lab" / "路径实验": the word "lab" is dropped on narrow screens (styles.css), the
        // name stays. The names come from the shell catalog (the FFD lab's too).
        const name = t(`labs.${lab.kind}.name`);
        const summary = t(`labs.${lab.kind}.summary`);
        const tab = el(
          "button",
          {
            className: "lab-tab",
            testId: `lab-${lab.kind}`,
            attrs: {
              type: "button",
              role: "tab",
              title: summary,
              "aria-controls": panelId,
              "data-kind": lab.kind,
            },
          },
          [name, el("span", { className: "lab-tab-suffix", text: t("labs.suffix") })],
        );
        tab.addEventListener("click", () => onSelect(lab.kind));
        return [lab.kind, tab] as const;
      }),
    );
    this.element = el(
      "div",
      {
        className: "lab-switcher",
        testId: "lab-switcher",
        attrs: { role: "tablist", "aria-label": t("labs.ariaLabel") },
      },
      [...this.tabs.values()],
    );
    this.element.addEventListener("keydown", (event) => {
      const order = [...this.tabs.keys()];
      const index = order.findIndex((kind) => this.tabs.get(kind) === document.activeElement);
      if (index < 0) return;
      const step = event.key === "ArrowRight" ? 1 : event.key === "ArrowLeft" ? -1 : 0;
      if (step === 0) return;
      event.preventDefault();
      const next = order[(index + step + order.length) % order.length]!;
      this.tabs.get(next)?.focus();
      onSelect(next);
    });
  }

  show(kind: LabKind): void {
    for (const [tabKind, tab] of this.tabs) {
      const selected = tabKind === kind;
      tab.setAttribute("aria-selected", String(selected));
      tab.tabIndex = selected ? 0 : -1;
    }
  }
}
