import type { Locator, Page } from "@playwright/test";
import { distance, expect, type Point, test } from "./fixtures.js";
import { screenControlPoints, touchGesture } from "./touchGestures.js";

// The Morph lab's view on a phone-sized touch screen (issue 12, point 2): two fingers pinch to
// zoom about their midpoint and pan — the view transform changes (core's pinchView, as in the
// Path and Motion labs), the scene does not — and one finger still drags a keyframe's point.
test.use({ hasTouch: true, viewport: { width: 390, height: 844 } });

/** The edited keyframe's handles' centres on the screen (client CSS px). */
const screenHandles = (view: Locator) => screenControlPoints(view);

async function openMorphLab(page: Page): Promise<Locator> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  const view = page.getByTestId("morph-view");
  await expect(view.locator("circle.control-point").first()).toBeVisible();
  await view.scrollIntoViewIfNeeded();
  return view;
}

test("Morph lab: two fingers pinch to zoom about their midpoint and pan the view, without editing the scene", async ({
  studio: page,
}) => {
  const view = await openMorphLab(page);
  const cdp = await page.context().newCDPSession(page);
  const count = await view.locator("circle.control-point").count();
  const before = await screenHandles(view);
  const box = (await view.boundingBox())!;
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
  // The view's scale doubled (the fingers' distances' ratio) about the fingers' midpoint: every
  // handle moved away from it twice as far, so the distances between handles doubled.
  await expect.poll(async () => distance((await screenHandles(view))[0]!, before[0]!)).toBeGreaterThan(1);
  const zoomed = await screenHandles(view);
  before.forEach((p, i) => {
    const expected: Point = [mid[0] + 2 * (p[0] - mid[0]), mid[1] + 2 * (p[1] - mid[1])];
    expect(distance(zoomed[i]!, expected)).toBeLessThan(0.05);
  });
  // (touch positions are whole or float32 pixels: the ratio is 2 to about 1e-4)
  expect(distance(zoomed[0]!, zoomed[1]!) / distance(before[0]!, before[1]!)).toBeCloseTo(2, 3);

  // Two fingers moved together pan by the move, at the new scale.
  const move: Point = [-23, 14];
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
  await expect.poll(async () => distance((await screenHandles(view))[0]!, zoomed[0]!)).toBeGreaterThan(1);
  const panned = await screenHandles(view);
  zoomed.forEach((p, i) => {
    expect(distance(panned[i]!, [p[0] + move[0], p[1] + move[1]])).toBeLessThan(0.05);
  });

  // A view change, not an edit: the same points, nothing to undo.
  await expect(view.locator("circle.control-point")).toHaveCount(count);
  await expect(page.getByTestId("undo")).toBeDisabled();
});

test("Morph lab: after a pinch, one finger still drags a keyframe's point (one undo step)", async ({
  studio: page,
}) => {
  const view = await openMorphLab(page);
  const cdp = await page.context().newCDPSession(page);
  const box = (await view.boundingBox())!;
  const mid: Point = [box.x + box.width / 2, box.y + box.height / 2];
  const half = box.width / 10;
  // Zoom in a little first (1.5 times), so the drag runs in a pinched view.
  await touchGesture(
    cdp,
    [
      [mid[0] - half, mid[1]],
      [mid[0] + half, mid[1]],
    ],
    [
      [mid[0] - 1.5 * half, mid[1]],
      [mid[0] + 1.5 * half, mid[1]],
    ],
  );
  await expect(page.getByTestId("undo")).toBeDisabled();
  // The handle nearest the view's centre, dragged 30 px right and 20 px down by one finger.
  const handles = await screenHandles(view);
  const inside = handles
    .map((p, index) => ({ p, index }))
    .filter(
      ({ p }) =>
        p[0] > box.x + 30 &&
        p[0] < box.x + box.width - 60 &&
        p[1] > box.y + 30 &&
        p[1] < box.y + box.height - 40,
    );
  inside.sort((u, v) => distance(u.p, mid) - distance(v.p, mid));
  const { p: start, index } = inside[0]!;
  const end: Point = [start[0] + 30, start[1] + 20];
  await touchGesture(cdp, [start], [end], 6);
  await expect.poll(async () => distance((await screenHandles(view))[index]!, end)).toBeLessThan(1);
  // The other handles stayed where the pinch left them.
  const after = await screenHandles(view);
  after.forEach((p, i) => {
    if (i !== index) expect(distance(p, handles[i]!)).toBeLessThan(0.05);
  });
  await expect(page.getByTestId("undo")).toBeEnabled();
  await page.getByTestId("undo").click();
  await expect.poll(async () => distance((await screenHandles(view))[index]!, start)).toBeLessThan(1);
});
