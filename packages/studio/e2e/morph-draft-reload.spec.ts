import type { MorphScene } from "@animlab/core";
import type { Page } from "@playwright/test";
import { expect, type Point, parsePoints, savedScene, test } from "./fixtures.js";

// A New scene in the Morph lab becomes a scene when its second outline is drawn (a morph needs
// two keyframes); until then the outlines drawn are kept beside the autosave (morph/draftMemory.ts)
// and a reload gives them back (issue 15): the first outline, drawn with the pen, survives a
// reload, the second makes the scene from both, and a cancelled draft does not come back.

const view = (page: Page) => page.getByTestId("morph-view");

async function pageAt(page: Page, [x, y]: Point): Promise<Point> {
  return view(page).evaluate(
    (svg, p) => {
      const at = new DOMPoint(p[0], p[1]).matrixTransform((svg as SVGSVGElement).getScreenCTM()!);
      return [at.x, at.y] as Point;
    },
    [x, y] as Point,
  );
}

async function penOutline(page: Page, points: readonly Point[]): Promise<void> {
  for (const p of points) {
    const [x, y] = await pageAt(page, p);
    await page.mouse.click(x, y);
  }
  await page.keyboard.press("Enter");
}

async function drawingSize(page: Page): Promise<[number, number]> {
  const box = (await view(page).getAttribute("viewBox"))!.split(/\s+/).map(Number);
  return [box[2]!, box[3]!];
}

async function points(page: Page, selector: string): Promise<Point[]> {
  const shape = view(page).locator(selector);
  await expect(shape).toHaveCount(1);
  return parsePoints(await shape.getAttribute("points"));
}

function expectClose(shown: Point[], expected: Point[], tolerance: number): void {
  expect(shown).toHaveLength(expected.length);
  shown.forEach((p, i) => {
    expect(Math.abs(p[0] - expected[i]![0]), `x of ${i}`).toBeLessThanOrEqual(tolerance);
    expect(Math.abs(p[1] - expected[i]![1]), `y of ${i}`).toBeLessThanOrEqual(tolerance);
  });
}

async function openMorphLab(page: Page): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
}

test("a New scene with one outline drawn survives a reload, and the second outline makes the scene", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await page.getByTestId("morph-new").click();
  await expect(view(page)).toHaveAttribute("data-draft", "scene");
  const [w, h] = await drawingSize(page);
  const square: Point[] = [
    [0.2 * w, 0.3 * h],
    [0.4 * w, 0.3 * h],
    [0.4 * w, 0.6 * h],
    [0.2 * w, 0.6 * h],
  ];
  await penOutline(page, square);
  const draft = 'polygon.control-polygon[data-tag="draft 0"]';
  expectClose(await points(page, draft), square, 0.5);
  await expect(page.getByTestId("morph-main-title")).toContainText("draw keyframe 2");

  await page.reload();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await expect(view(page)).toHaveAttribute("data-draft", "scene");
  await expect(view(page)).toHaveAttribute("data-tool", "pen");
  expectClose(await points(page, draft), square, 0.5);
  await expect(page.getByTestId("morph-main-title")).toContainText("draw keyframe 2");
  await expect(page.getByTestId("status")).toContainText(
    "The new scene you were drawing is back (1 outline)",
  );
  // Only the draft is drawn: the scene underneath (the example) is not.
  await expect(view(page).locator(".curve")).toHaveCount(0);

  const diamond: Point[] = [
    [0.7 * w, 0.25 * h],
    [0.8 * w, 0.45 * h],
    [0.7 * w, 0.65 * h],
    [0.6 * w, 0.45 * h],
  ];
  await penOutline(page, diamond);
  await expect(view(page)).toHaveAttribute("data-draft", "none");
  expectClose(await points(page, 'polygon.curve[data-tag="keyframe 0"]'), square, 0.5);
  expectClose(await points(page, 'polygon.curve[data-tag="keyframe 1"]'), diamond, 0.5);
  const made = await savedScene<MorphScene>(page);
  expect(made.keyframes.map((k) => k.shape.points.length)).toEqual([4, 4]);

  // The scene made is autosaved; the draft is gone.
  await page.reload();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await expect(view(page)).toHaveAttribute("data-draft", "none");
  expectClose(await points(page, 'polygon.curve[data-tag="keyframe 0"]'), square, 0.5);
  expect(await savedScene<MorphScene>(page)).toEqual(made);
});

test("a New scene cancelled with Escape does not come back after a reload", async ({ studio: page }) => {
  await openMorphLab(page);
  const before = await savedScene<MorphScene>(page);
  await page.getByTestId("morph-new").click();
  const [w, h] = await drawingSize(page);
  await penOutline(page, [
    [0.3 * w, 0.3 * h],
    [0.5 * w, 0.3 * h],
    [0.4 * w, 0.5 * h],
  ]);
  await expect(view(page).locator('polygon.control-polygon[data-tag="draft 0"]')).toHaveCount(1);
  await page.keyboard.press("Escape");
  await expect(view(page)).toHaveAttribute("data-draft", "none");
  await page.reload();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await expect(view(page)).toHaveAttribute("data-draft", "none");
  expect(await savedScene<MorphScene>(page)).toEqual(before);
});
