import { expect, test } from "./fixtures.js";

// Screenshots of the FFD lab's Keyframes and Deformers panels at the three screen sizes (for a
// person to look at; written to ANIMLAB_SHOT_DIR or test-results). The canvas keeps its size.

for (const [width, height] of [
  [390, 844],
  [1024, 768],
  [1440, 900],
] as const) {
  test(`FFD authoring panels at ${width}x${height}`, async ({ studio: page }) => {
    test.setTimeout(120_000);
    await page.setViewportSize({ width, height });
    await page.getByTestId("lab-ffd").click();
    await page.getByTestId("examples").selectOption("ffd-twist-keys");
    await expect(page.getByTestId("ffd-deformer-1")).toBeAttached();
    await expect(page.getByTestId("ffd-key-mark-1")).toBeAttached();
    const canvas = (await page.getByTestId("ffd-canvas").boundingBox())!;
    console.log(`${width}x${height}: canvas ${Math.round(canvas.width)} x ${Math.round(canvas.height)}`);
    expect(canvas.width).toBeGreaterThan(Math.min(300, width - 60));
    expect(canvas.height).toBeGreaterThan(200);
    const dir = process.env.ANIMLAB_SHOT_DIR ?? "test-results";
    await page.screenshot({ path: `${dir}/ffd-authoring-${width}x${height}.png` });
    await page.getByTestId("ffd-keyframes").scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${dir}/ffd-authoring-${width}x${height}-panels.png`, fullPage: false });
    await page.getByTestId("ffd-deformer-0").scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${dir}/ffd-authoring-${width}x${height}-deformers.png`, fullPage: false });
  });
}
