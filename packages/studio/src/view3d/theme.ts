/**
 * Colours of the 3D view, the same as core's 2D drawing palette (render/palette.ts), so both
 * views read alike. The curve colours themselves come from core (pathSceneCurves).
 */
export const THEME_3D = {
  controlPoint: "#d62728",
  selectedPoint: "#ffffff",
  sample: "#222222",
  guide: "#9a9a9a",
  tangent: "#2ca02c",
  highlight: "#ff7f0e",
  grid: "#c8ccd4",
  gridCentre: "#9aa1ad",
} as const;
