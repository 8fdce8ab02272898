import { buildPathCurve, buildSceneMotion, parseSceneOfKind } from "@animlab/core";
import type { Page } from "@playwright/test";
import { controlPoints, exampleScene, expect, openSceneFile, type Point, test, toPage } from "./fixtures.js";
import { openMotionLab } from "./motionHelpers.js";

// Hovering the curve marks P(u) with a dot and explains it in a tooltip beside the pointer
// (issue 12, "explanations where the eye is"): segment i, u, P(u), |P′(u)| (and in the Motion
// lab s, the arc length to the point). The test hovers a point it computed with core, then
// checks the tooltip's box against the pointer and the view, and its numbers against core's
// values for the segment and u the tooltip reports.

const MINUS = "\u2212";
const text = (value: number, decimals: number) => {
  let rounded = Math.round(value * 10 ** decimals) / 10 ** decimals;
  if (Object.is(rounded, -0)) rounded = 0;
  return String(rounded).replace("-", MINUS);
};

/** The view transform the control points show: drawing = (ox + s·x, oy − s·y). */
async function sceneToDrawing(page: Page, points: number[][]): Promise<(x: number, y: number) => Point> {
  const drawn = await controlPoints(page);
  const [a, b] = [0, points.length - 1];
  const s = (drawn[b]![0] - drawn[a]![0]) / (points[b]![0]! - points[a]![0]!);
  return (x, y) => [drawn[a]![0] + s * (x - points[a]![0]!), drawn[a]![1] - s * (y - points[a]![1]!)];
}

interface Shown {
  box: { x: number; y: number; width: number; height: number };
  view: { x: number; y: number; width: number; height: number };
  dot: Point;
  segment: number;
  u: number;
  uText: string;
  pointText: string;
  speedText: string;
}

async function shownTooltip(page: Page): Promise<Shown> {
  const tooltip = page.getByTestId("hover-tooltip");
  await expect(tooltip).toBeVisible();
  const box = (await tooltip.boundingBox())!;
  const view = (await page.getByTestId("path-view").boundingBox())!;
  const dot = (await page.getByTestId("hover-point").boundingBox())!;
  return {
    box,
    view,
    dot: [dot.x + dot.width / 2, dot.y + dot.height / 2],
    segment: Number(await page.getByTestId("hover-tooltip-segment").textContent()),
    u: Number(await page.getByTestId("hover-tooltip-u").getAttribute("data-value")),
    uText: (await page.getByTestId("hover-tooltip-u").textContent())!,
    pointText: (await page.getByTestId("hover-tooltip-point").textContent())!,
    speedText: (await page.getByTestId("hover-tooltip-speed").textContent())!,
  };
}

/** Distance from a point to a box (0 inside). */
function distanceToBox(p: Point, box: Shown["box"]): number {
  const dx = Math.max(box.x - p[0], 0, p[0] - (box.x + box.width));
  const dy = Math.max(box.y - p[1], 0, p[1] - (box.y + box.height));
  return Math.hypot(dx, dy);
}

function expectPlaced(shown: Shown, pointer: Point): void {
  expect(distanceToBox(pointer, shown.box), "the tooltip is within 40 px of the pointer").toBeLessThanOrEqual(
    40,
  );
  expect(
    distanceToBox(shown.dot, shown.box),
    "the tooltip does not cover the point it explains",
  ).toBeGreaterThan(0);
  expect(shown.box.x).toBeGreaterThanOrEqual(shown.view.x - 0.5);
  expect(shown.box.y).toBeGreaterThanOrEqual(shown.view.y - 0.5);
  expect(shown.box.x + shown.box.width).toBeLessThanOrEqual(shown.view.x + shown.view.width + 0.5);
  expect(shown.box.y + shown.box.height).toBeLessThanOrEqual(shown.view.y + shown.view.height + 0.5);
}

test("hovering the curve shows P(u) with a dot and a tooltip beside the pointer, with core's numbers", async ({
  studio: page,
}) => {
  const scene = parseSceneOfKind(exampleScene("path-reference"), "path");
  const curve = buildPathCurve(scene.path);
  const toDrawing = await sceneToDrawing(page, scene.path.points);
  const p = new Float64Array(3);
  const d = new Float64Array(3);
  curve.pointAt(3, 0.4, p);
  const pointer = await toPage(page, toDrawing(p[0]!, p[1]!));
  await page.mouse.move(pointer[0], pointer[1]);

  const shown = await shownTooltip(page);
  expect(shown.segment).toBe(3);
  expect(Math.abs(shown.u - 0.4)).toBeLessThan(0.01);
  expectPlaced(shown, pointer);
  // The numbers are core's at the reported segment and u, to the displayed precision.
  curve.pointAt(shown.segment, shown.u, p);
  curve.derivativeAt(shown.segment, shown.u, d);
  expect(shown.uText).toBe(shown.u.toFixed(3));
  expect(shown.pointText).toBe(`(${text(p[0]!, 2)}, ${text(p[1]!, 2)})`);
  expect(shown.speedText).toBe(text(Math.hypot(d[0]!, d[1]!), 2));
  // The dot is on P(u), within a pixel.
  const dotAt = await toPage(page, toDrawing(p[0]!, p[1]!));
  expect(Math.hypot(shown.dot[0] - dotAt[0], shown.dot[1] - dotAt[1])).toBeLessThan(1);
  await expect(page.getByTestId("hover-tooltip-s")).toHaveCount(0);

  // Near the view's right edge the tooltip flips to the pointer's left and stays inside.
  const rightmost = scene.path.points.reduce((a, b) => (b[0]! > a[0]! ? b : a));
  const edge = await toPage(page, toDrawing(rightmost[0]!, rightmost[1]!));
  const view = (await page.getByTestId("path-view").boundingBox())!;
  const nearEdge: Point = [Math.min(edge[0], view.x + view.width - 4), edge[1]];
  await page.mouse.move(nearEdge[0], nearEdge[1] + 6);
  const flipped = await shownTooltip(page);
  expectPlaced(flipped, [nearEdge[0], nearEdge[1] + 6]);

  // Leaving the view hides the dot and the tooltip.
  await page.mouse.move(view.x - 20, view.y - 20);
  await expect(page.getByTestId("hover-tooltip")).toBeHidden();
  await expect(page.getByTestId("hover-point")).toBeHidden();
});

test("in the Motion lab the tooltip also shows s, the arc length from the start (core's parameterization)", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  const json = exampleScene("motion-car-road");
  await openSceneFile(page, "motion-car-road.json", json);
  const scene = parseSceneOfKind(json, "motion");
  const built = buildSceneMotion(scene);
  const toDrawing = await sceneToDrawing(page, scene.path.points);
  const p = new Float64Array(3);
  built.curve.pointAt(1, 0.5, p);
  const pointer = await toPage(page, toDrawing(p[0]!, p[1]!));
  await page.mouse.move(pointer[0], pointer[1]);
  const shown = await shownTooltip(page);
  expect(shown.segment).toBe(1);
  expectPlaced(shown, pointer);
  const s = built.arc.arcLengthAt(shown.segment, shown.u);
  await expect(page.getByTestId("hover-tooltip-s")).toHaveText(text(s, 2));
  // s is the length along the path: more than the chord from the start, less than the whole.
  expect(s).toBeGreaterThan(0);
  expect(s).toBeLessThan(built.arc.totalLength);
});
