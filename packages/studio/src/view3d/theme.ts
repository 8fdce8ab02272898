import {
  CONTROL_POINT_COLOR,
  GUIDE_COLOR,
  HIGHLIGHT_COLOR,
  SAMPLE_COLOR,
  SELECTED_POINT_FILL,
  TANGENT_COLOR,
} from "@animlab/core";

/** The dark colour scheme's query, where there is a window (null in Node). */
const darkScheme =
  typeof window !== "undefined" && typeof window.matchMedia === "function"
    ? window.matchMedia("(prefers-color-scheme: dark)")
    : null;

/**
 * Colours of the 3D view: core's drawing palette (render/palette.ts), so both views read
 * alike, plus the grid's own; the grid and grain points change with the dark theme. The curve
 * colours themselves come from core (pathSceneCurves).
 */
export const THEME_3D = {
  controlPoint: CONTROL_POINT_COLOR,
  selectedPoint: SELECTED_POINT_FILL,
  /** Grain points: core's near-black, or the dark theme's light grey (unseen on its canvas otherwise). */
  get sample(): string {
    return darkScheme?.matches ? "#d0d7de" : SAMPLE_COLOR;
  },
  guide: GUIDE_COLOR,
  tangent: TANGENT_COLOR,
  highlight: HIGHLIGHT_COLOR,
  /** The floor grid's lines, read when a grid is built: light greys, or dim ones in the dark theme. */
  get grid(): string {
    return darkScheme?.matches ? "#262d37" : "#c8ccd4";
  },
  get gridCentre(): string {
    return darkScheme?.matches ? "#3d4652" : "#9aa1ad";
  },
};

/** The scenes' default backgrounds (core's schema: white for paths and motion, #f4f5f7 for FFD). */
const DEFAULT_BACKGROUNDS = new Set(["#ffffff", "#fff", "white", "#f4f5f7"]);

/** The dark theme's canvas token (styles.css --canvas), read once per scheme change. */
let darkCanvas: string | null = null;
darkScheme?.addEventListener("change", () => {
  darkCanvas = null;
});

/**
 * The 3D views' clear colour for a scene's `display.background`: the scene's own colour, except
 * that in the dark theme a default background (white, or the FFD lab's light grey) is the
 * theme's canvas (styles.css --canvas), so a 3D view matches the 2D views and panels around it.
 * The light theme keeps the scene's colour as it is.
 */
export function viewBackground(sceneBackground: string): string {
  if (!darkScheme?.matches || !DEFAULT_BACKGROUNDS.has(sceneBackground.trim().toLowerCase()))
    return sceneBackground;
  darkCanvas ??= getComputedStyle(document.documentElement).getPropertyValue("--canvas").trim() || "#11161d";
  return darkCanvas;
}
