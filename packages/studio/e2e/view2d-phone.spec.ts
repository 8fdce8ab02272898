import type { Page } from "@playwright/test";
import { distance, expect, type Point, test } from "./fixtures.js";
import { screenControlPoints, touchGesture } from "./touchGestures.js";

// The 2D path view on a phone-sized touch screen (issue 12, point 2 and 9): the grid's labels
// are as large on screen as on a laptop (11 CSS px, not 800/350 times smaller), and in the
// Motion lab, whose 2D view is the Path lab's, two fingers pinch to zoom and pan — a view change,
// not an edit, and the car and markers go with the drawing.
test.use({ hasTouch: true, viewport: { width: 390, height: 844 } });

/** The control points' centres on the screen (client CSS px). */
const screenPoints = (page: Page) => screenControlPoints(page.getByTestId("path-view"));

test("the grid's labels are 11 CSS px high on a phone, as on a laptop", async ({ studio: page }) => {
  await page.getByTestId("panel-tab-parameters").click();
  await page.getByTestId("show-grid").check();
  await expect(page.getByTestId("view-grid")).toBeVisible();
  const sizes = await page.locator(".view-grid text").evaluateAll((texts) =>
    texts.map((text) => {
      const svg = (text as SVGTextElement).ownerSVGElement!;
      const scale = svg.getScreenCTM()!.a; // CSS px per drawing unit
      return Number.parseFloat(getComputedStyle(text).fontSize) * scale;
    }),
  );
  expect(sizes.length).toBeGreaterThan(3);
  for (const size of sizes) expect(size).toBeCloseTo(11, 1);
  // The drawing really is scaled down here (so the labels were 800/width times smaller before).
  const scale = await page
    .getByTestId("path-view")
    .evaluate((svg) => (svg as SVGSVGElement).getScreenCTM()!.a);
  expect(scale).toBeLessThan(0.6);
  // A label's box on screen is as tall as its text.
  const box = (await page.locator(".view-grid text.grid-value").first().boundingBox())!;
  expect(box.height).toBeGreaterThanOrEqual(10);
});

test("Motion lab: two fingers pinch to zoom about their midpoint and pan, without editing the path", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-motion").click();
  await expect(page.getByTestId("motion-stage")).toBeVisible();
  await expect(page.getByTestId("path-view").locator("circle.control-point").first()).toBeVisible();
  const cdp = await page.context().newCDPSession(page);
  const count = await page.getByTestId("path-view").locator("circle.control-point").count();
  const before = await screenPoints(page);
  const box = (await page.getByTestId("path-view").boundingBox())!;
  const mid: Point = [box.x + box.width / 2, box.y + box.height / 2];
  const half = box.width / 8;
  await touchGesture(
    cdp,
    [
      [mid[0] - half, mid[1]],
      [mid[0] + half, mid[1]],
    ],
    [
      [mid[0] - 2 * half, mid[1]],
      [mid[0] + 2 * half, mid[1]],
    ],
  );
  // Every point moved away from the midpoint by the ratio of the fingers' distances: 2.
  await expect.poll(async () => distance((await screenPoints(page))[0]!, before[0]!)).toBeGreaterThan(1);
  const zoomed = await screenPoints(page);
  before.forEach((p, i) => {
    const expected: Point = [mid[0] + 2 * (p[0] - mid[0]), mid[1] + 2 * (p[1] - mid[1])];
    expect(distance(zoomed[i]!, expected)).toBeLessThan(0.05);
  });

  // Two fingers moved together pan by the move, at the new scale.
  const move: Point = [-31, 17];
  const a: Point = [box.x + box.width * 0.35, box.y + box.height * 0.45];
  const b: Point = [box.x + box.width * 0.6, box.y + box.height * 0.55];
  await touchGesture(
    cdp,
    [a, b],
    [
      [a[0] + move[0], a[1] + move[1]],
      [b[0] + move[0], b[1] + move[1]],
    ],
  );
  await expect.poll(async () => distance((await screenPoints(page))[0]!, zoomed[0]!)).toBeGreaterThan(1);
  const panned = await screenPoints(page);
  zoomed.forEach((p, i) => {
    expect(distance(panned[i]!, [p[0] + move[0], p[1] + move[1]])).toBeLessThan(0.05);
  });

  // A view change: no point added or moved in the scene, nothing to undo.
  await expect(page.getByTestId("path-view").locator("circle.control-point")).toHaveCount(count);
  await expect(page.getByTestId("undo")).toBeDisabled();
});
