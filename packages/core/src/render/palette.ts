/**
 * Colours for overlaid curves: the Okabe-Ito palette (Okabe and Ito, "Color Universal Design",
 * 2008), distinguishable under the common colour-vision deficiencies, without its yellow, which
 * is too faint on white.
 */
export const SERIES_COLORS = [
  "#0072b2",
  "#d55e00",
  "#009e73",
  "#cc79a7",
  "#e69f00",
  "#56b4e9",
  "#000000",
] as const;

/**
 * The colour of overlaid curve `index` (0, 1, …): SERIES_COLORS in order, repeating; negative
 * indices wrap too.
 */
export function seriesColor(index: number): string {
  return SERIES_COLORS[((index % SERIES_COLORS.length) + SERIES_COLORS.length) % SERIES_COLORS.length]!;
}

/** Fill and ring of an unselected control point (role `control-point`): red. */
export const CONTROL_POINT_COLOR = "#d62728";
/** Fill of the sampled points on a curve (role `sample`): near-black. */
export const SAMPLE_COLOR = "#222222";
/** Stroke of the guides (grey): the dashed control polygon, a legend's box, a plot's zero line. */
export const GUIDE_COLOR = "#9a9a9a";
/** Stroke of the tangent handles at the control points (role `tangent`): green. */
export const TANGENT_COLOR = "#2ca02c";
/** Stroke of the highlighted segment, the Explain panel's (role `highlight`): orange. */
export const HIGHLIGHT_COLOR = "#ff7f0e";
/** A selected control point is filled in the selection orange (the studio's --course-selection, as Blender selects)… */
export const SELECTED_POINT_FILL = "#ff8c1a";
/** …inside a dark ring, so it reads as stronger than an unselected point, never weaker. */
export const SELECTED_POINT_RING = "#1f2328";

/**
 * `color` (#rrggbb) mixed with white: `amount` 0 keeps it, 1 gives white. Each channel is
 * c + (255 − c) · amount, rounded (the "faded" reference curves behind the current one).
 */
export function fadedColor(color: string, amount: number): string {
  const match = /^#([0-9a-f]{6})$/i.exec(color);
  if (!match) return color;
  const value = Number.parseInt(match[1]!, 16);
  const channels = [value >> 16, (value >> 8) & 0xff, value & 0xff].map((c) =>
    Math.round(c + (255 - c) * Math.min(1, Math.max(0, amount))),
  );
  return `#${channels.map((c) => c.toString(16).padStart(2, "0")).join("")}`;
}
