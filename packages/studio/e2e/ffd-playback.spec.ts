import type { Page } from "@playwright/test";
import { openFfdExample } from "./ffdHelpers.js";
import { expect, test } from "./fixtures.js";

// The FFD lab's timeline on the studio's keys (its LabPlayback over the shared PlaybackClock):
// Space plays and pauses, ←/→ step one frame of the scene's fps, Home/End jump to the ends;
// playback loops over the duration, as it always has in this lab.

/** The time the readout shows ("t = 1.25 s / 4.00 s" → 1.25). */
async function shownTime(page: Page): Promise<number> {
  const text = (await page.getByTestId("ffd-time-readout").textContent()) ?? "";
  return Number(/t = ([\d.]+) s/.exec(text)![1]);
}

test("Space plays and pauses the lattice animation; ←/→ step a frame; Home/End jump", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod"); // 4 s at 24 fps: 96 frames
  await page.locator("body").click({ position: { x: 2, y: 200 } }); // focus nothing in particular
  await page.keyboard.press("Space");
  await expect(page.getByTestId("ffd-play")).toHaveText("Pause");
  await expect(page.getByTestId("ffd-play")).toHaveAttribute("aria-pressed", "true");
  await expect.poll(() => shownTime(page)).toBeGreaterThan(0.2);
  await page.keyboard.press("Space");
  await expect(page.getByTestId("ffd-play")).toHaveText("Play");
  const paused = await shownTime(page);
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  await page.waitForTimeout(300);
  expect(await shownTime(page)).toBe(paused);
  expect(await page.getByTestId("ffd-bounds").textContent()).toBe(bounds);

  await page.keyboard.press("Home");
  await expect(page.getByTestId("ffd-frame-readout")).toHaveText("frame 0 of 96");
  await expect(page.getByTestId("ffd-time-readout")).toHaveText("t = 0.00 s / 4.00 s");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("ffd-frame-readout")).toHaveText("frame 2 of 96");
  await expect(page.getByTestId("ffd-time-readout")).toHaveText("t = 0.08 s / 4.00 s");
  await page.keyboard.press("ArrowLeft");
  await expect(page.getByTestId("ffd-frame-readout")).toHaveText("frame 1 of 96");
  // A frame step changes the picture's numbers (the twist starts at once).
  await expect.poll(async () => page.getByTestId("ffd-bounds").textContent()).not.toBe(bounds);
  await page.keyboard.press("End");
  await expect(page.getByTestId("ffd-frame-readout")).toHaveText("frame 96 of 96");
  await expect(page.getByTestId("ffd-time-readout")).toHaveText("t = 4.00 s / 4.00 s");
  // Playing from the end starts again from the beginning.
  await page.keyboard.press("Space");
  await expect(page.getByTestId("ffd-play")).toHaveText("Pause");
  await expect.poll(() => shownTime(page)).toBeLessThan(2);
  await page.keyboard.press("Space");
  await expect(page.getByTestId("ffd-play")).toHaveText("Play");
});

test("playback loops over the duration; scrubbing pauses it", async ({ studio: page }) => {
  await openFfdExample(page, "ffd-twisting-rod");
  await page.getByTestId("ffd-time").fill("3.7");
  await expect(page.getByTestId("ffd-time-readout")).toContainText("t = 3.70 s");
  await page.getByTestId("ffd-play").click();
  // Past the end it wraps to the start and plays on.
  await expect.poll(() => shownTime(page), { timeout: 10_000 }).toBeLessThan(3);
  await expect(page.getByTestId("ffd-play")).toHaveText("Pause");
  await page.getByTestId("ffd-time").fill("1");
  await expect(page.getByTestId("ffd-play")).toHaveText("Play");
  await expect(page.getByTestId("ffd-time-readout")).toContainText("t = 1.00 s");
  await page.waitForTimeout(300);
  expect(await shownTime(page)).toBe(1);
});
