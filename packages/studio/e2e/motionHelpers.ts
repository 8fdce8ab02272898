import type { Locator, Page } from "@playwright/test";
import { countPixels, readCanvas, unlikeWhite } from "./canvasPixels.js";
import { expect, type Point, parsePoints, setRange } from "./fixtures.js";

/**
 * Opens the Motion lab with the lab switcher (it starts on motion-car-road) and waits for its
 * first drawing (the lab draws on the next animation frame; the time readout is written then).
 */
export async function openMotionLab(page: Page): Promise<void> {
  await page.getByTestId("lab-motion").click();
  await expect(page.getByTestId("lab-motion")).toHaveAttribute("aria-selected", "true");
  await expect(page.getByTestId("motion-stage")).toBeVisible();
  await expect(page.getByTestId("time-display")).not.toBeEmpty();
}

/** Moves the timeline's scrubber to `time` seconds (input events, as a drag of it does). */
export async function scrubTo(page: Page, time: number): Promise<void> {
  await setRange(page.getByTestId("scrubber"), [time]);
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", String(time));
}

/**
 * The car's body outline (the first `polygon.object`: core draws the body, then the
 * windscreen). Its vertices, in the car's frame (nose along +x), are the two rear corners
 * (points 0 and 5) and the two front corners (points 2 and 3), so the middle of the rear edge
 * to the middle of the front edge is the car's long axis, and their midpoint its position.
 */
export async function carPose(page: Page): Promise<{ centre: Point; direction: Point; points: Point[] }> {
  const points = parsePoints(await page.locator("polygon.object").first().getAttribute("points"));
  expect(points).toHaveLength(6);
  const mid = (a: Point, b: Point): Point => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const rear = mid(points[0]!, points[5]!);
  const front = mid(points[2]!, points[3]!);
  return {
    centre: mid(rear, front),
    direction: [front[0] - rear[0], front[1] - rear[1]],
    points,
  };
}

/** The centroid of a polygon's vertices. */
export function centroid(points: readonly Point[]): Point {
  const sum = points.reduce<Point>((acc, p) => [acc[0] + p[0], acc[1] + p[1]], [0, 0]);
  return [sum[0] / points.length, sum[1] / points.length];
}

/** The nearest vertex of a polyline to `p`, its distance, and the polyline's direction there. */
export function nearestOnPolyline(
  polyline: readonly Point[],
  p: Point,
): { distance: number; direction: Point } {
  let best = 0;
  let bestDistance = Number.POSITIVE_INFINITY;
  polyline.forEach((q, i) => {
    const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  });
  // The distance to the two chords at that vertex (the polyline, not just its vertices).
  for (const [a, b] of [
    [polyline[best - 1], polyline[best]],
    [polyline[best], polyline[best + 1]],
  ] as const) {
    if (!a || !b) continue;
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const length2 = dx * dx + dy * dy;
    const t =
      length2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2));
    bestDistance = Math.min(bestDistance, Math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]));
  }
  const before = polyline[Math.max(0, best - 1)]!;
  const after = polyline[Math.min(polyline.length - 1, best + 1)]!;
  return { distance: bestDistance, direction: [after[0] - before[0], after[1] - before[1]] };
}

/** The angle between two directions, in degrees (0..180). */
export function angleBetween(a: Point, b: Point): number {
  const dot = a[0] * b[0] + a[1] * b[1];
  const cosine = dot / (Math.hypot(a[0], a[1]) * Math.hypot(b[0], b[1]));
  return (Math.acos(Math.max(-1, Math.min(1, cosine))) * 180) / Math.PI;
}

/** The points of a plot's polyline (core's plot drawing, data-tag = the series), in its SVG's user units. */
export async function plotPoints(page: Page, name: "s" | "v" | "a"): Promise<Point[]> {
  return parsePoints(
    await page
      .locator(`[data-testid="plot-${name}"] polyline.curve[data-tag="${name}"]`)
      .getAttribute("points"),
  );
}

/**
 * The page position of an SVG element's centre (e.g. a key of the speed editor), with the whole
 * speed editor scrolled into view first (the speed panel scrolls inside the plots area), so
 * later points of the same graph are where they were.
 */
export async function centreOnPage(locator: Locator): Promise<Point> {
  await locator.evaluate((node) =>
    (node.closest("svg.speed-editor") ?? node).scrollIntoView({ block: "nearest", inline: "nearest" }),
  );
  const box = await locator.boundingBox();
  if (!box) throw new Error("element not visible");
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/** Page coordinates of the speed editor's graph point (t, s) in [0, 1]². */
export async function speedGraphToPage(page: Page, t: number, s: number): Promise<Point> {
  // The editor's plot area: its frame rectangle.
  const frame = page.getByTestId("speed-editor").locator("rect.plot-frame");
  await page
    .getByTestId("speed-editor")
    .evaluate((node) => node.scrollIntoView({ block: "nearest", inline: "nearest" }));
  const box = await frame.boundingBox();
  if (!box) throw new Error("speed editor not visible");
  return [box.x + t * box.width, box.y + (1 - s) * box.height];
}

/** Drags with real mouse events from one page point to another. */
export async function dragOnPage(page: Page, from: Point, to: Point, steps = 6): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps });
  await page.mouse.up();
}

/** The 3D canvas as a data URL and its count of pixels unlike the (white) background. */
export async function canvasPixels(page: Page): Promise<{ ink: number; url: string }> {
  const { rgba, url } = await readCanvas(page.getByTestId("path-canvas-3d"));
  return { ink: countPixels(rgba, unlikeWhite), url };
}
