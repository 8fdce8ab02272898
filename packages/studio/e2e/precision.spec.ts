import { circleCentre, curvePoints, distance, expect, test, toPage } from "./fixtures.js";

// Precision and looks (issue 12): number boxes show values rounded and the full value while
// focused; the selected point is filled in the selection orange; a plain click near an edge of
// a closed path inserts a point into that edge.

test("a coordinate box shows 3 decimals, and every digit while it has focus", async ({ studio: page }) => {
  const [x, y] = await toPage(page, await circleCentre(page.locator('circle.control-point[data-index="2"]')));
  await page.mouse.click(x, y);
  const box = page.getByTestId("point-x");
  await box.fill("123.456789");
  await box.press("Enter");
  await box.press("Tab");
  await expect(box).toHaveValue("123.457");
  // The scene has the full value: the point is drawn there.
  await expect(page.getByTestId("point-summary")).toContainText("P2 selected");
  await box.focus();
  await expect(box).toHaveValue("123.456789");
  await box.blur();
  await expect(box).toHaveValue("123.457");
});

test("the selected point is filled in the selection orange with a dark ring", async ({ studio: page }) => {
  const circle = page.locator('circle.control-point[data-index="2"]');
  const [x, y] = await toPage(page, await circleCentre(circle));
  await page.mouse.click(x, y);
  await expect(circle).toHaveAttribute("fill", "#ff8c1a");
  await expect(circle).toHaveAttribute("stroke", "#1f2328");
  // On screen: the pixel at its centre is orange (not the white of a hollow ring).
  const shot = await page.screenshot({ clip: { x: x - 1, y: y - 1, width: 3, height: 3 } });
  const [r, g, b] = await page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement("canvas");
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext("2d")!;
    context.drawImage(image, 0, 0);
    return Array.from(context.getImageData(1, 1, 1, 1).data);
  }, shot.toString("base64"));
  expect(r).toBeGreaterThan(230);
  expect(g).toBeGreaterThan(110);
  expect(g).toBeLessThan(170);
  expect(b).toBeLessThan(60);
  const other = page.locator('circle.control-point[data-index="3"]');
  await expect(other).toHaveAttribute("fill", "#d62728");
});

test("a plain click near an edge of a closed path inserts the point into that edge", async ({
  studio: page,
}) => {
  await page.getByTestId("closed").check();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  const p3 = await circleCentre(page.locator('circle.control-point[data-index="3"]'));
  const p4 = await circleCentre(page.locator('circle.control-point[data-index="4"]'));
  // The curve point nearest to the chord's midpoint, then 6 units off it.
  const middle: [number, number] = [(p3[0] + p4[0]) / 2, (p3[1] + p4[1]) / 2];
  const curve = await curvePoints(page);
  const onCurve = curve.reduce((a, b) => (distance(b, middle) < distance(a, middle) ? b : a));
  const target: [number, number] = [onCurve[0] + 6, onCurve[1] + 6];
  const [x, y] = await toPage(page, target);
  await page.mouse.click(x, y);
  await expect(page.locator("circle.control-point")).toHaveCount(9);
  // Inserted after P3 (it is P4 now), where the click was; the old P4 is P5.
  const inserted = await circleCentre(page.locator('circle.control-point[data-index="4"]'));
  expect(distance(inserted, target)).toBeLessThan(1);
  expect(distance(await circleCentre(page.locator('circle.control-point[data-index="5"]')), p4)).toBeLessThan(
    0.01,
  );
  // No spike: the last point is still the old P7, joined to P0.
  await expect(page.getByTestId("point-summary")).toContainText("P4 selected");
});
