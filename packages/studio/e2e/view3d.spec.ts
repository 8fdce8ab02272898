import type { Page } from "@playwright/test";
import { countPixels, readCanvas, unlikeWhite } from "./canvasPixels.js";
import { expect, test } from "./fixtures.js";

/** Pixels of the WebGL canvas (read back through toDataURL) that differ from the background. */
async function inkedPixels(page: Page): Promise<{ ink: number; red: number; width: number; height: number }> {
  const { rgba, width, height } = await readCanvas(page.getByTestId("path-canvas-3d"));
  const red = countPixels(rgba, (r, g, b) => r > 150 && g < 70 && b < 70);
  return { ink: countPixels(rgba, unlikeWhite), red, width, height };
}

/** Screen position of control point `index`, from its CSS2D label (placed at the sphere). */
async function pointOnScreen(page: Page, index: number): Promise<[number, number]> {
  return page.locator(".label-3d", { hasText: new RegExp(`^P${index}$`) }).evaluate((label) => {
    const host = label.parentElement!.getBoundingClientRect();
    const match = /translate\(([-\d.e]+)px,\s*([-\d.e]+)px\)/.exec((label as HTMLElement).style.transform);
    if (!match) throw new Error(`no position in ${(label as HTMLElement).style.transform}`);
    return [host.left + Number(match[1]), host.top + Number(match[2])] as [number, number];
  });
}

test("the 3D example renders with WebGL; a 2D example brings the SVG view back", async ({ studio: page }) => {
  await page.getByTestId("examples").selectOption("path-closed-3d");
  const canvas = page.getByTestId("path-canvas-3d");
  await expect(canvas).toBeVisible();
  await expect(page.getByTestId("path-view")).toBeHidden();
  await expect.poll(async () => (await inkedPixels(page)).ink).toBeGreaterThan(5000);
  const pixels = await inkedPixels(page);
  expect(pixels.red).toBeGreaterThan(100); // the control point spheres
  expect(pixels.width).toBeGreaterThan(300);
  await expect(page.locator(".label-3d")).toHaveCount(8);
  await expect(page.getByTestId("grain-number")).toHaveValue("12");
  await expect(page.getByTestId("closed")).toBeChecked();

  // The parameter panel drives the 3D view too.
  const before = await canvas.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
  await page.getByTestId("tau-number").fill("0");
  await expect.poll(() => canvas.evaluate((c) => (c as HTMLCanvasElement).toDataURL())).not.toBe(before);

  await page.getByTestId("examples").selectOption("path-reference");
  await expect(page.getByTestId("path-view")).toBeVisible();
  await expect(canvas).toBeHidden();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
});

test("in 3D, click a point to select it and drag it with the transform gizmo (one undo step)", async ({
  studio: page,
}) => {
  await page.getByTestId("examples").selectOption("path-closed-3d");
  await expect.poll(async () => (await inkedPixels(page)).ink).toBeGreaterThan(5000);
  const [x, y] = await pointOnScreen(page, 2);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("point-summary")).toContainText("P2 selected");
  await expect(page.getByTestId("point-z")).toHaveValue("3");
  const original = await Promise.all(["x", "y", "z"].map((a) => page.getByTestId(`point-${a}`).inputValue()));

  // The gizmo's centre handle moves the point in the screen plane.
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 40, y - 30, { steps: 8 });
  await page.mouse.up();
  await expect
    .poll(async () => Promise.all(["x", "y", "z"].map((a) => page.getByTestId(`point-${a}`).inputValue())))
    .not.toEqual(original);
  const [nx, ny] = await pointOnScreen(page, 2);
  expect(Math.hypot(nx - (x + 40), ny - (y - 30))).toBeLessThan(4);

  await page.getByTestId("undo").click();
  await expect
    .poll(async () => Promise.all(["x", "y", "z"].map((a) => page.getByTestId(`point-${a}`).inputValue())))
    .toEqual(original);
  // Undo went back to the state right after loading the example, not to a mid-drag position.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("path-view")).toBeVisible();
});

test("hovering the 3D curve reports the segment", async ({ studio: page }) => {
  await page.getByTestId("examples").selectOption("path-closed-3d");
  await expect.poll(async () => (await inkedPixels(page)).ink).toBeGreaterThan(5000);
  // Halfway between the screen positions of P0 and P1 the curve is near; sweep a little around.
  const [ax, ay] = await pointOnScreen(page, 0);
  const [bx, by] = await pointOnScreen(page, 1);
  const found = await (async () => {
    for (let t = 0.3; t <= 0.7; t += 0.05) {
      for (const dy of [0, -4, 4, -8, 8]) {
        await page.mouse.move(ax + (bx - ax) * t, ay + (by - ay) * t + dy);
        const value = await page.getByTestId("explain-segment").getAttribute("data-value");
        if (value !== null) return value;
      }
    }
    return null;
  })();
  expect(found).toBe("0");
  await expect(page.getByTestId("explain-u")).toHaveText(/^\d\.\d{3}$/);
});
