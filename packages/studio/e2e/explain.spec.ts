import { controlPoints, curvePoints, distance, expect, test, toPage } from "./fixtures.js";

/** Core draws 48 chords per segment, so the curve's vertex 48 i + k is at u = k / 48 of segment i. */
const STEPS = 48;

test("hovering over the curve reports segment i and u and highlights that segment", async ({
  studio: page,
}) => {
  const curve = await curvePoints(page);
  const controls = await controlPoints(page);
  const target = curve[2 * STEPS + 18]!; // segment 2, u = 0.375
  const [x, y] = await toPage(page, target);
  await page.mouse.move(x, y);

  await expect(page.getByTestId("explain-segment")).toHaveAttribute("data-value", "2");
  await expect(page.getByTestId("explain-segment")).toContainText("from P2 to P3");
  const u = Number(await page.getByTestId("explain-u").textContent());
  expect(Math.abs(u - 18 / STEPS)).toBeLessThan(0.02);
  expect(await page.getByTestId("explain-u").textContent()).toMatch(/^\d\.\d{3}$/);

  // The geometry vector of segment 2 is P1, P2, P3, P4.
  const rows = await page.locator('[data-testid="explain-controls"] tr').allTextContents();
  expect(rows).toHaveLength(4);
  expect(rows[0]).toContain("P(i−1)P1(110, 260)");
  expect(rows[3]).toContain("P(i+2)P4(390, 110)");

  // The highlighted segment runs from P2 to P3.
  const highlight = page.locator("polyline.highlight");
  await expect(highlight).toHaveCount(1);
  const points = (await highlight.getAttribute("points"))!.split(" ").map((p) => p.split(",").map(Number));
  expect(distance(points[0] as [number, number], controls[2]!)).toBeLessThan(1);
  expect(distance(points.at(-1) as [number, number], controls[3]!)).toBeLessThan(1);

  // Far from the curve, the readout clears and the highlight goes.
  const [fx, fy] = await toPage(page, [400, 560]);
  await page.mouse.move(fx, fy);
  await expect(page.locator("polyline.highlight")).toHaveCount(0);
  await expect(page.getByTestId("explain-segment")).toHaveText("—");
});

test("the first segment marks its phantom point P(−1) = P0 (duplicated)", async ({ studio: page }) => {
  const curve = await curvePoints(page);
  const [x, y] = await toPage(page, curve[10]!);
  await page.mouse.move(x, y);
  await expect(page.getByTestId("explain-segment")).toHaveAttribute("data-value", "0");
  const first = page.locator('[data-testid="explain-controls"] tr').first();
  await expect(first).toContainText("P(−1) = P0 (duplicated)");
  await expect(first).toHaveClass(/phantom/);

  await page.getByTestId("endpoints").selectOption("reflect");
  await page.mouse.move(x + 1, y);
  await expect(page.locator('[data-testid="explain-controls"] tr').first()).toContainText(
    "P(−1) = 2·P0 − P1 (reflected)",
  );
});
