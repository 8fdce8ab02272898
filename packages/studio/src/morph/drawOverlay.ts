import { type Shape, toView, type ViewTransform } from "@animlab/core";

type Point = [number, number];

/** Feature points are drawn in the palette's green (Okabe–Ito), unlike the orange hints and the keyframes' pink and blue. */
export const FEATURE_COLOR = "#009e73";
/** The pen's and freehand's outline in progress. */
const PEN_COLOR = "#1f2328";

/**
 * The feature marks of one keyframe's outline: a diamond around each feature point (a closed
 * polyline, role "highlight", tagged "feature <key> <n>") and its number n = 1, 2, … in the
 * order of the outline (feature n of one keyframe is interpolated with feature n of the next).
 * The edited keyframe's are drawn larger and numbered; the others' smaller, numbered too.
 */
export function featureMarkShapes(
  points: readonly Point[],
  features: readonly number[],
  view: ViewTransform,
  options: { key: number; edited: boolean },
): Shape[] {
  const shapes: Shape[] = [];
  const r = options.edited ? 9 : 6;
  const sorted = [...new Set(features)].filter((f) => f < points.length).sort((a, b) => a - b);
  sorted.forEach((index, n) => {
    const p = points[index]!;
    const [cx, cy] = toView(view, p[0], p[1]) as [number, number];
    shapes.push(
      {
        type: "polyline",
        role: "highlight",
        points: [cx, cy - r, cx + r, cy, cx, cy + r, cx - r, cy],
        closed: true,
        stroke: FEATURE_COLOR,
        strokeWidth: options.edited ? 2.5 : 1.5,
        tag: `feature ${options.key} ${n + 1}`,
      },
      {
        type: "text",
        role: "label",
        x: cx - r - 3,
        y: cy - r - 2,
        text: String(n + 1),
        size: options.edited ? 14 : 11,
        fill: FEATURE_COLOR,
        anchor: "end",
      },
    );
  });
  return shapes;
}

/** What penShapes draws besides the pen's own points. */
export interface PenOverlayOptions {
  /** The pointer (drawing coordinates): the rubber band runs from the last point to it. */
  cursor: [number, number] | null;
  /** The pointer is on the first point and a click would close the outline (it is ringed). */
  closing: boolean;
  /** Outlines already drawn for a new scene (scene units), in the first and last keyframe colours. */
  drafts: readonly (readonly Point[])[];
  colors: readonly [string, string];
}

/**
 * The outline being drawn: a new scene's outlines drawn so far (role "curve" would be counted as
 * the scene's, so they are guides: role "control-polygon", tagged "draft <k>"), the pen's points
 * (circle role "phantom-point", index i; the first larger, ringed when a click would close) and
 * its polyline with the rubber band to the pointer (tag "pen"), or the freehand stroke (tag
 * "freehand").
 */
export function penShapes(
  draw: { readonly pen: readonly Point[]; readonly stroke: readonly Point[] | null },
  view: ViewTransform,
  options: PenOverlayOptions,
): Shape[] {
  const flat = (points: readonly Point[]) => points.flatMap((p) => toView(view, p[0], p[1]));
  const shapes: Shape[] = options.drafts.map((points, k) => ({
    type: "polyline",
    role: "control-polygon",
    points: flat(points),
    closed: true,
    stroke: options.colors[k === 0 ? 0 : 1],
    strokeWidth: 2.5,
    tag: `draft ${k}`,
  }));
  if (draw.stroke) {
    shapes.push({
      type: "polyline",
      role: "control-polygon",
      points: flat(draw.stroke),
      closed: false,
      stroke: PEN_COLOR,
      strokeWidth: 1.5,
      tag: "freehand",
    });
  }
  if (draw.pen.length > 0) {
    const line = flat(draw.pen);
    if (options.cursor) line.push(options.cursor[0], options.cursor[1]);
    shapes.push({
      type: "polyline",
      role: "control-polygon",
      points: line,
      closed: false,
      stroke: PEN_COLOR,
      strokeWidth: 1.5,
      dash: "5 3",
      tag: "pen",
    });
    draw.pen.forEach((p, i) => {
      const [cx, cy] = toView(view, p[0], p[1]) as [number, number];
      const first = i === 0;
      shapes.push({
        type: "circle",
        role: "phantom-point",
        cx,
        cy,
        r: first ? (options.closing ? 8 : 6) : 4,
        fill: first && options.closing ? "#ffcc00" : "#ffffff",
        stroke: PEN_COLOR,
        strokeWidth: 2,
        index: i,
      });
    });
  }
  return shapes;
}
