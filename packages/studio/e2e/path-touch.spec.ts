import type { Page } from "@playwright/test";
import { circleCentre, distance, expect, type Point, test, toPage } from "./fixtures.js";
import { screenControlPoints, touchGesture } from "./touchGestures.js";

// Touch in the Path lab's 2D view, on a phone-sized touch screen: a tap adds a point where it
// lands, a finger drags a point, two fingers pinch to zoom about their midpoint and pan (a view
// change, not an edit), and the selected point's Delete button on the view works.
test.use({ hasTouch: true, viewport: { width: 390, height: 844 } });

/** The control points' centres on the screen (client CSS px). */
const screenPoints = (page: Page) => screenControlPoints(page.getByTestId("path-view"));

test("a tap adds a control point where the finger lands", async ({ studio: page }) => {
  const [x, y] = await toPage(page, [700, 520]);
  await page.touchscreen.tap(x, y);
  await expect(page.locator("circle.control-point")).toHaveCount(9);
  const added = await circleCentre(page.locator('circle.control-point[data-index="8"]'));
  expect(distance(added, [700, 520])).toBeLessThan(1);
});

test("a finger drags a control point; the other points stay", async ({ studio: page }) => {
  const cdp = await page.context().newCDPSession(page);
  const before = await screenPoints(page);
  const from = before[3]!;
  const to: Point = [from[0] + 40, from[1] - 30];
  await touchGesture(cdp, [from], [to]);
  await expect.poll(async () => distance((await screenPoints(page))[3]!, to)).toBeLessThan(1);
  const after = await screenPoints(page);
  expect(after[2]).toEqual(before[2]);
  await expect(page.locator("circle.control-point")).toHaveCount(8);
});

test("a pinch spreading the fingers ×2 doubles the view's scale about their midpoint, without an edit", async ({
  studio: page,
}) => {
  const cdp = await page.context().newCDPSession(page);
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
  const after = await screenPoints(page);
  before.forEach((p, i) => {
    const expected: Point = [mid[0] + 2 * (p[0] - mid[0]), mid[1] + 2 * (p[1] - mid[1])];
    expect(distance(after[i]!, expected)).toBeLessThan(0.05);
  });
  const spanBefore = distance(before[0]!, before[7]!);
  expect(distance(after[0]!, after[7]!) / spanBefore).toBeCloseTo(2, 3);
  // A view change: no control point added, nothing to undo.
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.getByTestId("undo")).toBeDisabled();
});

test("a two-finger move pans the view by the move, at the same scale", async ({ studio: page }) => {
  const cdp = await page.context().newCDPSession(page);
  const before = await screenPoints(page);
  const box = (await page.getByTestId("path-view").boundingBox())!;
  const a: Point = [box.x + box.width * 0.35, box.y + box.height * 0.4];
  const b: Point = [box.x + box.width * 0.6, box.y + box.height * 0.55];
  const move: Point = [37, -21];
  await touchGesture(
    cdp,
    [a, b],
    [
      [a[0] + move[0], a[1] + move[1]],
      [b[0] + move[0], b[1] + move[1]],
    ],
  );
  await expect.poll(async () => distance((await screenPoints(page))[0]!, before[0]!)).toBeGreaterThan(1);
  const after = await screenPoints(page);
  before.forEach((p, i) => {
    expect(distance(after[i]!, [p[0] + move[0], p[1] + move[1]])).toBeLessThan(0.05);
  });
  await expect(page.getByTestId("undo")).toBeDisabled();
});

test("the selected point's Delete button is on the view at 390×844 and deletes it", async ({
  studio: page,
}) => {
  const button = page.getByTestId("view-delete-point");
  await expect(button).toBeHidden();
  const p5 = (await screenPoints(page))[5]!;
  await page.touchscreen.tap(p5[0], p5[1]); // a tap on a point selects it
  await expect(button).toBeVisible();
  await expect(button).toHaveText("Delete P5");
  // Inside the screen without scrolling, and nothing covers it.
  const box = (await button.boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(0);
  expect(box.y).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width).toBeLessThanOrEqual(390);
  expect(box.y + box.height).toBeLessThanOrEqual(844);
  expect(box.height).toBeGreaterThanOrEqual(24);
  // On the drawing, in its top-right corner.
  const view = (await page.getByTestId("path-view").boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(view.x);
  expect(box.y).toBeGreaterThanOrEqual(view.y);
  expect(box.x + box.width).toBeLessThanOrEqual(view.x + view.width);
  expect(box.y + box.height).toBeLessThanOrEqual(view.y + view.height / 4);
  expect(box.x).toBeGreaterThan(view.x + view.width / 2);
  const onTop = await button.evaluate((node) => {
    const r = node.getBoundingClientRect();
    return document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2) === node;
  });
  expect(onTop).toBe(true);
  const p6 = (await screenPoints(page))[6]!;
  await button.tap();
  await expect(page.locator("circle.control-point")).toHaveCount(7);
  await expect(button).toBeHidden();
  // P6 is now P5, where it was: the tap on the button added nothing.
  expect(distance((await screenPoints(page))[5]!, p6)).toBeLessThan(0.01);
});
