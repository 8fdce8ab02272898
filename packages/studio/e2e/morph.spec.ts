import type { Page } from "@playwright/test";
import { decodeGif, distinctFrames } from "../../../scripts/test/media.js";
import {
  exampleScene,
  expect,
  exportAnimation,
  openAnimationDialog,
  type Point,
  parsePoints,
  setAnimationSettings,
  setRange,
  test,
} from "./fixtures.js";

// The Morph lab on morph-pencil-flipped (its default example): the onion skin, linear against
// vector interpolation at mid-time, editing with undo and autosave, and the GIF export.

const PINK = "#e377c2";
const BLUE = "#1f77b4";

async function openMorphLab(page: Page): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("lab-morph")).toHaveAttribute("aria-selected", "true");
  await expect(page.getByTestId("morph-stage")).toBeVisible();
}

function shoelace(points: readonly Point[]): number {
  let sum = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i]!;
    const [x1, y1] = points[(i + 1) % points.length]!;
    sum += x0 * y1 - x1 * y0;
  }
  return Math.abs(sum) / 2;
}

async function outline(page: Page, tag: string): Promise<Point[]> {
  const shape = page.locator(`[data-testid="morph-view"] .curve[data-tag="${tag}"]`);
  await expect(shape).toHaveCount(1);
  return parsePoints(await shape.getAttribute("points"));
}

test("the Morph lab shows the flipped pencil's onion skin: pink start, M grey in-betweens, blue end", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await expect(page).toHaveTitle(/Morph lab/);
  const view = page.getByTestId("morph-view");
  // 2 keyframes + M - 1 = 8 in-betweens (M = 9 steps), closed outlines (polygons).
  await expect(view.locator("polygon.curve")).toHaveCount(10);
  await expect(view.locator('polygon.curve[data-tag="keyframe 0"]')).toHaveAttribute("stroke", PINK);
  await expect(view.locator('polygon.curve[data-tag="keyframe 1"]')).toHaveAttribute("stroke", BLUE);
  await expect(view.locator('polygon.curve[data-tag="t = 0.5"]')).toHaveCount(0); // M = 9: t = j / 9
  await expect(view.locator('polygon.curve[data-tag^="t = "]')).toHaveCount(8);
  // The edit handles: the 11 points of keyframe 1 (the first keyframe is edited).
  await expect(view.locator("circle.control-point")).toHaveCount(11);

  // M from the slider: M = 3 steps draw M - 1 = 2 in-betweens, at t = 1/3 and 2/3 (the course's
  // t = j/M; before issue 13 the slider was the in-between count and 3 drew 3).
  await setRange(page.getByTestId("morph-inbetweens-range"), [3]);
  await expect(view.locator('polygon.curve[data-tag^="t = "]')).toHaveCount(2);
});

test("linear collapses the flipped pencil at mid-time, vector keeps its area; the metrics agree", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  const pencilArea = shoelace(await outline(page, "keyframe 0"));
  expect(pencilArea).toBeGreaterThan(1000);
  await setRange(page.getByTestId("scrubber"), [0.5]);
  await expect(page.getByTestId("morph-at-time")).toBeChecked();

  // Each reading waits for the render of the method (the Explain text is drawn with the view).
  await page.getByTestId("morph-method").selectOption("linear");
  await expect(page.getByTestId("morph-why")).toContainText("Linear");
  const linearArea = shoelace(await outline(page, "t = 0.5"));
  expect(linearArea).toBeLessThan(pencilArea * 0.001);
  await expect(page.getByTestId("morph-area")).toHaveText("0.0");
  expect(Number(await page.getByTestId("morph-area").getAttribute("data-value"))).toBeLessThan(1e-6);

  await page.getByTestId("morph-method").selectOption("vector");
  await expect(page.getByTestId("morph-why")).toContainText("Vector");
  const vectorArea = shoelace(await outline(page, "t = 0.5"));
  expect(Math.abs(vectorArea - pencilArea) / pencilArea).toBeLessThan(0.01);
  await expect(page.getByTestId("morph-time")).toHaveAttribute("data-value", "0.5");
  const vectorMetric = Number(await page.getByTestId("morph-area").getAttribute("data-value"));
  const interpolated = Number(await page.getByTestId("morph-interpolated-area").getAttribute("data-value"));
  expect(interpolated).toBeGreaterThan(0);
  expect(Math.abs(vectorMetric - interpolated) / interpolated).toBeLessThan(0.01);
  // The panel's area is in scene units: the pencil's own area (from the example file).
  const sceneKeys = exampleScene("morph-pencil-flipped").keyframes as { shape: { points: Point[] } }[];
  const sceneArea = shoelace(sceneKeys[0]!.shape.points);
  expect(Math.abs(vectorMetric - sceneArea) / sceneArea).toBeLessThan(0.01);

  await page.getByTestId("morph-method").selectOption("linear");
  await expect(page.getByTestId("morph-why")).toContainText("Linear");

  // Side by side: vector next to linear, at the same time.
  await page.getByTestId("morph-compare").selectOption("vector");
  await expect(page.getByTestId("morph-compare-pane")).toBeVisible();
  const compared = parsePoints(
    await page
      .locator('[data-testid="morph-compare-view"] .curve[data-tag="t = 0.5"]')
      .getAttribute("points"),
  );
  expect(Math.abs(shoelace(compared) - pencilArea) / pencilArea).toBeLessThan(0.01);
});

