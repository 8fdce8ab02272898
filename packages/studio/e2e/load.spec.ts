import { curvePoints, expect, test } from "./fixtures.js";

test("loads on the default scene: 8 control points, the curve, 7 × 10 + 1 grain points", async ({
  studio: page,
}) => {
  await expect(page.locator('[data-testid="path-view"]')).toBeVisible();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.locator("circle.sample")).toHaveCount(71);
  const curve = await curvePoints(page);
  expect(curve.length).toBeGreaterThan(100);
  // The curve starts and ends on the first and last control points (duplicated end points).
  const first = page.locator('circle.control-point[data-index="0"]');
  const last = page.locator('circle.control-point[data-index="7"]');
  expect(curve[0]).toEqual([Number(await first.getAttribute("cx")), Number(await first.getAttribute("cy"))]);
  expect(curve.at(-1)).toEqual([
    Number(await last.getAttribute("cx")),
    Number(await last.getAttribute("cy")),
  ]);
  await expect(page.locator("text.label")).toHaveCount(8);
  await expect(page.locator("polyline.control-polygon")).toHaveCount(1);
  await expect(page.locator('[data-testid="tau-number"]')).toHaveValue("0.5");
  await expect(page.locator('[data-testid="grain-number"]')).toHaveValue("10");
  await expect(page.locator('[data-testid="curve-type"]')).toHaveValue("cardinal");
  await expect(page.locator('[data-testid="explain-matrix"] td')).toHaveCount(16);
  await expect(page.locator('[data-testid="status"]')).not.toHaveAttribute("data-kind", "error");
});

test("every control has an accessible name", async ({ studio: page }) => {
  const unnamed = await page.locator("input, select, button").evaluateAll((controls) =>
    controls
      .filter((c) => !(c as HTMLElement).hidden && (c as HTMLInputElement).type !== "hidden")
      .filter((c) => {
        const labelled = (c as HTMLInputElement).labels?.length ?? 0;
        const aria = c.getAttribute("aria-label") ?? "";
        const text = (c.textContent ?? "").trim();
        return labelled === 0 && aria === "" && text === "";
      })
      .map((c) => c.outerHTML),
  );
  expect(unnamed).toEqual([]);
});
