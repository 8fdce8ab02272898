import { expect, test } from "./fixtures.js";

// Screenshots of the Morph lab with its drawing tools (the drawing bar, the keyframe marks on
// the timeline, feature points marked, a pen outline in progress) at the three screen sizes,
// for a person to look at; written to ANIMLAB_SHOT_DIR or test-results. The view keeps a usable
// size at each.

for (const [width, height] of [
  [390, 844],
  [1024, 768],
  [1440, 900],
] as const) {
  test(`Morph drawing tools at ${width}x${height}`, async ({ studio: page }) => {
    await page.setViewportSize({ width, height });
    await page.getByTestId("lab-morph").click();
    await page.getByTestId("examples").selectOption("morph-rectangles");
    const view = page.getByTestId("morph-view");
    await expect(view.locator('.curve[data-tag="keyframe 1"]')).toHaveCount(1);
    // The example's corners are feature points (4 on each keyframe): unmark one and mark it again.
    await page.getByTestId("morph-tool-features").click();
    await view.locator('circle.control-point[data-index="2"]').click();
    await expect(view.locator('polygon.highlight[data-tag^="feature 0 "]')).toHaveCount(3);
    await view.locator('circle.control-point[data-index="2"]').click();
    await expect(view.locator('polygon.highlight[data-tag^="feature 0 "]')).toHaveCount(4);
    await page.getByTestId("morph-tool-pen").click();
    const box = (await view.boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.2, box.y + box.height * 0.2);
    await page.mouse.click(box.x + box.width * 0.35, box.y + box.height * 0.25);
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.4);
    const panes = (await page.getByTestId("view-host").boundingBox())!;
    console.log(`${width}x${height}: view host ${Math.round(panes.width)} x ${Math.round(panes.height)}`);
    expect(panes.width).toBeGreaterThan(Math.min(300, width - 60));
    expect(panes.height).toBeGreaterThan(200);
    const dir = process.env.ANIMLAB_SHOT_DIR ?? "test-results";
    await page.screenshot({ path: `${dir}/morph-draw-${width}x${height}.png` });

    // Feature-spline with keyframe 1's marks cleared: the message under the view.
    await page.keyboard.press("Escape");
    await page.getByTestId("morph-method").selectOption("feature-spline");
    await page.getByTestId("morph-tool-features").click();
    for (const index of [0, 1]) await view.locator(`circle.control-point[data-index="${index}"]`).click();
    await expect(page.getByTestId("morph-feature-notice")).toBeVisible();
    await page.screenshot({ path: `${dir}/morph-draw-${width}x${height}-features.png` });

    // New: the blank canvas with keyframe 1 drawn and keyframe 2 under way.
    await page.getByTestId("morph-new").click();
    // The blank canvas is up (and the pen chosen) before the first click lands: under load the
    // clean-clone CI clicked while the old scene was still shown and drew no draft.
    await expect(view).toHaveAttribute("data-draft", "scene");
    await expect(view).toHaveAttribute("data-tool", "pen");
    await expect(view.locator(".curve")).toHaveCount(0);
    const drawn = [
      [0.2, 0.3],
      [0.4, 0.3],
      [0.4, 0.6],
      [0.2, 0.6],
      [0.2, 0.3],
    ] as const;
    const now = (await view.boundingBox())!;
    for (const [fx, fy] of drawn) await page.mouse.click(now.x + now.width * fx, now.y + now.height * fy);
    await expect(view.locator('polygon.control-polygon[data-tag="draft 0"]')).toHaveCount(1);
    await page.mouse.click(now.x + now.width * 0.7, now.y + now.height * 0.3);
    await page.mouse.click(now.x + now.width * 0.8, now.y + now.height * 0.5);
    await page.mouse.move(now.x + now.width * 0.65, now.y + now.height * 0.6);
    await page.screenshot({ path: `${dir}/morph-draw-${width}x${height}-new.png` });
  });
}
