import { t } from "../i18n/index.js";
import { el } from "./dom.js";

/** Which side panel the drawer shows, and whether it is open (remembered across reloads). */
export const DRAWER_MEMORY_KEY = "animlab.studio.drawer.v1";

export type DrawerPanel = "parameters" | "explain";

interface DrawerMemory {
  panel: DrawerPanel;
  open: boolean;
}

function readMemory(storage: Storage | null): DrawerMemory {
  try {
    const parsed: unknown = JSON.parse(storage?.getItem(DRAWER_MEMORY_KEY) ?? "null");
    if (parsed && typeof parsed === "object") {
      const { panel, open } = parsed as Partial<DrawerMemory>;
      return { panel: panel === "explain" ? "explain" : "parameters", open: open !== false };
    }
  } catch {
    // A corrupt entry falls back to the default.
  }
  return { panel: "parameters", open: true };
}

/**
 * The side panels below the wide layout (app/studio.ts, styles.css): from 768 to 1279 px the
 * Parameters and Explain panels share one drawer beside the canvas, with a tab for each, which
 * the user opens and closes (the toolbar's "Panels" button); under 768 px they sit below the
 * canvas and the timeline, one tab at a time. On wide screens both columns show and the tabs are
 * hidden. The state lives in the workspace's data-panel and data-drawer attributes, which the
 * stylesheet reads.
 */
export class PanelDrawer {
  /** The tab bar (role tablist). */
  readonly tabs: HTMLElement;
  /** The toolbar's toggle (shown only where the drawer can close). */
  readonly toggle: HTMLButtonElement;
  private readonly tabButtons: Record<DrawerPanel, HTMLButtonElement>;
  private state: DrawerMemory;

  constructor(
    private readonly workspace: HTMLElement,
    panelIds: Record<DrawerPanel, string>,
    private readonly storage: Storage | null,
  ) {
    this.state = readMemory(storage);
    const tab = (panel: DrawerPanel, text: string) => {
      const button = el("button", {
        className: "panel-tab",
        text,
        testId: `panel-tab-${panel}`,
        attrs: { type: "button", role: "tab", "aria-controls": panelIds[panel] },
      });
      button.addEventListener("click", () => this.show(panel));
      return button;
    };
    this.tabButtons = {
      parameters: tab("parameters", t("panels.parameters")),
      explain: tab("explain", t("panels.explain")),
    };
    this.tabs = el(
      "div",
      {
        className: "panel-tabs",
        testId: "panel-tabs",
        attrs: { role: "tablist", "aria-label": t("panels.tabsLabel") },
      },
      [this.tabButtons.parameters, this.tabButtons.explain],
    );
    this.tabs.addEventListener("keydown", (event) => {
      if (event.key !== "ArrowLeft" && event.key !== "ArrowRight") return;
      event.preventDefault();
      const next: DrawerPanel = this.state.panel === "parameters" ? "explain" : "parameters";
      this.show(next);
      this.tabButtons[next].focus();
    });
    this.toggle = el("button", {
      className: "button drawer-toggle",
      text: t("panels.toggle"),
      testId: "drawer-toggle",
      attrs: { type: "button", title: t("panels.toggleTitle") },
    });
    this.toggle.addEventListener("click", () => this.setOpen(!this.state.open));
    this.apply();
  }

  get panel(): DrawerPanel {
    return this.state.panel;
  }

  get open(): boolean {
    return this.state.open;
  }

  /** Shows `panel` in the drawer (opening it). */
  show(panel: DrawerPanel): void {
    this.state = { panel, open: true };
    this.apply();
  }

  setOpen(open: boolean): void {
    this.state = { ...this.state, open };
    this.apply();
  }

  private apply(): void {
    const { panel, open } = this.state;
    this.workspace.dataset.panel = panel;
    this.workspace.dataset.drawer = open ? "open" : "closed";
    for (const [name, button] of Object.entries(this.tabButtons) as [DrawerPanel, HTMLButtonElement][]) {
      const selected = name === panel;
      button.setAttribute("aria-selected", String(selected));
      button.tabIndex = selected ? 0 : -1;
    }
    this.toggle.setAttribute("aria-expanded", String(open));
    try {
      this.storage?.setItem(DRAWER_MEMORY_KEY, JSON.stringify(this.state));
    } catch {
      // Storage refused: the drawer still works for this visit.
    }
    // Views measure their host on resize; a drawer change resizes the stage.
    window.dispatchEvent(new Event("resize"));
  }
}
