import { expect, test } from "./fixtures.js";
import { canvasPixels, openMotionLab, scrubTo } from "./motionHelpers.js";

test("the 3D flight renders with WebGL and the object moves when the time changes", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-flight-3d");
  const canvas = page.getByTestId("path-canvas-3d");
  await expect(canvas).toBeVisible();
  await expect(page.getByTestId("path-view")).toBeHidden();
  await expect.poll(async () => (await canvasPixels(page)).ink).toBeGreaterThan(5000);
  await expect(page.getByTestId("orientation-section")).toBeVisible();
  await expect(page.getByTestId("motion-bank")).toBeVisible();

  await scrubTo(page, 1);
  const first = await canvasPixels(page);
  await scrubTo(page, 3);
  await expect.poll(async () => (await canvasPixels(page)).url).not.toBe(first.url);
  // Only the object moved: the path and the markers are the same, so the pictures differ little.
  const second = await canvasPixels(page);
  expect(Math.abs(second.ink - first.ink)).toBeLessThan(first.ink * 0.2);
  await expect(page.getByTestId("motion-time")).toHaveAttribute("data-value", "3");
  // Banking: at speed in a turn the roll is not zero.
  expect(Math.abs(Number(await page.getByTestId("motion-bank").getAttribute("data-value")))).toBeGreaterThan(
    0.5,
  );

  // Hiding the markers changes the picture too.
  await page.getByTestId("show-arc-length-markers").uncheck();
  await expect.poll(async () => (await canvasPixels(page)).url).not.toBe(second.url);
});
