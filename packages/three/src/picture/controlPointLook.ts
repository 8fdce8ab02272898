/** How a control point is shown: as the lattice, hovered (before a click), or selected. */
export type ControlPointState = "plain" | "hovered" | "selected" | "selected-hovered";

/** The state of a point that is (or is not) selected and (or not) under the pointer. */
export function controlPointState(selected: boolean, hovered: boolean): ControlPointState {
  if (selected) return hovered ? "selected-hovered" : "selected";
  return hovered ? "hovered" : "plain";
}

/**
 * A control point's sphere radius as a fraction of the lattice's diagonal |S + T + U| (one rule
 * for the studio and the CLI: the studio drew 0.013, the CLI 0.012 before issue 14).
 */
export const CONTROL_POINT_RADIUS = 0.013;

/** Sphere radius as a multiple of {@link controlPointRadius}, per state: selected points stand out. */
export const CONTROL_POINT_SCALE: Readonly<Record<ControlPointState, number>> = Object.freeze({
  plain: 1,
  hovered: 1.35,
  selected: 1.6,
  "selected-hovered": 1.8,
});

/**
 * The selection and hover colours: the course's selection orange (as Blender selects) and a
 * lighter orange for the point under the pointer. The studio takes them from its design tokens
 * (--course-selection, --course-hover), of which these are the light theme's values.
 */
export const CONTROL_POINT_COLORS: Readonly<{ selection: string; hover: string }> = Object.freeze({
  selection: "#ff8c1a",
  hover: "#ffb347",
});

/** The plain control points' radius for a lattice with axes `s`, `t`, `u`: CONTROL_POINT_RADIUS · |S + T + U|. */
export function controlPointRadius({
  s,
  t,
  u,
}: {
  readonly s: ArrayLike<number>;
  readonly t: ArrayLike<number>;
  readonly u: ArrayLike<number>;
}): number {
  return (
    CONTROL_POINT_RADIUS * Math.hypot(s[0]! + t[0]! + u[0]!, s[1]! + t[1]! + u[1]!, s[2]! + t[2]! + u[2]!)
  );
}
