import { expect, type Point, parsePoints, test } from "./fixtures.js";

// Compare tensions keeps the student's own curve (issue 12): at τ = 0.8 the 0.8 curve is drawn,
// bold, on top of the five faded references, with the grain points; the references have none;
// the legend's box covers no curve, grain point or control point.

function distanceToPolyline(p: Point, line: Point[]): number {
  let best = Number.POSITIVE_INFINITY;
  for (let i = 0; i + 1 < line.length; i++) {
    const [a, b] = [line[i]!, line[i + 1]!];
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy || 1)));
    best = Math.min(best, Math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]));
  }
  return best;
}

test("compare tensions at τ = 0.8: the 0.8 curve bold on top with its grain points, references faded without", async ({
  studio: page,
}) => {
  await page.getByTestId("tau-number").fill("0.8");
  await page.getByTestId("tau-number").press("Enter");
  await page.getByTestId("compare-tensions").check();

  const current = page.locator("polyline.current-curve");
  await expect(current).toHaveCount(1);
  await expect(current).toHaveAttribute("data-tag", "τ = 0.8");
  await expect(page.locator("polyline.compare-curve")).toHaveCount(5);
  // On top: after every reference in document (paint) order, and wider.
  const order = await page
    .locator('[data-testid="path-view"] polyline')
    .evaluateAll((lines) => lines.map((l) => l.getAttribute("class")));
  expect(order.lastIndexOf("compare-curve")).toBeLessThan(order.indexOf("current-curve"));
  const widths = await page
    .locator("polyline.compare-curve, polyline.current-curve")
    .evaluateAll((lines) => lines.map((l) => Number(l.getAttribute("stroke-width"))));
  expect(widths.at(-1)).toBeGreaterThan(Math.max(...widths.slice(0, -1)));

  // One curve's grain points (7 segments × 10 + 1), all on the 0.8 curve, none on the references'.
  const samples = page.locator("circle.sample");
  await expect(samples).toHaveCount(71);
  const line = parsePoints(await current.getAttribute("points"));
  const dots = await samples.evaluateAll((circles) =>
    circles.map((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))] as [number, number]),
  );
  for (const dot of dots) expect(distanceToPolyline(dot, line)).toBeLessThan(0.5);
  const reference = parsePoints(
    await page.locator('polyline.compare-curve[data-tag="τ = 0.5"]').getAttribute("points"),
  );
  expect(dots.filter((dot) => distanceToPolyline(dot, reference) > 2).length).toBeGreaterThan(30);

  // The legend names the current curve first and covers nothing that is drawn.
  await expect(page.locator("text.legend-current")).toHaveText("τ = 0.8 (current)");
  const legend = (await page.locator("polygon.legend").boundingBox())!;
  const drawn = await page.evaluate(() => {
    const svg = document.querySelector('[data-testid="path-view"]') as SVGSVGElement;
    const matrix = svg.getScreenCTM()!;
    const out: [number, number][] = [];
    const push = (x: number, y: number) => {
      const p = new DOMPoint(x, y).matrixTransform(matrix);
      out.push([p.x, p.y]);
    };
    for (const line of svg.querySelectorAll("polyline.compare-curve, polyline.current-curve")) {
      const points = (line as SVGPolylineElement).points;
      for (let i = 0; i < points.numberOfItems; i++) push(points.getItem(i).x, points.getItem(i).y);
    }
    for (const c of svg.querySelectorAll("circle"))
      push(Number(c.getAttribute("cx")), Number(c.getAttribute("cy")));
    return out;
  });
  const covered = drawn.filter(
    ([x, y]) =>
      x >= legend.x && x <= legend.x + legend.width && y >= legend.y && y <= legend.y + legend.height,
  );
  expect(covered).toEqual([]);

  // The readout follows the current curve.
  await expect(page.getByTestId("explain-matrix-note")).toContainText(
    "the segment readout follows the scene's own curve",
  );
});
