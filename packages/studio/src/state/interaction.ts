import { Emitter } from "./emitter.js";

/** The curve point nearest to the pointer (core's closestPointOnCurve), for the Explain panel. */
export interface Hover {
  segment: number;
  u: number;
  point: number[];
}

/**
 * Transient UI state that is not part of the scene and not undoable: the selected control
 * point and the segment under the pointer.
 */
export class InteractionState {
  private selectedIndex: number | null = null;
  private hovered: Hover | null = null;
  readonly changed = new Emitter<void>();

  get selected(): number | null {
    return this.selectedIndex;
  }

  get hover(): Hover | null {
    return this.hovered;
  }

  select(index: number | null): void {
    if (index === this.selectedIndex) return;
    this.selectedIndex = index;
    this.changed.emit();
  }

  setHover(hover: Hover | null): void {
    const same =
      hover === this.hovered ||
      (hover !== null &&
        this.hovered !== null &&
        hover.segment === this.hovered.segment &&
        hover.u === this.hovered.u);
    if (same) return;
    this.hovered = hover;
    this.changed.emit();
  }

  /** Drops a selection or hover that no longer exists in a scene with `pointCount` points. */
  clampTo(pointCount: number, segmentCount: number): void {
    let changed = false;
    if (this.selectedIndex !== null && this.selectedIndex >= pointCount) {
      this.selectedIndex = null;
      changed = true;
    }
    if (this.hovered !== null && this.hovered.segment >= segmentCount) {
      this.hovered = null;
      changed = true;
    }
    if (changed) this.changed.emit();
  }
}
