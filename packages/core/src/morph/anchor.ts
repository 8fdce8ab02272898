import { vertexCentroid } from "./polygon.js";

/** Where a chain of edge vectors is pinned: its first point, its vertex centroid, or point k. */
export type Anchor = "first" | "centroid" | number;

/** The anchor point of an outline. */
export function anchorPoint(xy: ArrayLike<number>, anchor: Anchor): [number, number] {
  if (anchor === "centroid") return vertexCentroid(xy);
  const k = anchor === "first" ? 0 : anchor;
  return [xy[2 * k]!, xy[2 * k + 1]!];
}

/** Translates `xy` in place so that its anchor point is (x, y). */
export function moveAnchorTo(xy: Float64Array, anchor: Anchor, x: number, y: number): void {
  const [ax, ay] = anchorPoint(xy, anchor);
  const dx = x - ax;
  const dy = y - ay;
  for (let i = 0; i < xy.length; i += 2) {
    xy[i] = xy[i]! + dx;
    xy[i + 1] = xy[i + 1]! + dy;
  }
}
