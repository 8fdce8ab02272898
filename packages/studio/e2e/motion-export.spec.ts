import { readFile } from "node:fs/promises";
import { decodeGif, distinctFrames } from "../../../scripts/test/media.js";
import { expect, exportAnimation, openAnimationDialog, setAnimationSettings, test } from "./fixtures.js";
import { openMotionLab, scrubTo } from "./motionHelpers.js";

test("Export animation… in the Motion lab offers the motion at the scene's timing and exports it as a GIF", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await openAnimationDialog(page, "motion");
  // The scene's own duration, fps and display size are the defaults.
  await expect(page.getByTestId("animation-duration")).toHaveValue("6");
  await expect(page.getByTestId("animation-fps")).toHaveValue("30");
  await expect(page.getByTestId("animation-width")).toHaveValue("800");
  await expect(page.getByTestId("animation-height")).toHaveValue("600");
  await expect(page.getByTestId("animation-summary")).toContainText("181 frames · 800 × 600 px");

  // A small, fast version: the whole motion in 1 s at 8 fps.
  await setAnimationSettings(page, { format: "gif", fps: 8, duration: 1, width: 240, height: 180 });
  await expect(page.getByTestId("animation-summary")).toContainText("9 frames · 240 × 180 px");
  const { name, bytes } = await exportAnimation(page);
  expect(name).toMatch(/^a-car-on-a-winding-road.*\.gif$/);
  const gif = decodeGif(bytes);
  expect([gif.width, gif.height]).toEqual([240, 180]);
  expect(gif.frames.length).toBe(9);
  // The car moves every frame (the path and markers stay): every frame differs.
  expect(distinctFrames(gif.frames)).toBe(9);
});

test("Export SVG in the Motion lab is the picture on screen: the car where it is now, both kinds of markers", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await scrubTo(page, 2.5);
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-svg").click(),
  ]);
  expect(download.suggestedFilename()).toMatch(/^a-car-on-a-winding-road.*\.svg$/);
  const svg = await readFile((await download.path())!, "utf8");
  const exported = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    return {
      arc: doc.querySelectorAll("circle.arc-length-marker").length,
      uniform: doc.querySelectorAll("circle.uniform-marker").length,
      car: doc.querySelector("polygon.object")?.getAttribute("points") ?? null,
    };
  }, svg);
  expect(exported.arc).toBe(25);
  expect(exported.uniform).toBe(25);
  expect(exported.car).toBe(await page.locator("polygon.object").first().getAttribute("points"));
});