test("dragging a keyframe point redraws the outline, one undo restores it, a reload restores scene and lab", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  const before = await outline(page, "keyframe 0");
  const handle = page.locator('[data-testid="morph-view"] circle.control-point[data-index="5"]');
  const box = await handle.boundingBox();
  if (!box) throw new Error("no handle");
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(x + 8 * i, y + 6 * i);
  await page.mouse.up();
  await expect.poll(async () => (await outline(page, "keyframe 0"))[5]).not.toEqual(before[5]);
  const after = await outline(page, "keyframe 0");
  expect(after[5]).not.toEqual(before[5]);
  expect(Math.hypot(after[5]![0] - before[5]![0], after[5]![1] - before[5]![1])).toBeGreaterThan(30);
  expect(after.filter((_p, i) => i !== 5)).toEqual(before.filter((_, i) => i !== 5));

  await page.getByTestId("undo").click();
  await expect.poll(() => outline(page, "keyframe 0")).toEqual(before);
  await page.getByTestId("redo").click();
  await expect.poll(() => outline(page, "keyframe 0")).toEqual(after);

  await page.reload();
  await expect(page.getByTestId("lab-morph")).toHaveAttribute("aria-selected", "true");
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await expect.poll(() => outline(page, "keyframe 0")).toEqual(after);
});

test("adding a point with index correspondence adds it to every keyframe; deleting is refused at 3", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await page.getByTestId("examples").selectOption("morph-rectangles");
  await expect(page.getByTestId("lab-morph")).toHaveAttribute("aria-selected", "true");
  const view = page.getByTestId("morph-view");
  const count = await view.locator("circle.control-point").count();
  const box = await view.boundingBox();
  if (!box) throw new Error("no view");
  await page.mouse.click(box.x + box.width * 0.05, box.y + box.height * 0.05);
  await expect(view.locator("circle.control-point")).toHaveCount(count + 1);
  expect(await outline(page, "keyframe 1")).toHaveLength(count + 1);
  await expect(page.getByTestId("status")).toContainText("every keyframe");
  // Delete down to 3, then refused.
  for (let n = count + 1; n > 3; n--) {
    await view.locator("circle.control-point").first().click();
    await page.keyboard.press("Delete");
    await expect(view.locator("circle.control-point")).toHaveCount(n - 1);
  }
  await view.locator("circle.control-point").first().click();
  await page.keyboard.press("Delete");
  await expect(page.getByTestId("status")).toContainText("needs at least 3 points");
  await expect(view.locator("circle.control-point")).toHaveCount(3);
});

