import type { Page } from "@playwright/test";
import { distance, expect, type Point, parsePoints, test } from "./fixtures.js";

// A click near an edge of the edited keyframe inserts the new point into that edge (core's
// nearestEdge), so the outline gets no spike: on the two rectangles (closed, four corners,
// index correspondence), a click 4 px off the middle of edge k makes the new point index k + 1,
// and the outline's area changes by no more than the triangle the click adds, ½ · |edge| · d
// (d: the click's distance from the edge). Appending it instead (the old behaviour) would add
// the triangle between the last and the first corner and the click, a spike across the shape.

const view = (page: Page) => page.getByTestId("morph-view");

function shoelace(points: readonly Point[]): number {
  let sum = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i]!;
    const [x1, y1] = points[(i + 1) % points.length]!;
    sum += x0 * y1 - x1 * y0;
  }
  return sum / 2;
}

async function outline(page: Page, key: number): Promise<Point[]> {
  return parsePoints(await view(page).locator(`.curve[data-tag="keyframe ${key}"]`).getAttribute("points"));
}

/** Drawing (SVG user) coordinates of the morph view to page coordinates. */
async function toPage(page: Page, point: Point): Promise<Point> {
  return view(page).evaluate((svg, [x, y]) => {
    const matrix = (svg as SVGSVGElement).getScreenCTM();
    if (!matrix) throw new Error("no screen CTM");
    const p = new DOMPoint(x, y).matrixTransform(matrix);
    return [p.x, p.y] as [number, number];
  }, point);
}

/** Drawing units per CSS pixel of the morph view. */
async function unitsPerPixel(page: Page): Promise<number> {
  return view(page).evaluate((svg) => {
    const m = (svg as SVGSVGElement).getScreenCTM();
    return m ? 1 / Math.hypot(m.a, m.b) : 1;
  });
}

/** The point `pixels` CSS px off the middle of edge a → b, on the side `side` (+1 left of a → b). */
function offEdge(a: Point, b: Point, pixels: number, units: number, side: 1 | -1): Point {
  const length = distance(a, b);
  const nx = (-(b[1] - a[1]) / length) * side;
  const ny = ((b[0] - a[0]) / length) * side;
  const d = pixels * units;
  return [(a[0] + b[0]) / 2 + nx * d, (a[1] + b[1]) / 2 + ny * d];
}

test("a click near edge k of a closed keyframe inserts point k + 1 there, without a spike", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-morph").click();
  await page.getByTestId("examples").selectOption("morph-rectangles");
  await expect(view(page).locator("circle.control-point")).toHaveCount(4);
  const before = await outline(page, 0);
  const otherBefore = await outline(page, 1);
  const area = shoelace(before);
  const units = await unitsPerPixel(page);
  expect(before).toHaveLength(4);

  for (let k = 0; k < 4; k++) {
    for (const side of [1, -1] as const) {
      const a = before[k]!;
      const b = before[(k + 1) % 4]!;
      const click = offEdge(a, b, 4, units, side);
      const [x, y] = await toPage(page, click);
      await page.mouse.click(x, y);
      await expect(view(page).locator("circle.control-point")).toHaveCount(5);
      const after = await outline(page, 0);
      expect(after).toHaveLength(5);
      // The new point is index k + 1, where the click was (to the view's rounding of the scene
      // point), and every other point kept its place and order.
      expect(distance(after[k + 1]!, click)).toBeLessThan(0.05);
      expect([...after.slice(0, k + 1), ...after.slice(k + 2)]).toEqual(before);
      await expect(
        view(page)
          .locator("circle.control-point")
          .nth(k + 1),
      ).toHaveAttribute("data-index", String(k + 1));
      // No spike: the area changes by at most the triangle the click adds on that edge.
      const d = 4 * units;
      // (The drawn coordinates are rounded to 1/1000 of a unit: a tolerance of 1e-5 of the area.)
      const rounding = 1e-5 * Math.abs(area);
      const bound = 0.5 * distance(a, b) * d * (1 + 1e-3) + rounding;
      const change = Math.abs(shoelace(after) - area);
      expect(change, `edge ${k}, side ${side}`).toBeLessThanOrEqual(bound);
      expect(change).toBeGreaterThan(0.5 * bound);
      // Index correspondence: the other keyframe gets its edge k's midpoint at k + 1 (no change
      // of its shape).
      const other = await outline(page, 1);
      expect(other).toHaveLength(5);
      const mid: Point = [
        (otherBefore[k]![0] + otherBefore[(k + 1) % 4]![0]) / 2,
        (otherBefore[k]![1] + otherBefore[(k + 1) % 4]![1]) / 2,
      ];
      expect(distance(other[k + 1]!, mid)).toBeLessThan(0.01);
      expect(Math.abs(shoelace(other) - shoelace(otherBefore))).toBeLessThan(
        1e-5 * Math.abs(shoelace(otherBefore)),
      );
      await expect(page.getByTestId("status")).toContainText(
        k === 3 ? "Add point 4" : `Insert point ${k + 1}`,
      );
      // One undo step removes it from both keyframes.
      await page.getByTestId("undo").click();
      await expect(view(page).locator("circle.control-point")).toHaveCount(4);
      expect(await outline(page, 0)).toEqual(before);
    }
  }
});

test("an open outline: a click near an edge inserts into it, a click away from it appends", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-morph").click();
  await page.getByTestId("examples").selectOption("morph-arm");
  const handles = view(page).locator("circle.control-point");
  await expect(handles).toHaveCount(4);
  const before = parsePoints(
    await view(page).locator('.curve[data-tag="keyframe 0"]').getAttribute("points"),
  );
  const units = await unitsPerPixel(page);

  // Near edge 1 (elbow side): inserted as point 2.
  const near = offEdge(before[1]!, before[2]!, 5, units, 1);
  const [nx, ny] = await toPage(page, near);
  await page.mouse.click(nx, ny);
  await expect(handles).toHaveCount(5);
  let after = parsePoints(await view(page).locator('.curve[data-tag="keyframe 0"]').getAttribute("points"));
  expect(distance(after[2]!, near)).toBeLessThan(0.05);
  await page.getByTestId("undo").click();
  await expect(handles).toHaveCount(4);

  // Far from every edge (the corner of the view farthest from the arm): appended after the last point.
  const size = await view(page).evaluate((svg) => (svg as SVGSVGElement).viewBox.baseVal);
  const fromArm = (p: Point) =>
    Math.min(
      ...before.slice(1).map((b, i) => {
        const a = before[i]!;
        const t = Math.max(
          0,
          Math.min(1, ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / distance(a, b) ** 2),
        );
        return distance(p, [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
      }),
    );
  const inset = 20 * units;
  const corners: Point[] = [
    [inset, inset],
    [size.width - inset, inset],
    [inset, size.height - inset],
    [size.width - inset, size.height - inset],
  ];
  const far = corners.reduce((best, p) => (fromArm(p) > fromArm(best) ? p : best));
  expect(fromArm(far) / units).toBeGreaterThan(40);
  const [fx, fy] = await toPage(page, far);
  await page.mouse.click(fx, fy);
  await expect(handles).toHaveCount(5);
  after = parsePoints(await view(page).locator('.curve[data-tag="keyframe 0"]').getAttribute("points"));
  expect(distance(after[4]!, far)).toBeLessThan(0.05);
  expect(after.slice(0, 4)).toEqual(before);
});
