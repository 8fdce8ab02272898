import { mixColorsOklab } from "@animlab/core";
import { expect, setRange, test } from "./fixtures.js";

// The Morph lab's pen and brush panel in 简体中文 (a zh-CN browser): the course's terms 画笔 and
// 画刷 and 关键帧, a fill that works the same, and the panel at 390x844 in light and dark (for
// a person to look at; written to ANIMLAB_SHOT_DIR or test-results).

test.use({ locale: "zh-CN" });

test("画笔与画刷: the panel speaks the course's terms and fills the keyframe", async ({ studio: page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.getByTestId("lab-morph").click();
  const panel = page.getByTestId("morph-style");
  await panel.scrollIntoViewIfNeeded();
  await expect(panel.locator("summary")).toHaveText(/画笔与画刷/);
  await expect(page.getByTestId("morph-style-key")).toHaveText("关键帧 1（t = 0）");
  await expect(panel).toContainText("画笔颜色");
  await expect(panel).toContainText("用画刷填充");
  await page.getByTestId("morph-style-fill-on").check();
  const tint = await page.getByTestId("morph-style-fill").inputValue();
  // The offered brush colour: the pen (pink) 70 % of the way to white in OKLab.
  expect(tint).toBe(mixColorsOklab("#e377c2", "#ffffff", 0.7));
  await expect(page.locator('[data-testid="morph-view"] .curve[data-tag="fill keyframe 0"]')).toHaveAttribute(
    "fill",
    tint,
  );
  await setRange(page.getByTestId("morph-style-width-range"), [4]);
  await expect(
    page.locator('[data-testid="morph-view"] polygon.curve[data-tag="keyframe 0"]'),
  ).toHaveAttribute("stroke-width", "4");
  const dir = process.env.ANIMLAB_SHOT_DIR ?? "test-results";
  await panel.scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${dir}/morph-style-zh-CN-390x844.png` });
  await page.emulateMedia({ colorScheme: "dark" });
  await page.screenshot({ path: `${dir}/morph-style-zh-CN-390x844-dark.png` });
});
