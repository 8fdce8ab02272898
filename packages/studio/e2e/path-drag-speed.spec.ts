import { buildPathCurve, parseSceneOfKind } from "@animlab/core";
import type { Page } from "@playwright/test";
import { pressOnPoint, reportDragTiming, timedMoves } from "./dragTiming.js";
import { circleCentre, distance, expect, openSceneFile, type Point, test } from "./fixtures.js";

// The cost of one pointer move while a control point of a 1,000-point path is dragged in the
// Path lab (issue 12's goal: a median within a frame, 16 ms, in headless Chromium with software
// rendering). Each move is timed by dragTiming.ts: "work" (the pointermove's handlers and the
// frame they caused, from its first animation-frame callback until its style, layout and paint
// are done) and "to paint" (from the dispatch, with the wait for the frame). The figures are
// printed and attached, never asserted (this machine's two cores are shared;
// docs/performance.md, "Studio: editing cost").

const POINTS = 1000;
const MOVES = 40;

/**
 * A 1,000-point open path that fills the view: 25 rows of 40 points, 20 units apart, run back
 * and forth (a serpentine) with a small wave, grain 10 (9,991 grain points).
 */
function serpentinePathScene() {
  const columns = 40;
  const points = Array.from({ length: POINTS }, (_, i) => {
    const row = Math.floor(i / columns);
    const step = i % columns;
    const column = row % 2 === 0 ? step : columns - 1 - step;
    return [column * 20, row * 24 + Math.round(6 * Math.sin(column) * 1000) / 1000];
  });
  return {
    version: 1,
    kind: "path",
    title: "1000-point serpentine",
    path: { points, grain: 10, curve: { type: "cardinal", tension: 0.5 } },
  };
}

/** Whether the dense canvas has a dark pixel (curve or grain point, not background) within 1 px of each drawing position. */
async function darkPixels(page: Page, at: Point[]): Promise<boolean[]> {
  return page.getByTestId("path-view-dense").evaluate((element, positions) => {
    const canvas = element as HTMLCanvasElement;
    const svg = canvas.nextElementSibling as SVGSVGElement;
    const scale = canvas.width / svg.viewBox.baseVal.width;
    const context = canvas.getContext("2d", { willReadFrequently: true })!;
    return positions.map(([x, y]) => {
      const r = Math.max(1, Math.round(scale));
      const data = context.getImageData(
        Math.round(x * scale) - r,
        Math.round(y * scale) - r,
        2 * r + 1,
        2 * r + 1,
      ).data;
      for (let i = 0; i < data.length; i += 4)
        if (data[i]! + data[i + 1]! + data[i + 2]! < 3 * 160) return true;
      return false;
    });
  }, at);
}

test("dragging one point of a 1,000-point path: time per pointer move", async ({ studio: page }, info) => {
  test.setTimeout(180_000);
  await openSceneFile(page, "serpentine-1000.json", serpentinePathScene());
  await expect(page.locator("circle.control-point")).toHaveCount(POINTS);
  await expect(page.getByTestId("grain-note")).toContainText(`= ${(POINTS - 1) * 10 + 1} grain points`);
  // The curve and its 9,991 grain points are painted on the canvas under the SVG.
  await expect(page.getByTestId("path-view-dense")).toBeVisible();
  await expect(page.locator("circle.sample")).toHaveCount(0);

  const index = 500;
  const view = page.getByTestId("path-view");
  const circle = page.locator(`circle.control-point[data-index="${index}"]`);
  const start = await pressOnPoint(page, view, circle);

  // The pointer walks 30 drawing units right and 45 up, in MOVES steps.
  const targets: [number, number][] = [];
  for (let k = 1; k <= MOVES; k++) targets.push([start[0] + (30 * k) / MOVES, start[1] - (45 * k) / MOVES]);
  const times = await timedMoves(page, view, targets);
  await page.mouse.up();

  // The point went where the pointer went (the press was on its centre).
  const end = targets.at(-1)!;
  const moved = await circleCentre(circle);
  expect(distance(moved, end)).toBeLessThan(0.5);
  // and the curve passes through it: core's curve of the moved scene, mapped to the drawing
  // by the view transform the control points show (x = ox + s·X, y = oy − s·Y), is painted on
  // the canvas around the point (segments 499 and 500), and P500's old place is empty now.
  const scene = parseSceneOfKind(serpentinePathScene(), "path");
  const first = await circleCentre(page.locator('circle.control-point[data-index="0"]'));
  const last = await circleCentre(page.locator(`circle.control-point[data-index="${POINTS - 1}"]`));
  const [X0, Y0] = scene.path.points[0]!;
  const [X1] = scene.path.points[POINTS - 1]!;
  const s = (last[0] - first[0]) / (X1! - X0!);
  const toDrawing = (x: number, y: number): Point => [first[0] + s * (x - X0!), first[1] - s * (y - Y0!)];
  const points = scene.path.points.map((p, i) =>
    i === index ? [X0! + (moved[0] - first[0]) / s, Y0! - (moved[1] - first[1]) / s] : p,
  );
  const curve = buildPathCurve({ ...scene.path, points });
  const onCurve: Point[] = [];
  const p = new Float64Array(2);
  for (const segment of [index - 1, index]) {
    for (const u of [0.25, 0.5, 0.75]) {
      curve.pointAt(segment, u, p);
      onCurve.push(toDrawing(p[0]!, p[1]!));
    }
  }
  const painted = await darkPixels(page, [...onCurve, start]);
  expect(painted.slice(0, onCurve.length)).toEqual(onCurve.map(() => true));
  expect(painted.at(-1), "nothing is painted where P500 was").toBe(false);
  // The neighbours did not move.
  const neighbour = await circleCentre(page.locator(`circle.control-point[data-index="${index + 1}"]`));
  expect(distance(neighbour, start)).toBeGreaterThan(1);
  // One drag, one undo step: undo puts the point back.
  await page.getByTestId("undo").click();
  await expect.poll(async () => distance(await circleCentre(circle), start)).toBeLessThan(0.01);

  await reportDragTiming(info, "path-drag-speed", `path drag, ${POINTS} points`, times, { points: POINTS });
});
