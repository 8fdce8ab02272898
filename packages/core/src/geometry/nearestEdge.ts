import { AnimlabInputError } from "../errors.js";

/** The edge of an outline nearest to a query point. */
export interface NearestEdge {
  /** Edge i runs from point i to point i + 1 (for a closed outline, edge n − 1 back to point 0). */
  readonly edge: number;
  /** Where on the edge the nearest point lies: 0 at point i, 1 at point i + 1. */
  readonly u: number;
  /** The nearest point of the edge. */
  readonly point: readonly [number, number];
  /** Its distance from the query. */
  readonly distance: number;
}

/**
 * The edge of a 2D outline nearest to `query` (x, y), by projecting the query on each edge
 * a → b and clamping to the segment (the closest point of a segment, e.g. Ericson, "Real-Time
 * Collision Detection", 2005, §5.1.2):
 *
 *   u = clamp(((q − a) · (b − a)) / |b − a|², 0, 1),   P = a + u (b − a),   d = |P − q|.
 *
 * A zero-length edge has u = 0. Of equally near edges the first wins, so a query nearest to a
 * shared vertex gets the edge that ends there. `xy` is flat [x0, y0, x1, y1, …] with at least
 * two points; a closed outline has n edges, an open one n − 1. O(n), no allocation per edge.
 */
export function nearestEdge(
  xy: ArrayLike<number>,
  closed: boolean,
  query: readonly [number, number],
): NearestEdge {
  const n = Math.floor(xy.length / 2);
  if (n < 2 || xy.length % 2 !== 0) {
    throw new AnimlabInputError("xy", xy, "a flat [x0, y0, x1, y1, …] list of at least 2 points");
  }
  const [qx, qy] = query;
  if (!Number.isFinite(qx) || !Number.isFinite(qy)) {
    throw new AnimlabInputError("query", query, "a point [x, y] of finite numbers");
  }
  const edges = closed ? n : n - 1;
  let best = 0;
  let bestU = 0;
  let bestX = xy[0]!;
  let bestY = xy[1]!;
  let bestDistance2 = Number.POSITIVE_INFINITY;
  for (let i = 0; i < edges; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    const ax = xy[2 * i]!;
    const ay = xy[2 * i + 1]!;
    const dx = xy[2 * j]! - ax;
    const dy = xy[2 * j + 1]! - ay;
    const length2 = dx * dx + dy * dy;
    const u = length2 > 0 ? Math.min(1, Math.max(0, ((qx - ax) * dx + (qy - ay) * dy) / length2)) : 0;
    const px = ax + u * dx;
    const py = ay + u * dy;
    const distance2 = (px - qx) * (px - qx) + (py - qy) * (py - qy);
    if (distance2 < bestDistance2) {
      bestDistance2 = distance2;
      best = i;
      bestU = u;
      bestX = px;
      bestY = py;
    }
  }
  return { edge: best, u: bestU, point: [bestX, bestY], distance: Math.hypot(bestX - qx, bestY - qy) };
}
