import type { CDPSession, Locator } from "@playwright/test";
import type { Point } from "./fixtures.js";

/**
 * Touch helpers of the 2D views' phone specs (path-touch, morph-touch, view2d-phone): where the
 * control points are on the screen, and a gesture of one or more fingers sent through the
 * DevTools protocol (Playwright's touchscreen taps only; pinches need Input.dispatchTouchEvent).
 */

/** The centres of the `circle.control-point`s of an SVG view, on the screen (client CSS px). */
export async function screenControlPoints(view: Locator): Promise<Point[]> {
  return view.evaluate((svg) => {
    const matrix = (svg as SVGSVGElement).getScreenCTM()!;
    return [...svg.querySelectorAll("circle.control-point")].map((c) => {
      const p = new DOMPoint(Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))).matrixTransform(
        matrix,
      );
      return [p.x, p.y] as Point;
    });
  });
}

type Touch = { x: number; y: number; id: number };

/** Fingers from `from` to `to` (client px, one entry a finger) in `steps` moves, then lifted. */
export async function touchGesture(cdp: CDPSession, from: Point[], to: Point[], steps = 8): Promise<void> {
  const at = (t: number): Touch[] =>
    from.map((start, id) => ({
      x: start[0] + (to[id]![0] - start[0]) * t,
      y: start[1] + (to[id]![1] - start[1]) * t,
      id,
    }));
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(0) });
  for (let step = 1; step <= steps; step++)
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(step / steps) });
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
}
