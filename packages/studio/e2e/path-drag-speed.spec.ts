import { buildPathCurve, parseSceneOfKind } from "@animlab/core";
import type { Page } from "@playwright/test";
import {
  type DragFigures,
  pressOnPoint,
  printDragTable,
  reportDragTiming,
  timedMoves,
} from "./dragTiming.js";
import { circleCentre, curvePoints, distance, expect, openSceneFile, type Point, test } from "./fixtures.js";

// The cost of one pointer move while a control point of a path of 8, 100, 300 and 1,000 points
// is dragged in the Path lab, one test per size and one table of them all at the end (issue 12's goal: a median within a frame, 16 ms, in headless Chromium with software
// rendering). Each move is timed by dragTiming.ts: "work" (the pointermove's handlers and the
// frame they caused, from its first animation-frame callback until its style, layout and paint
// are done) and "to paint" (from the dispatch, with the wait for the frame). The figures are
// printed and attached, never asserted (this machine's two cores are shared;
// docs/performance.md, "Studio: editing cost").

const SIZES = [8, 100, 300, 1000];
const MOVES = 60;

/**
 * An open path of `count` points: rows of 40 points, 20 units apart, run back and forth (a
 * serpentine) with a small wave, grain 10 (10·(count − 1) + 1 grain points; at 1,000 points 25
 * rows that fill the view, 9,991 grain points).
 */
function serpentinePathScene(count: number) {
  const columns = 40;
  const points = Array.from({ length: count }, (_, i) => {
    const row = Math.floor(i / columns);
    const step = i % columns;
    const column = row % 2 === 0 ? step : columns - 1 - step;
    return [column * 20, row * 24 + Math.round(6 * Math.sin(column) * 1000) / 1000];
  });
  return {
    version: 1,
    kind: "path",
    title: `${count}-point serpentine`,
    path: { points, grain: 10, curve: { type: "cardinal", tension: 0.5 } },
  };
}

/**
 * Whether the curve is drawn within 1 px of each drawing position: a dark pixel (curve or grain
 * point, not background) on the dense canvas when the drawing has one (over 2,000 shapes), else
 * a chord of the SVG curve polyline.
 */
async function drawnNear(page: Page, at: Point[]): Promise<boolean[]> {
  if ((await page.getByTestId("path-view-dense").count()) === 0) {
    const vertices = await curvePoints(page);
    return at.map((p) => vertices.some((v, i) => i > 0 && distanceToChord(p, vertices[i - 1]!, v) <= 1));
  }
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

/** Distance from p to the chord from a to b. */
function distanceToChord(p: Point, a: Point, b: Point): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const length2 = dx * dx + dy * dy;
  const t = length2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2)) : 0;
  return distance(p, [a[0] + t * dx, a[1] + t * dy]);
}

const table: { label: string; figures: DragFigures }[] = [];
test.afterAll(() => printDragTable("Path lab, drag of the middle point", table));

for (const POINTS of SIZES) {
  test(`dragging one point of a ${POINTS}-point path: time per pointer move`, async ({
    studio: page,
  }, info) => {
    test.setTimeout(180_000);
    const file = serpentinePathScene(POINTS);
    await openSceneFile(page, `serpentine-${POINTS}.json`, file);
    await expect(page.locator("circle.control-point")).toHaveCount(POINTS);
    await expect(page.getByTestId("grain-note")).toContainText(`= ${(POINTS - 1) * 10 + 1} grain points`);
    if (POINTS === 1000) {
      // The curve and its 9,991 grain points are painted on the canvas under the SVG.
      await expect(page.getByTestId("path-view-dense")).toBeVisible();
      await expect(page.locator("circle.sample")).toHaveCount(0);
    }

    const index = POINTS / 2;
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
    // by the view transform the control points show (x = ox + s·X, y = oy − s·Y), is drawn
    // around the point (segments index − 1 and index), and the point's old place is empty now.
    const scene = parseSceneOfKind(file, "path");
    const first = await circleCentre(page.locator('circle.control-point[data-index="0"]'));
    const second = await circleCentre(page.locator('circle.control-point[data-index="1"]'));
    const [X0, Y0] = scene.path.points[0]!;
    const [X1] = scene.path.points[1]!;
    const s = (second[0] - first[0]) / (X1! - X0!);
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
    const drawn = await drawnNear(page, [...onCurve, start]);
    expect(drawn.slice(0, onCurve.length)).toEqual(onCurve.map(() => true));
    expect(drawn.at(-1), `nothing is drawn where P${index} was`).toBe(false);
    // The neighbours did not move.
    const neighbour = await circleCentre(page.locator(`circle.control-point[data-index="${index + 1}"]`));
    expect(distance(neighbour, start)).toBeGreaterThan(1);
    // One drag, one undo step: undo puts the point back.
    await page.getByTestId("undo").click();
    await expect.poll(async () => distance(await circleCentre(circle), start)).toBeLessThan(0.01);

    const figures = await reportDragTiming(
      info,
      `path-drag-speed-${POINTS}`,
      `path drag, ${POINTS} points`,
      times,
      {
        points: POINTS,
      },
    );
    table.push({ label: `${POINTS} points`, figures });
  });
}