test("exports the morph as a GIF through Export animation…", async ({ studio: page }) => {
  await openMorphLab(page);
  await openAnimationDialog(page, "morph");
  await setAnimationSettings(page, {
    format: "gif",
    fps: 10,
    duration: 1,
    width: 240,
    height: 160,
    loop: false,
  });
  await expect(page.getByTestId("animation-summary")).toHaveText("11 frames · 240 × 160 px · 1 s at 10 fps");
  const gif = decodeGif((await exportAnimation(page)).bytes);
  expect([gif.width, gif.height]).toEqual([240, 160]);
  expect(gif.frames.length).toBe(11);
  expect(distinctFrames(gif.frames)).toBeGreaterThan(5);
});

test("a refused edit shows core's message and keeps the scene; another keyframe can be edited", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  const view = page.getByTestId("morph-view");
  // Automatic correspondence: a point added to keyframe 2 only.
  await page.getByTestId("morph-correspondence").selectOption("auto");
  await page.getByTestId("morph-keyframe").selectOption("1");
  await expect(view).toHaveAttribute("data-keyframe", "1");
  await expect(view.locator("circle.control-point")).toHaveCount(11);
  const box = await view.boundingBox();
  if (!box) throw new Error("no view");
  await page.mouse.click(box.x + box.width * 0.1, box.y + box.height * 0.1);
  await expect(view.locator("circle.control-point")).toHaveCount(12);
  // (The drawn outlines are core's resampled ones; the handles are the keyframe's own points.)
  await page.getByTestId("morph-keyframe").selectOption("0");
  await expect(view.locator("circle.control-point")).toHaveCount(11);
  await page.getByTestId("morph-keyframe").selectOption("1");
  await expect(view.locator("circle.control-point")).toHaveCount(12);
  // Back to index correspondence: core refuses (11 against 12 points); nothing changes.
  await page.getByTestId("morph-correspondence").selectOption("index");
  await expect(page.getByTestId("status")).toContainText(
    'with correspondence "index" every keyframe needs 11',
  );
  await expect(page.getByTestId("morph-correspondence")).toHaveValue("auto");
  await expect(view.locator("circle.control-point")).toHaveCount(12);
});

test("Play runs the morph and Pause stops it; the view shows the single in-between", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await page.getByTestId("play").click();
  await expect
    .poll(async () => Number(await page.getByTestId("time-display").getAttribute("data-value")))
    .toBeGreaterThan(0.2);
  await page.getByTestId("play").click();
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "false");
  const paused = await page.getByTestId("time-display").getAttribute("data-value");
  await page.waitForTimeout(200);
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", paused ?? "");
  const view = page.getByTestId("morph-view");
  // One in-between (its time's tag) over the two faint keyframes.
  await expect(view.locator('.curve[data-tag^="t = "]')).toHaveCount(1);
  await expect(view.locator('.curve[data-tag^="keyframe "]')).toHaveCount(2);
});

test("Export SVG downloads the onion skin", async ({ studio: page }) => {
  await openMorphLab(page);
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-svg").click(),
  ]);
  const { readFile } = await import("node:fs/promises");
  const svg = await readFile(await download.path(), "utf8");
  expect(download.suggestedFilename()).toMatch(/\.svg$/);
  expect(svg).toContain('data-tag="keyframe 0"');
  expect(svg).toContain('data-tag="keyframe 1"');
  expect(svg.match(/<polygon class="curve"/g)).toHaveLength(10);
  expect(svg).not.toContain('class="control-point"');
});

test("every morph example opens in the Morph lab with its keyframes drawn", async ({ studio: page }) => {
  await openMorphLab(page);
  const ids = await page
    .locator('[data-testid="examples"] option')
    .evaluateAll((options) =>
      options.map((o) => (o as HTMLOptionElement).value).filter((v) => v.startsWith("morph-")),
    );
  expect(ids.length).toBeGreaterThanOrEqual(11);
  const view = page.getByTestId("morph-view");
  for (const id of ids) {
    await page.getByTestId("examples").selectOption(id);
    const keyframes = (exampleScene(id).keyframes as unknown[]).length;
    await expect(page.getByTestId("morph-keyframe").locator("option"), id).toHaveCount(keyframes);
    await expect(view.locator('.curve[data-tag^="keyframe "]'), id).toHaveCount(keyframes);
    await expect(page.getByTestId("status")).not.toHaveAttribute("data-kind", "error");
  }
});
