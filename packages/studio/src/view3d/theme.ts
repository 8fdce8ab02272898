import {
  CONTROL_POINT_COLOR,
  GUIDE_COLOR,
  HIGHLIGHT_COLOR,
  SAMPLE_COLOR,
  SELECTED_POINT_FILL,
  TANGENT_COLOR,
} from "@animlab/core";

/**
 * Colours of the 3D view: core's drawing palette (render/palette.ts), so both views read
 * alike, plus the grid's own. The curve colours themselves come from core (pathSceneCurves).
 */
export const THEME_3D = {
  controlPoint: CONTROL_POINT_COLOR,
  selectedPoint: SELECTED_POINT_FILL,
  sample: SAMPLE_COLOR,
  guide: GUIDE_COLOR,
  tangent: TANGENT_COLOR,
  highlight: HIGHLIGHT_COLOR,
  grid: "#c8ccd4",
  gridCentre: "#9aa1ad",
} as const;
