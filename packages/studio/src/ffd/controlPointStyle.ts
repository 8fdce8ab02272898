import { CONTROL_POINT_COLORS, type ControlPointColors } from "@animlab/three";
import { Color } from "three";

export { type ControlPointState, controlPointState } from "@animlab/three";

/** The design tokens (styles.css :root) the FFD view draws its points with; @animlab/three's colours are the fallbacks. */
const SELECTION_TOKEN = "--course-selection";
const HOVER_TOKEN = "--course-hover";

function token(name: string, fallback: string): Color {
  const root = globalThis.document?.documentElement;
  const value = root ? getComputedStyle(root).getPropertyValue(name).trim() : "";
  try {
    return new Color(value || fallback);
  } catch {
    return new Color(fallback);
  }
}

/**
 * The studio's selection and hover colours for the FFD lattice (@animlab/three's
 * FfdLatticeObject draws the points, sizes and order; the look is shared with `animlab
 * render`): the course's selection orange (--course-selection, as Blender selects) and the
 * hover colour (--course-hover) for the point under the pointer, read once from the page's
 * stylesheet, so the dark theme's lighter orange is used there; @animlab/three's
 * CONTROL_POINT_COLORS (the light theme's values) where there is no stylesheet.
 */
export function controlPointColors(): ControlPointColors {
  return {
    selection: token(SELECTION_TOKEN, CONTROL_POINT_COLORS.selection),
    hover: token(HOVER_TOKEN, CONTROL_POINT_COLORS.hover),
  };
}
