import type { Page } from "@playwright/test";
import {
  type DragFigures,
  pressOnPoint,
  printDragTable,
  reportDragTiming,
  timedMoves,
} from "./dragTiming.js";
import { circleCentre, distance, expect, openSceneFile, type Point, parsePoints, test } from "./fixtures.js";

// The cost of one pointer move while a point of a keyframe of 8, 100, 300 and 1,000 points is
// dragged in the Morph lab, one test per size and case and one table of them all at the end
// (issue 12's goal: a median within a frame, 16 ms, in headless Chromium with software
// rendering). Two figures per move, both from the page's clock (dragTiming.ts, shared with
// path-drag-speed.spec.ts):
// - work: the pointermove's handlers (the edit: core's validation and morph rebuild) plus the
//   frame it caused, from the frame's first requestAnimationFrame callback until its callbacks,
//   style, layout and paint are done. The wait for the frame is left out.
// - to paint: from the dispatch until then (with the wait for the next frame, up to one vsync).
// The figures are printed and attached, never asserted (this machine's two cores are shared;
// docs/performance.md, "Studio: editing cost — Morph lab").

const SIZES = [8, 100, 300, 1000];
const MOVES = 60;

/** A closed outline of `count` points: a blob of radius about 150 at (cx, cy), turned by `turn`. */
function blob(count: number, cx: number, cy: number, lobes: number, turn: number): number[][] {
  return Array.from({ length: count }, (_, i) => {
    const a = (2 * Math.PI * i) / count;
    const r = 150 + 30 * Math.sin(lobes * a);
    const round = (v: number) => Math.round(v * 1000) / 1000;
    return [round(cx + r * Math.cos(a + turn)), round(cy + r * Math.sin(a + turn))];
  });
}

/** Two closed keyframes of `count` points (index correspondence), `method`, M = 8. */
function blobMorphScene(count: number, method: string) {
  return {
    version: 1,
    kind: "morph",
    title: `${count}-point blobs`,
    closed: true,
    keyframes: [
      { time: 0, shape: { points: blob(count, 200, 200, 5, 0) } },
      { time: 1, shape: { points: blob(count, 600, 260, 3, Math.PI / 3) } },
    ],
    morph: { method, inbetweens: 8, correspondence: { mode: "index" } },
  };
}

/** Distance from p to the chord from a to b. */
function distanceToChord(p: Point, a: Point, b: Point): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const length2 = dx * dx + dy * dy;
  const t = length2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2)) : 0;
  return distance(p, [a[0] + t * dx, a[1] + t * dy]);
}

/**
 * Whether the edited keyframe's outline is drawn within 1 px of each drawing position: a
 * non-background pixel on the main pane's dense canvas when the drawing has one (over 2,000
 * shapes), else a chord of keyframe 0's SVG outline.
 */
async function paintedNear(page: Page, at: Point[]): Promise<boolean[]> {
  const pane = page.getByTestId("morph-main-pane");
  if ((await pane.getByTestId("path-view-dense").count()) === 0) {
    const vertices = parsePoints(await pane.locator('[data-tag="keyframe 0"]').getAttribute("points"));
    const chords = vertices.map((v, i) => [v, vertices[(i + 1) % vertices.length]!] as const);
    return at.map((p) => chords.some(([a, b]) => distanceToChord(p, a, b) <= 1));
  }
  return page
    .getByTestId("morph-main-pane")
    .getByTestId("path-view-dense")
    .evaluate((element, positions) => {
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
          if (data[i]! + data[i + 1]! + data[i + 2]! < 3 * 235) return true;
        return false;
      });
    }, at);
}

const table: { label: string; figures: DragFigures }[] = [];
test.afterAll(() => printDragTable("Morph lab, drag of a quarter's point", table));

