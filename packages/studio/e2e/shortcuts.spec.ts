import { expect, test } from "./fixtures.js";

/** The keyboard, the status line per lab, and the first visit's hint. */

const timeOf = async (page: import("@playwright/test").Page) =>
  Number(((await page.getByTestId("time-display").textContent()) ?? "").split(" ")[0]);

test("Space plays and pauses, ←/→ step one frame, Home/End jump to the ends (Motion lab)", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-motion").click();
  await expect(page.getByTestId("time-display")).toContainText("0.00 s");
  await page.locator("body").click({ position: { x: 2, y: 200 } }); // focus nothing in particular
  await page.keyboard.press("Space");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "true");
  await expect.poll(() => timeOf(page)).toBeGreaterThan(0.2);
  await page.keyboard.press("Space");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "false");
  const paused = await timeOf(page);
  await page.waitForTimeout(300);
  expect(await timeOf(page)).toBe(paused);

  await page.keyboard.press("Home");
  await expect(page.getByTestId("frame-display")).toHaveText("frame 0 of 180");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("frame-display")).toHaveText("frame 2 of 180");
  await page.keyboard.press("ArrowLeft");
  await expect(page.getByTestId("frame-display")).toHaveText("frame 1 of 180");
  await page.keyboard.press("End");
  await expect(page.getByTestId("frame-display")).toHaveText("frame 180 of 180");
  await expect(page.getByTestId("time-display")).toContainText("6.00 s");
});

test("keys that belong to a focused control stay with it (Space on a button, arrows on a slider)", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-motion").click();
  // Arrows on the scrubber move the slider by its own step, not a frame step of the shortcut.
  await page.getByTestId("scrubber").focus();
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "false");
  // Space on the Play button presses it once (not twice: the shortcut does not also toggle).
  await page.getByTestId("play").focus();
  await page.keyboard.press("Space");
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "true");
  await page.waitForTimeout(200);
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "true");
});

test("? opens the shortcuts sheet, Escape closes it", async ({ studio: page }) => {
  await page.keyboard.press("?");
  const sheet = page.getByTestId("shortcuts");
  await expect(sheet).toBeVisible();
  await expect(sheet).toContainText("Space");
  await expect(sheet).toContainText("play or pause");
  await page.keyboard.press("Escape");
  await expect(sheet).toBeHidden();
  await page.getByTestId("shortcuts-button").click();
  await expect(sheet).toBeVisible();
  await page.getByTestId("shortcuts-close").click();
  await expect(sheet).toBeHidden();
});

test("each lab has its own hint line, and a message is cleared by a switch of lab", async ({
  studio: page,
}) => {
  const hint = page.getByTestId("status-hint");
  const hints: string[] = [];
  for (const lab of ["path", "motion", "morph", "ffd"]) {
    await page.getByTestId(`lab-${lab}`).click();
    // A lab's first opening fetches and builds it: its hint shows once the studio is in it.
    await expect(page.locator(".studio")).toHaveAttribute("data-lab", lab);
    hints.push((await hint.textContent()) ?? "");
  }
  expect(new Set(hints).size).toBe(4);
  expect(hints[0]).toContain("Click: add a point");
  expect(hints[3]).not.toContain("Click: add a point");

  // A Morph lab message (Place hint) does not follow the student into the FFD lab.
  await page.getByTestId("lab-morph").click();
  await page.getByTestId("morph-place-hint").click();
  await expect(page.getByTestId("status")).not.toHaveAttribute("data-kind", "none");
  const message = (await page.locator(".status-message").textContent()) ?? "";
  expect(message.length).toBeGreaterThan(0);
  await page.getByTestId("lab-ffd").click();
  await expect(page.getByTestId("status")).toHaveAttribute("data-kind", "none");
  await expect(page.locator(".status-message")).toHaveText("");
  await expect(hint).toBeVisible();
  await expect(hint).toHaveText(hints[3]!);
});

test("the first visit's hint says what to do first, and once dismissed stays dismissed", async ({
  studio: page,
}) => {
  const firstStep = page.getByTestId("first-step");
  await expect(firstStep).toBeVisible();
  await expect(firstStep).toContainText("drag a red control point");
  await page.getByTestId("first-step-dismiss").click();
  await expect(firstStep).toBeHidden();
  await page.getByTestId("lab-motion").click();
  await expect(firstStep).toBeVisible();
  await expect(firstStep).toContainText("Play");
  await page.reload();
  await expect(page.locator(".studio")).toHaveAttribute("data-lab", "motion");
  await expect(firstStep).toBeVisible();
  await page.getByTestId("lab-path").click();
  await expect(firstStep).toBeHidden();
});
