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
  });
}