for (const { method, compare, POINTS } of SIZES.flatMap((POINTS) => [
  { method: "vector", compare: "none", POINTS },
  { method: "intrinsic", compare: "vector", POINTS },
])) {
  test(`dragging one point of a ${POINTS}-point keyframe (${method}${compare === "none" ? "" : `, compared with ${compare}`}): time per pointer move`, async ({
    studio: page,
  }, info) => {
    test.setTimeout(240_000);
    await page.getByTestId("lab-morph").click();
    await expect(page.getByTestId("morph-stage")).toBeVisible();
    await openSceneFile(page, `blobs-${POINTS}.json`, blobMorphScene(POINTS, method));
    const view = page.getByTestId("morph-view");
    await expect(view.locator("circle.control-point")).toHaveCount(POINTS);
    if (POINTS === 1000) {
      // The onion skin (8 in-betweens, 2 keyframes, 2,000 points: over 2,000 shapes) is painted
      // on the dense canvas under the SVG, which keeps the 1,000 handles.
      const canvas = page.getByTestId("morph-main-pane").getByTestId("path-view-dense");
      await expect(canvas).toBeVisible();
      await expect(view.locator(".curve")).toHaveCount(0);
    }
    if (compare !== "none") {
      await page.getByTestId("morph-compare").selectOption(compare);
      await expect(page.getByTestId("morph-compare-view")).toBeVisible();
    }

    // The status line's "Opened …" message gives way to the lab's hint line after a while, and
    // the view's height may change with it: clear it now, so the view holds still during the drag.
    const dismiss = page.locator(".status-dismiss");
    if (await dismiss.isVisible()) await dismiss.click();
    await expect(page.getByTestId("status-hint")).toBeVisible();

    const index = POINTS / 4;
    const circle = view.locator(`circle.control-point[data-index="${index}"]`);
    const start = await circleCentre(circle);
    const neighbour = view.locator(`circle.control-point[data-index="${index + 1}"]`);
    const neighbourStart = await circleCentre(neighbour);
    await pressOnPoint(page, view, circle);

    // The pointer walks 60 drawing units right and 90 down, in MOVES steps.
    const targets: Point[] = [];
    for (let k = 1; k <= MOVES; k++) targets.push([start[0] + (60 * k) / MOVES, start[1] + (90 * k) / MOVES]);
    const times = await timedMoves(page, view, targets);
    await page.mouse.up();
    const figures = await reportDragTiming(
      info,
      `morph-drag-speed-${method}-${POINTS}`,
      `morph drag, ${POINTS}-point keyframes, ${method}${compare === "none" ? "" : ` + compare ${compare}`}`,
      times,
      { points: POINTS, method, compare },
    );
    // The point went where the pointer went (the press was on its centre; the view rounds the
    // scene point to its display precision), its neighbour stayed.
    const end = targets.at(-1)!;
    await expect.poll(async () => distance(await circleCentre(circle), end)).toBeLessThan(0.5);
    expect(distance(await circleCentre(neighbour), neighbourStart)).toBeLessThan(1e-9);
    // The keyframe's outline passes through it: its two edges at the moved point are painted on
    // the canvas (at a quarter and three quarters of each), and the point itself.
    const before = await circleCentre(view.locator(`circle.control-point[data-index="${index - 1}"]`));
    const along = (a: Point, b: Point, t: number): Point => [
      a[0] + t * (b[0] - a[0]),
      a[1] + t * (b[1] - a[1]),
    ];
    const onOutline = [
      along(before, end, 0.25),
      along(before, end, 0.75),
      end,
      along(end, neighbourStart, 0.25),
      along(end, neighbourStart, 0.75),
    ];
    expect(await paintedNear(page, onOutline)).toEqual(onOutline.map(() => true));
    // One drag, one undo step.
    await page.getByTestId("undo").click();
    await expect.poll(async () => distance(await circleCentre(circle), start)).toBeLessThan(0.01);
    table.push({ label: `${POINTS} points, ${method}${compare === "none" ? "" : ` + ${compare}`}`, figures });
  });
}
