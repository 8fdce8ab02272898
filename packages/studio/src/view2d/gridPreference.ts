import { Emitter } from "../state/emitter.js";

/** Where the 2D views' grid setting is remembered (a view preference, not part of any scene). */
export const GRID_MEMORY_KEY = "animlab.studio.grid.v1";

/** The grid step a first visit starts with (scene units). */
export const DEFAULT_GRID_STEP = 20;

/** The 2D view's optional grid: shown or not, and its step in scene units. */
export interface GridSetting {
  readonly enabled: boolean;
  readonly step: number;
}

function readSetting(storage: Storage | null): GridSetting {
  try {
    const parsed: unknown = JSON.parse(storage?.getItem(GRID_MEMORY_KEY) ?? "null");
    if (parsed && typeof parsed === "object") {
      const { enabled, step } = parsed as Partial<GridSetting>;
      if (typeof enabled === "boolean" && typeof step === "number" && step > 0 && Number.isFinite(step))
        return { enabled, step };
    }
  } catch {
    // an unreadable setting is the default
  }
  return { enabled: false, step: DEFAULT_GRID_STEP };
}

/**
 * The grid, axes and snapping preference of the 2D path views, remembered in localStorage like
 * the other view settings. When enabled the view draws the grid and its axes under the curve and
 * snaps added and dragged points to multiples of `step`. It is never written into the scene, so
 * saved files and exported SVG/PNG pictures stay without it.
 */
export class GridPreference {
  private current: GridSetting;
  readonly changed = new Emitter<GridSetting>();

  constructor(private readonly storage: Storage | null = globalThis.localStorage ?? null) {
    this.current = readSetting(storage);
  }

  get setting(): GridSetting {
    return this.current;
  }

  setEnabled(enabled: boolean): void {
    this.update({ ...this.current, enabled });
  }

  /** Sets the step (scene units); false (and nothing changed) unless it is a finite number > 0. */
  setStep(step: number): boolean {
    if (!(step > 0) || !Number.isFinite(step)) return false;
    this.update({ ...this.current, step });
    return true;
  }

  private update(setting: GridSetting): void {
    if (setting.enabled === this.current.enabled && setting.step === this.current.step) return;
    this.current = setting;
    try {
      this.storage?.setItem(GRID_MEMORY_KEY, JSON.stringify(setting));
    } catch {
      // storage full or blocked: the setting still holds for this visit
    }
    this.changed.emit(setting);
  }
}
