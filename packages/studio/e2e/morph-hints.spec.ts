import type { Page } from "@playwright/test";
import { expect, type Point, parsePoints, test } from "./fixtures.js";

// Hand-placed correspondence hints in the Morph lab (flipped pencil, 11 points per keyframe,
// index correspondence: point i of the start matches point i of the end). A hint is placed by
// clicking a point of keyframe 1 and then one of keyframe 2; it is drawn as lettered markers,
// listed, stored in the scene, and forced by core: the correspondence line of the hinted point
// then ends at the hinted partner.

async function openMorphLab(page: Page): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
}

const view = (page: Page) => page.getByTestId("morph-view");

async function centre(page: Page, selector: string): Promise<Point> {
  const circle = view(page).locator(selector);
  return [Number(await circle.getAttribute("cx")), Number(await circle.getAttribute("cy"))];
}

/** The correspondence lines (start key to end key, in view coordinates). */
async function lines(page: Page): Promise<Point[][]> {
  return view(page)
    .locator("polyline.control-polygon")
    .evaluateAll((all) => all.map((line) => line.getAttribute("points") ?? ""))
    .then((list) => list.map(parsePoints));
}

const near = (a: Point, b: Point) => Math.hypot(a[0] - b[0], a[1] - b[1]) < 0.02;

async function placeHint(page: Page, i: number, j: number): Promise<void> {
  await view(page).locator(`circle.control-point[data-index="${i}"]`).click();
  await expect(view(page).locator(`circle.control-point[data-index="${i}"]`)).toHaveAttribute(
    "fill",
    "#ffcc00",
  );
  await view(page).locator(`circle.phantom-point[data-index="${j}"]`).click();
}

test("placing a hint redraws the correspondence to the hinted point; undo and × remove it", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await page.getByTestId("morph-show-correspondence").check();
  const before = await lines(page);
  expect(before).toHaveLength(11);
  const a0 = await centre(page, 'circle.control-point[data-index="0"]');
  expect(near(before[0]![0]!, a0)).toBe(true);

  await page.getByTestId("morph-place-hint").click();
  await expect(page.getByTestId("morph-place-hint")).toHaveAttribute("aria-pressed", "true");
  await expect(view(page)).toHaveAttribute("data-mode", "hint");
  // Both keyframes' points are targets: keyframe 1 as control points, keyframe 2 as phantom points.
  await expect(view(page).locator("circle.control-point")).toHaveCount(11);
  await expect(view(page).locator("circle.phantom-point")).toHaveCount(11);
  const b0 = await centre(page, 'circle.phantom-point[data-index="0"]');
  const b5 = await centre(page, 'circle.phantom-point[data-index="5"]');
  expect(near(before[0]![1]!, b0)).toBe(true);

  await placeHint(page, 0, 5);
  await expect(page.getByTestId("status")).toContainText(
    "Hint a (point 0 of keyframe 1 ↔ point 5 of keyframe 2) placed.",
  );
  await expect(page.getByTestId("morph-hint-0")).toContainText("a: 0 ↔ 5");
  // Lettered markers on both shapes, at the two hinted points.
  await expect(view(page).locator("text.label")).toHaveText(["a", "a"]);
  const markers = view(page).locator("circle.highlight");
  await expect(markers).toHaveCount(2);
  expect(near(await centre(page, "circle.highlight >> nth=0"), a0)).toBe(true);
  expect(near(await centre(page, "circle.highlight >> nth=1"), b5)).toBe(true);
  // Core forces it: the line of point 0 now runs to point 5 of the end shape.
  await expect.poll(async () => near((await lines(page))[0]![1]!, b5)).toBe(true);
  const hinted = await lines(page);
  expect(near(hinted[0]![0]!, a0)).toBe(true);
  // ... and no line joins point 0 to the end shape's point 0 any more.
  expect(hinted.some((line) => near(line[0]!, a0) && near(line[1]!, b0))).toBe(false);

  // One undo step removes it; redo brings it back; × removes it again.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("morph-hint-0")).toHaveCount(0);
  await expect(view(page).locator("circle.highlight")).toHaveCount(0);
  await expect.poll(async () => near((await lines(page))[0]![1]!, b0)).toBe(true);
  await page.getByTestId("redo").click();
  await expect(page.getByTestId("morph-hint-0")).toContainText("a: 0 ↔ 5");
  await page.getByTestId("morph-hint-remove-0").click();
  await expect(page.getByTestId("morph-hint-0")).toHaveCount(0);
  await expect.poll(async () => near((await lines(page))[0]![1]!, b0)).toBe(true);
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("morph-hint-0")).toContainText("a: 0 ↔ 5");
});

test("a crossing hint is refused with core's message naming it; the hints before it stay", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await page.getByTestId("morph-place-hint").click();
  await placeHint(page, 0, 0);
  await placeHint(page, 3, 6);
  await placeHint(page, 6, 3);
  await expect(page.getByTestId("morph-hints").locator("li")).toHaveCount(3);
  await placeHint(page, 9, 9);
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText("Hint d");
  await expect(status).toContainText("correspondence.hints[3]");
  await expect(status).toContainText("[9, 9] crosses them");
  await expect(page.getByTestId("morph-hints").locator("li")).toHaveCount(3);
  // Escape forgets a first click, a second Escape leaves the mode (the edit handles come back).
  await view(page).locator('circle.control-point[data-index="2"]').click();
  await expect(view(page).locator('circle.control-point[data-index="2"]')).toHaveAttribute("fill", "#ffcc00");
  await page.keyboard.press("Escape");
  await expect(view(page).locator('circle.control-point[data-index="2"]')).toHaveAttribute("fill", "#ffffff");
  await expect(view(page)).toHaveAttribute("data-mode", "hint");
  await page.keyboard.press("Escape");
  await expect(view(page)).toHaveAttribute("data-mode", "edit");
  await expect(view(page).locator("circle.phantom-point")).toHaveCount(0);
});
