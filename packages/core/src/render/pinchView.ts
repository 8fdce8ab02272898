import type { ViewTransform } from "./viewTransform.js";

/** A position in view coordinates (drawing units, x right, y down). */
export type ViewPoint = readonly [number, number];

/**
 * The view after a two-finger gesture that started with the fingers at `start` (view
 * coordinates, under `view`) and has them at `now`: a similarity that keeps the scene point
 * under the fingers' starting midpoint under their current midpoint, scaled by the ratio of the
 * fingers' distances (pinch to zoom and two-finger pan in one; the rotation of the fingers is
 * ignored). With m0, m1 the midpoints, k = |a1 − b1| / |a0 − b0| and q = toScene(view, m0):
 *
 *   scale' = k · scale,   offsetX' = m1x − scale' · qx,   offsetY' = m1y + scale' · qy
 *
 * (viewTransform.ts: viewX = offsetX + scale · x, viewY = offsetY − scale · y). Fingers that
 * started at one place (distance 0) only pan.
 */
export function pinchView(
  view: ViewTransform,
  start: readonly [ViewPoint, ViewPoint],
  now: readonly [ViewPoint, ViewPoint],
): ViewTransform {
  const [a0, b0] = start;
  const [a1, b1] = now;
  const startDistance = Math.hypot(b0[0] - a0[0], b0[1] - a0[1]);
  const nowDistance = Math.hypot(b1[0] - a1[0], b1[1] - a1[1]);
  const ratio = startDistance > 0 && nowDistance > 0 ? nowDistance / startDistance : 1;
  const m0x = (a0[0] + b0[0]) / 2;
  const m0y = (a0[1] + b0[1]) / 2;
  const m1x = (a1[0] + b1[0]) / 2;
  const m1y = (a1[1] + b1[1]) / 2;
  const qx = (m0x - view.offsetX) / view.scale;
  const qy = (view.offsetY - m0y) / view.scale;
  const scale = view.scale * ratio;
  return { scale, offsetX: m1x - scale * qx, offsetY: m1y + scale * qy };
}
