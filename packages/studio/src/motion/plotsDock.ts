import { t } from "../i18n/index.js";
import { type Child, el } from "../ui/dom.js";

/** Where the dock's height and enlarged state are remembered (one JSON object). */
export const PLOTS_DOCK_MEMORY_KEY = "animlab.studio.motion.dock.v1";

/** The smallest dock the handle allows, and the least height the view keeps above it. */
const MIN_DOCK_HEIGHT = 140;
const MIN_VIEW_HEIGHT = 180;
/** One arrow-key press on the handle (Shift: four times as much). */
const KEY_STEP = 24;

interface DockMemory {
  /** CSS px; null until the user resizes the dock (motion.css then gives it a share of the stage). */
  height: number | null;
  enlarged: boolean;
}

function readMemory(): DockMemory {
  const fallback = { height: null, enlarged: false };
  try {
    const raw = globalThis.localStorage?.getItem(PLOTS_DOCK_MEMORY_KEY);
    const parsed = raw ? (JSON.parse(raw) as Partial<DockMemory>) : {};
    const height = Number(parsed.height);
    return {
      height: parsed.height != null && Number.isFinite(height) && height >= MIN_DOCK_HEIGHT ? height : null,
      enlarged: parsed.enlarged === true,
    };
  } catch {
    return fallback;
  }
}

function writeMemory(memory: DockMemory): void {
  try {
    globalThis.localStorage?.setItem(PLOTS_DOCK_MEMORY_KEY, JSON.stringify(memory));
  } catch {
    // Storage refused: the dock still resizes, it is just not remembered.
  }
}

/**
 * The Motion stage's lower area, under the view and the timeline: the speed curve and the
 * plots. Its top edge is a resize handle (drag it, or focus it and press ↑/↓) and its bar has
 * an "Enlarge plots" toggle; both are remembered across reloads. The content scrolls inside
 * the dock, so every control stays reachable whatever its height. `stage` is the grid whose
 * `--motion-dock-height` and `data-plots` the dock sets (motion.css lays it out).
 */
export class PlotsDock {
  readonly bar: HTMLElement;
  readonly element: HTMLElement;
  private readonly handle: HTMLElement;
  private readonly enlarge: HTMLButtonElement;
  private memory = readMemory();
  private drag: { pointerId: number; startY: number; startHeight: number } | null = null;

  constructor(
    private readonly stage: HTMLElement,
    title: string,
    children: Child[],
    /** Shown in the bar beside the title (the plots' hover readout). */
    barContent?: HTMLElement,
  ) {
    this.handle = el("div", {
      className: "dock-handle",
      testId: "plots-dock-handle",
      attrs: {
        role: "separator",
        tabindex: "0",
        "aria-orientation": "horizontal",
        "aria-label": t("motion:plots.resizeLabel"),
        title: t("motion:plots.resizeTitle"),
      },
    });
    this.enlarge = el("button", {
      className: "button small dock-enlarge",
      testId: "plots-enlarge",
      attrs: { type: "button" },
    });
    this.enlarge.addEventListener("click", () => this.setEnlarged(!this.memory.enlarged));
    this.bar = el("div", { className: "dock-bar", testId: "plots-dock-bar" }, [
      this.handle,
      el("h2", { className: "dock-title", text: title }),
      barContent,
      this.enlarge,
    ]);
    // The dock is the container of motion.css's container queries; its content is the grid.
    this.element = el("div", { className: "motion-dock", testId: "plots-dock" }, [
      el("div", { className: "motion-dock-content" }, children),
    ]);

    this.handle.addEventListener("pointerdown", (event) => {
      if (event.button !== 0) return;
      event.preventDefault();
      this.handle.setPointerCapture(event.pointerId);
      this.drag = { pointerId: event.pointerId, startY: event.clientY, startHeight: this.currentHeight() };
      this.stage.classList.add("resizing-dock");
    });
    this.handle.addEventListener("pointermove", (event) => {
      if (this.drag?.pointerId !== event.pointerId) return;
      this.setHeight(this.drag.startHeight + (this.drag.startY - event.clientY), false);
    });
    const end = (event: PointerEvent) => {
      if (this.drag?.pointerId !== event.pointerId) return;
      this.drag = null;
      this.stage.classList.remove("resizing-dock");
      writeMemory(this.memory);
    };
    this.handle.addEventListener("pointerup", end);
    this.handle.addEventListener("pointercancel", end);
    this.handle.addEventListener("keydown", (event) => {
      const step = event.shiftKey ? 4 * KEY_STEP : KEY_STEP;
      const delta = event.key === "ArrowUp" ? step : event.key === "ArrowDown" ? -step : 0;
      if (delta === 0) return;
      event.preventDefault();
      this.setHeight(this.currentHeight() + delta, true);
    });
    this.apply();
  }

  /** The dock's height on screen now (the enlarged share, or the remembered height). */
  private currentHeight(): number {
    const measured = this.element.getBoundingClientRect().height;
    return measured > 0 ? measured : (this.memory.height ?? MIN_DOCK_HEIGHT);
  }

  /** Sets the dock's height (clamped so the view keeps its share) and leaves the enlarged mode. */
  private setHeight(height: number, save: boolean): void {
    // The view (the stage's first row) gives up height down to MIN_VIEW_HEIGHT, no further.
    const view = this.stage.firstElementChild?.getBoundingClientRect().height ?? 0;
    const dock = this.element.getBoundingClientRect().height;
    const max = view > 0 ? Math.max(MIN_DOCK_HEIGHT, dock + view - MIN_VIEW_HEIGHT) : height;
    this.memory = { height: Math.round(Math.min(max, Math.max(MIN_DOCK_HEIGHT, height))), enlarged: false };
    this.apply();
    if (save) writeMemory(this.memory);
  }

  private setEnlarged(enlarged: boolean): void {
    this.memory = { ...this.memory, enlarged };
    this.apply();
    writeMemory(this.memory);
  }

  private apply(): void {
    const { height, enlarged } = this.memory;
    if (height === null) this.stage.style.removeProperty("--motion-dock-height");
    else this.stage.style.setProperty("--motion-dock-height", `${height}px`);
    this.stage.dataset.plots = enlarged ? "enlarged" : "normal";
    this.enlarge.textContent = enlarged ? t("motion:plots.shrink") : t("motion:plots.enlarge");
    this.enlarge.setAttribute("aria-pressed", String(enlarged));
    this.handle.setAttribute("aria-valuenow", String(Math.round(this.currentHeight())));
    this.handle.setAttribute("aria-valuemin", String(MIN_DOCK_HEIGHT));
  }
}
