/**
 * A drawing: a display list in view (pixel) coordinates, x to the right and y down, built by
 * core from a scene and turned into SVG by {@link drawingToSvg} (CLI, studio export) or into
 * live SVG elements by the studio. One builder serves every output, so the exported picture is
 * the picture on screen.
 */
export interface Drawing {
  width: number;
  height: number;
  background: string;
  shapes: Shape[];
}

/** What a shape shows; the studio and tests select shapes by role. */
export type ShapeRole =
  | "curve"
  | "compare-curve"
  /** The scene's own curve drawn over the compared tensions (pathSceneDrawing's currentOnTop). */
  | "current-curve"
  | "sample"
  | "control-point"
  | "control-polygon"
  | "tangent"
  | "phantom-point"
  | "label"
  | "legend"
  /** The legend entry of the current curve. */
  | "legend-current"
  | "highlight"
  | "arc-length-marker"
  | "uniform-marker"
  | "object";

/** A polyline (or, closed, a polygon) of a Drawing, in view pixels. */
export interface PolylineShape {
  type: "polyline";
  role: ShapeRole;
  /** Flat view coordinates x0, y0, x1, y1, ... */
  points: number[];
  closed: boolean;
  stroke: string;
  strokeWidth: number;
  dash?: string;
  /** Fill of a closed shape (default none). */
  fill?: string;
  /** Free-form tag, e.g. the tau of a compared curve. */
  tag?: string;
}

/**
 * A filled circle of a Drawing (control points, samples, markers), centre (cx, cy) and radius r in
 * view pixels.
 */
export interface CircleShape {
  type: "circle";
  role: ShapeRole;
  cx: number;
  cy: number;
  r: number;
  fill: string;
  stroke?: string;
  strokeWidth?: number;
  /** Index of the control point or sample it marks. */
  index?: number;
}

/**
 * A line of text of a Drawing at (x, y) in view pixels (the baseline's anchor point), `size` in
 * pixels.
 */
export interface TextShape {
  type: "text";
  role: ShapeRole;
  x: number;
  y: number;
  text: string;
  size: number;
  fill: string;
  anchor?: "start" | "middle" | "end";
}

/**
 * One element of a Drawing's display list, painted in list order (later shapes over earlier ones).
 */
export type Shape = PolylineShape | CircleShape | TextShape;
