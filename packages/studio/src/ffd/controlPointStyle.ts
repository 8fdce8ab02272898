import { Color } from "three";

/** How a control point is shown: as the lattice, hovered (before a click), or selected. */
export type ControlPointState = "plain" | "hovered" | "selected" | "selected-hovered";

/** The design tokens (styles.css :root) the FFD view draws its points with, and their fallbacks. */
const SELECTION_TOKEN = "--course-selection";
const HOVER_TOKEN = "--course-hover";
const SELECTION_FALLBACK = "#ff8c1a";
const HOVER_FALLBACK = "#ffb347";

/** Sphere radius as a multiple of the lattice's point size, per state (selected points stand out). */
const SCALE: Record<ControlPointState, number> = {
  plain: 1,
  hovered: 1.35,
  selected: 1.6,
  "selected-hovered": 1.8,
};

function token(name: string, fallback: string): Color {
  const root = globalThis.document?.documentElement;
  const value = root ? getComputedStyle(root).getPropertyValue(name).trim() : "";
  try {
    return new Color(value || fallback);
  } catch {
    return new Color(fallback);
  }
}

export function controlPointState(selected: boolean, hovered: boolean): ControlPointState {
  if (selected) return hovered ? "selected-hovered" : "selected";
  return hovered ? "hovered" : "plain";
}

/**
 * The FFD view's control-point look: the lattice colour for a plain point, the course's
 * selection orange (--course-selection, as Blender selects) and larger for a selected one, the
 * hover colour (--course-hover) for the point under the pointer, so the user sees what a click
 * will pick. Colours are the studio's design tokens, read once from the page's stylesheet.
 */
export class ControlPointStyle {
  private readonly selection = token(SELECTION_TOKEN, SELECTION_FALLBACK);
  private readonly hover = token(HOVER_TOKEN, HOVER_FALLBACK);

  /** The colour of a point in `state` (`lattice`: the scene's lattice colour). */
  color(state: ControlPointState, lattice: Color): Color {
    if (state === "plain") return lattice;
    return state === "hovered" ? this.hover : this.selection;
  }

  /** The sphere radius of a point in `state`, for a lattice whose plain points are `size`. */
  scale(state: ControlPointState, size: number): number {
    return size * SCALE[state];
  }
}
