import { readFile } from "node:fs/promises";
import type { Page } from "@playwright/test";
import { circleCentre, dragInDrawing, expect, openSceneFile, savedScene, test, toPage } from "./fixtures.js";

// The 2D view's optional grid and axes with snapping (Display: "Grid and axes", "Grid step"): a
// view preference kept in localStorage, never in the scene file or the exported picture.

/** The grid's light grey (#e6e9ee, ±10 a channel) pixels in a screenshot of the path view. */
async function gridGreyPixels(page: Page): Promise<number> {
  const png = await page.getByTestId("path-view").screenshot();
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement("canvas");
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext("2d")!;
    context.drawImage(image, 0, 0);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    let count = 0;
    for (let i = 0; i < data.length; i += 4) {
      const near = (value: number, target: number) => Math.abs(value - target) <= 10;
      if (near(data[i]!, 0xe6) && near(data[i + 1]!, 0xe9) && near(data[i + 2]!, 0xee)) count++;
    }
    return count;
  }, png.toString("base64"));
}

test("Grid on draws a light grid with labelled axes under the curve", async ({ studio: page }) => {
  await expect(page.getByTestId("view-grid")).toBeHidden();
  const greyBefore = await gridGreyPixels(page);
  await page.getByTestId("show-grid").check();
  await expect(page.getByTestId("view-grid")).toBeVisible();
  expect(await page.locator("line.grid-line").count()).toBeGreaterThan(4);
  const xs = await page
    .locator("line.grid-line[data-x], line.grid-axis[data-x]")
    .evaluateAll((lines) => lines.map((line) => Number(line.getAttribute("data-x"))));
  expect(xs.length).toBeGreaterThan(5);
  for (const x of xs) expect(Math.abs(x % 20)).toBe(0); // the default step, 20
  // The reference scene (x from 110) shows the x axis (y = 0) only: x = 0 is left of the view.
  await expect(page.getByTestId("grid-axis-x")).toHaveText("x");
  await expect(page.getByTestId("grid-axis-y")).toHaveCount(0);
  await expect(page.locator("line.grid-axis")).toHaveCount(1);
  // Seen on screen: many more pixels of the grid's grey.
  const greyAfter = await gridGreyPixels(page);
  expect(greyAfter).toBeGreaterThan(greyBefore + 2000);
  // Under core's drawing: the grid comes before the curve in the SVG.
  const gridFirst = await page.getByTestId("path-view").evaluate((svg) => {
    const grid = svg.querySelector(".view-grid")!;
    const curve = svg.querySelector("polyline.curve")!;
    return Boolean(grid.compareDocumentPosition(curve) & Node.DOCUMENT_POSITION_FOLLOWING);
  });
  expect(gridFirst).toBe(true);
  // A scene around the origin: both axes through it, named, and the origin labelled 0.
  await openSceneFile(page, "around-origin.json", {
    version: 1,
    kind: "path",
    path: {
      points: [
        [-100, -50],
        [0, 80],
        [120, -20],
        [60, -90],
      ],
    },
  });
  await expect(page.locator("circle.control-point")).toHaveCount(4);
  await expect(page.getByTestId("grid-axis-x")).toHaveText("x");
  await expect(page.getByTestId("grid-axis-y")).toHaveText("y");
  await expect(page.locator("line.grid-axis")).toHaveCount(2);
  const axes = await page
    .locator("line.grid-axis")
    .evaluateAll((lines) => lines.map((l) => [l.getAttribute("data-x"), l.getAttribute("data-y")]));
  expect(axes).toEqual([
    ["0", null],
    [null, "0"],
  ]);
  // A larger step draws fewer lines, each at a multiple of it (polled: the grid is redrawn on the
  // next frame after the step changes; the count at step 20 is this scene's, not the first one's).
  const verticals = () =>
    page
      .locator("line.grid-line[data-x], line.grid-axis[data-x]")
      .evaluateAll((lines) => lines.map((line) => Number(line.getAttribute("data-x"))));
  const atStep20 = (await verticals()).length;
  await page.getByTestId("grid-step").fill("50");
  await expect.poll(async () => (await verticals()).every((x) => Math.abs(x % 50) === 0)).toBe(true);
  const coarse = await verticals();
  expect(coarse.length).toBeGreaterThan(1);
  expect(coarse.length).toBeLessThan(atStep20);
});

test("with the grid on a dragged point lands exactly on a grid multiple, and a click adds on one", async ({
  studio: page,
}) => {
  await page.getByTestId("show-grid").check();
  await page.getByTestId("grid-step").fill("25");
  const circle = page.locator('circle.control-point[data-index="3"]');
  const before = await circleCentre(circle);
  await dragInDrawing(page, before, [before[0] + 47.3, before[1] - 31.7]);
  await expect.poll(async () => circleCentre(circle)).not.toEqual(before);
  const [x, y] = await toPage(page, [611.7, 433.2]);
  await page.mouse.click(x, y);
  await expect(page.locator("circle.control-point")).toHaveCount(9);

  const scene = await savedScene<{ path: { points: number[][] } }>(page);
  const moved = scene.path.points[3]!;
  const added = scene.path.points[8]!;
  for (const c of [...moved, ...added]) expect(Number.isInteger(c / 25)).toBe(true);
  // The dragged point's circle sits on a vertical and a horizontal grid line.
  const centre = await circleCentre(circle);
  const onLines = await page.getByTestId("path-view").evaluate((svg, [cx, cy]) => {
    const lines = [...svg.querySelectorAll(".view-grid line")];
    const vertical = lines.some((l) => Math.abs(Number(l.getAttribute("x1")) - cx!) < 1e-3);
    const horizontal = lines.some((l) => Math.abs(Number(l.getAttribute("y1")) - cy!) < 1e-3);
    return vertical && horizontal;
  }, centre);
  expect(onLines).toBe(true);
  // An arrow key moves the selected point (the added one) one grid step.
  await page.getByTestId("path-view").focus();
  await page.keyboard.press("ArrowRight");
  const nudged = await savedScene<{ path: { points: number[][] } }>(page);
  expect(nudged.path.points[8]).toEqual([added[0]! + 25, added[1]]);
});

test("the grid is a view preference: remembered on reload, absent from the scene file and the SVG export", async ({
  studio: page,
}) => {
  await page.getByTestId("show-grid").check();
  await page.getByTestId("grid-step").fill("40");
  await expect(page.getByTestId("view-grid")).toBeVisible();
  expect(await page.locator("line.grid-line").count()).toBeGreaterThan(4);
  const saved = JSON.stringify(await savedScene(page));
  expect(saved).not.toMatch(/grid/i);
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-svg").click(),
  ]);
  const svg = await readFile((await download.path())!, "utf8");
  expect(svg).not.toMatch(/grid/);
  expect(svg).toContain("<polyline"); // the picture itself is there

  await page.reload();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.getByTestId("show-grid")).toBeChecked();
  await expect(page.getByTestId("grid-step")).toHaveValue("40");
  await expect(page.getByTestId("view-grid")).toBeVisible();
  expect(await page.locator("line.grid-line").count()).toBeGreaterThan(4);
  await page.getByTestId("show-grid").uncheck();
  await expect(page.getByTestId("view-grid")).toBeHidden();
});
