import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";
import { openMotionLab } from "./motionHelpers.js";

async function clockTime(page: Page): Promise<number> {
  return Number(await page.getByTestId("time-display").getAttribute("data-value"));
}

/** The frame shown ("frame 3 of 180"). */
async function frameShown(page: Page): Promise<number> {
  const text = (await page.getByTestId("frame-display").textContent()) ?? "";
  return Number(/frame (\d+)/.exec(text)?.[1]);
}

test("the studio's keys drive the Motion lab's clock: Space plays and pauses, ←/→ one frame, Home/End", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const fps = 30; // the car road's
  // Nothing focused: the keys go to the open lab's playback (the studio's shortcuts).
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await expect.poll(() => frameShown(page)).toBe(3);
  expect(await clockTime(page)).toBeCloseTo(3 / fps, 12);
  await page.keyboard.press("ArrowLeft");
  await expect.poll(() => frameShown(page)).toBe(2);
  expect(await clockTime(page)).toBeCloseTo(2 / fps, 12);
  await page.keyboard.press("End");
  await expect.poll(() => clockTime(page)).toBe(6);
  await expect(page.getByTestId("time-display")).toHaveText("6.00 s / 6.00 s");
  await page.keyboard.press("Home");
  await expect.poll(() => clockTime(page)).toBe(0);

  // Space plays: the time runs and the button says Pause; Space again pauses and the time holds.
  await page.keyboard.press(" ");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "true");
  await expect.poll(() => clockTime(page)).toBeGreaterThan(0.1);
  await page.keyboard.press(" ");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "false");
  const held = await clockTime(page);
  // Two animation frames later it has not moved.
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  expect(await clockTime(page)).toBe(held);
  // The plots' time cursors show the same instant.
  expect(Number(await page.getByTestId("plot-v-cursor").getAttribute("data-x"))).toBe(held);

  // A step while playing pauses on a whole frame.
  await page.keyboard.press(" ");
  await expect.poll(() => clockTime(page)).toBeGreaterThan(held);
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "false");
  const stepped = await clockTime(page);
  expect(Math.abs(stepped * fps - Math.round(stepped * fps))).toBeLessThan(1e-9);
});
