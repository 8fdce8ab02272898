import {
  controlPoints,
  curvePoints,
  distanceToLine,
  expect,
  type Point,
  setRange,
  test,
} from "./fixtures.js";

async function matrixRow(page: import("@playwright/test").Page, row: number): Promise<number[]> {
  const cells = page.locator(`[data-testid="explain-matrix"] td[data-row="${row}"]`);
  return (await cells.allTextContents()).map((text) => Number(text.replace("\u2212", "-")));
}

test("the tau slider changes the curve live and the explain matrix shows M(tau)", async ({
  studio: page,
}) => {
  const before = await page.locator("polyline.curve").getAttribute("points");
  expect(await matrixRow(page, 0)).toEqual([-0.5, 1.5, -1.5, 0.5]);
  await setRange(page.getByTestId("tau-range"), [0.3]);
  await expect(page.getByTestId("tau-number")).toHaveValue("0.3");
  await expect.poll(() => page.locator("polyline.curve").getAttribute("points")).not.toBe(before);
  await expect.poll(() => matrixRow(page, 0)).toEqual([-0.3, 1.7, -1.7, 0.3]);
  expect(await matrixRow(page, 1)).toEqual([0.6, -2.7, 2.4, -0.3]);
  expect(await matrixRow(page, 2)).toEqual([-0.3, 0, 0.3, 0]);
  expect(await matrixRow(page, 3)).toEqual([0, 1, 0, 0]);
  await expect(page.getByTestId("explain-matrix")).toContainText("τ = 0.3");
});

test("tau = 0 gives straight segments between the control points", async ({ studio: page }) => {
  await page.getByTestId("tau-number").fill("0");
  await expect.poll(() => matrixRow(page, 0)).toEqual([0, 2, -2, 0]);
  const controls = await controlPoints(page);
  const samples = await page
    .locator("circle.sample")
    .evaluateAll((circles) =>
      circles.map((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]),
    );
  expect(samples).toHaveLength(71);
  for (let segment = 0; segment < 7; segment++) {
    for (let j = 0; j < 10; j++) {
      const sample = samples[segment * 10 + j] as Point;
      expect(distanceToLine(sample, controls[segment]!, controls[segment + 1]!)).toBeLessThan(0.5);
    }
  }
  // The drawn curve is straight too: every vertex lies on one of the control polygon's edges.
  const curve = await curvePoints(page);
  for (const p of curve) {
    const onAnEdge = controls.slice(0, -1).some((a, i) => distanceToLine(p, a, controls[i + 1]!) < 0.5);
    expect(onAnEdge).toBe(true);
  }
});

test("a slider gesture is one undo step", async ({ studio: page }) => {
  const before = await page.locator("polyline.curve").getAttribute("points");
  await setRange(page.getByTestId("tau-range"), [0.45, 0.4, 0.3, 0.2, 0.1]);
  await expect(page.getByTestId("tau-number")).toHaveValue("0.1");
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("tau-number")).toHaveValue("0.5");
  expect(await page.locator("polyline.curve").getAttribute("points")).toBe(before);
  await expect(page.getByTestId("undo")).toBeDisabled();
});

test("grain changes the number of grain points", async ({ studio: page }) => {
  await setRange(page.getByTestId("grain-range"), [4]);
  await expect(page.locator("circle.sample")).toHaveCount(7 * 4 + 1);
  await page.getByTestId("grain-number").fill("250");
  await expect(page.locator("circle.sample")).toHaveCount(7 * 250 + 1);
  await expect(page.getByTestId("grain-range")).toHaveValue("100");
});

test("an invalid typed value is refused with a message naming the field and value", async ({
  studio: page,
}) => {
  const before = await page.locator("polyline.curve").getAttribute("points");
  await page.getByTestId("tau-number").fill("7");
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText("path.curve.tension");
  await expect(status).toContainText("7");
  await expect(page.getByTestId("tau-number")).toHaveAttribute("aria-invalid", "true");
  expect(await page.locator("polyline.curve").getAttribute("points")).toBe(before);
  expect(await matrixRow(page, 0)).toEqual([-0.5, 1.5, -1.5, 0.5]);
  await expect(page.getByTestId("undo")).toBeDisabled();
  // Leaving the box puts the scene's value back.
  await page.getByTestId("tau-number").press("Tab");
  await expect(page.getByTestId("tau-number")).toHaveValue("0.5");

  await page.getByTestId("grain-number").fill("2.5");
  await expect(status).toContainText("path.grain");
  await expect(page.locator("circle.sample")).toHaveCount(71);
});

test("compare tensions overlays 5 curves in distinct colours with a legend", async ({ studio: page }) => {
  await page.getByTestId("compare-tensions").check();
  const curves = page.locator("polyline.compare-curve");
  await expect(curves).toHaveCount(5);
  const strokes = await curves.evaluateAll((lines) => lines.map((l) => l.getAttribute("stroke")));
  expect(new Set(strokes).size).toBe(5);
  const tags = await curves.evaluateAll((lines) => lines.map((l) => l.getAttribute("data-tag")));
  expect(tags).toEqual(["τ = 0", "τ = 0.25", "τ = 0.5", "τ = 0.75", "τ = 1"]);
  const legend = await page.locator("text.legend").allTextContents();
  expect(legend).toEqual(["τ = 0", "τ = 0.25", "τ = 0.5", "τ = 0.75", "τ = 1"]);
  const swatches = await page
    .locator("polyline.legend")
    .evaluateAll((lines) => lines.map((l) => l.getAttribute("stroke")));
  expect(swatches).toEqual(strokes);
  await expect(page.locator("polyline.curve")).toHaveCount(0);

  await page.getByTestId("compare-tensions").uncheck();
  await expect(page.locator("polyline.compare-curve")).toHaveCount(0);
  await expect(page.locator("polyline.curve")).toHaveCount(1);
  await expect(page.locator("text.legend")).toHaveCount(0);
});

test("curve type, alpha presets and Kochanek-Bartels parameters", async ({ studio: page }) => {
  const cardinal = await page.locator("polyline.curve").getAttribute("points");
  // Kochanek-Bartels with T = 1 - 2 tau = 0, C = B = 0 is the same curve.
  await page.getByTestId("curve-type").selectOption("kochanek-bartels");
  await expect(page.getByTestId("kb-tension-number")).toHaveValue("0");
  await expect(page.locator("polyline.curve")).toHaveAttribute("points", cardinal!);
  await setRange(page.getByTestId("kb-bias-range"), [0.6]);
  await expect.poll(() => page.locator("polyline.curve").getAttribute("points")).not.toBe(cardinal);
  await expect(page.getByTestId("explain-matrix")).toBeHidden();
  await expect(page.getByTestId("explain-matrix-note")).toContainText("no single Cardinal matrix");

  await page.getByTestId("curve-type").selectOption("catmull-rom");
  await page.getByTestId("alpha-uniform").click();
  await expect(page.getByTestId("alpha-number")).toHaveValue("0");
  // Uniform Catmull-Rom is Cardinal tau = 0.5 again.
  await expect(page.locator("polyline.curve")).toHaveAttribute("points", cardinal!);
  await page.getByTestId("alpha-chordal").click();
  await expect(page.getByTestId("alpha-number")).toHaveValue("1");
  await expect.poll(() => page.locator("polyline.curve").getAttribute("points")).not.toBe(cardinal);
});

test("closed path and display toggles", async ({ studio: page }) => {
  await page.getByTestId("closed").check();
  await expect(page.locator("circle.sample")).toHaveCount(8 * 10);
  await expect(page.locator("polygon.control-polygon")).toHaveCount(1);
  await page.getByTestId("show-samples").uncheck();
  await expect(page.locator("circle.sample")).toHaveCount(0);
  await page.getByTestId("show-tangents").check();
  await expect(page.locator("polyline.tangent")).toHaveCount(8);
  await page.getByTestId("show-labels").uncheck();
  await expect(page.locator("text.label")).toHaveCount(0);
  await page.getByTestId("show-control-polygon").uncheck();
  await expect(page.locator(".control-polygon")).toHaveCount(0);
  await page.getByTestId("show-control-points").uncheck();
  await expect(page.locator("circle.control-point")).toHaveCount(0);
});
