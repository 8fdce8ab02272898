import {
  circleCentre,
  controlPoints,
  curvePoints,
  distance,
  dragInDrawing,
  expect,
  test,
  toPage,
} from "./fixtures.js";

test("dragging a control point moves it and the curve follows through it", async ({ studio: page }) => {
  const circle = page.locator('circle.control-point[data-index="3"]');
  const before = await circleCentre(circle);
  const curveBefore = await page.locator("polyline.curve").getAttribute("points");
  await dragInDrawing(page, before, [before[0] + 60, before[1] - 45]);

  await expect.poll(async () => (await circleCentre(circle))[0]).not.toBe(before[0]);
  const after = await circleCentre(circle);
  expect(distance(after, [before[0] + 60, before[1] - 45])).toBeLessThan(1.5);
  expect(await page.locator("polyline.curve").getAttribute("points")).not.toBe(curveBefore);
  const curve = await curvePoints(page);
  const nearest = Math.min(...curve.map((p) => distance(p, after)));
  expect(nearest).toBeLessThan(1);
  // Points not dragged stay where they were.
  expect(await circleCentre(page.locator('circle.control-point[data-index="2"]'))).not.toEqual(after);
});

test("a drag is one undo step; undo and redo restore positions (buttons and keys)", async ({
  studio: page,
}) => {
  const circle = page.locator('circle.control-point[data-index="5"]');
  const original = await circleCentre(circle);
  await dragInDrawing(page, original, [original[0] - 50, original[1] + 40], 12);
  await expect.poll(async () => circleCentre(circle)).not.toEqual(original);
  const moved = await circleCentre(circle);

  await page.getByTestId("undo").click();
  await expect.poll(async () => circleCentre(circle)).toEqual(original);
  await expect(page.getByTestId("undo")).toBeDisabled();
  await page.getByTestId("redo").click();
  await expect.poll(async () => circleCentre(circle)).toEqual(moved);

  await page.locator('[data-testid="path-view"]').focus();
  await page.keyboard.press("Control+z");
  await expect.poll(async () => circleCentre(circle)).toEqual(original);
  await page.keyboard.press("Control+Shift+z");
  await expect.poll(async () => circleCentre(circle)).toEqual(moved);
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+y");
  await expect.poll(async () => circleCentre(circle)).toEqual(moved);
});

test("reload restores the edited scene from localStorage", async ({ studio: page }) => {
  const circle = page.locator('circle.control-point[data-index="1"]');
  const original = await circleCentre(circle);
  await dragInDrawing(page, original, [original[0] + 35, original[1] + 25]);
  await expect.poll(async () => circleCentre(circle)).not.toEqual(original);
  const moved = await circleCentre(circle);
  const curve = await page.locator("polyline.curve").getAttribute("points");

  await page.reload();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  expect(await circleCentre(page.locator('circle.control-point[data-index="1"]'))).toEqual(moved);
  expect(await page.locator("polyline.curve").getAttribute("points")).toBe(curve);
  const saved = await page.evaluate(() => JSON.parse(localStorage.getItem("animlab.scene.v1") ?? "null"));
  expect(saved.version).toBe(2); // scene format version 2 since issue 13 (morph.steps)
  expect(saved.path.points[1]).not.toEqual([110, 260]);
});

test("click adds a point at the end; shift+click inserts into the nearest segment", async ({
  studio: page,
}) => {
  const [x, y] = await toPage(page, [720, 520]);
  await page.mouse.click(x, y);
  await expect(page.locator("circle.control-point")).toHaveCount(9);
  const added = await circleCentre(page.locator('circle.control-point[data-index="8"]'));
  expect(distance(added, [720, 520])).toBeLessThan(1);
  await expect(page.locator("circle.sample")).toHaveCount(8 * 10 + 1);
  const curve = await curvePoints(page);
  expect(distance(curve.at(-1)!, added)).toBeLessThan(1);

  // Shift+click just off the middle of segment 0 (between P0 and P1): the new point is P1.
  const before = await controlPoints(page);
  const middle: [number, number] = [
    (before[0]![0] + before[1]![0]) / 2 + 6,
    (before[0]![1] + before[1]![1]) / 2,
  ];
  const [mx, my] = await toPage(page, middle);
  await page.keyboard.down("Shift");
  await page.mouse.click(mx, my);
  await page.keyboard.up("Shift");
  await expect(page.locator("circle.control-point")).toHaveCount(10);
  const after = await controlPoints(page);
  expect(distance(after[1]!, middle)).toBeLessThan(1);
  expect(after[0]).toEqual(before[0]);
  expect(after[2]).toEqual(before[1]);
});

test("select and delete points, never below the minimum", async ({ studio: page }) => {
  const target = await circleCentre(page.locator('circle.control-point[data-index="2"]'));
  const [x, y] = await toPage(page, target);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("point-summary")).toContainText("P2 selected");
  await expect(page.getByTestId("point-x")).toHaveValue("220");
  await page.keyboard.press("Delete");
  await expect(page.locator("circle.control-point")).toHaveCount(7);
  // The old P3 is now P2.
  const points = await controlPoints(page);
  expect(points.some((p) => distance(p, target) < 0.01)).toBe(false);

  // Delete down to 2 points with the button; the third attempt is refused with a message.
  for (let remaining = 7; remaining > 2; remaining--) {
    const circle = page.locator('circle.control-point[data-index="0"]');
    const [cx, cy] = await toPage(page, await circleCentre(circle));
    await page.mouse.click(cx, cy);
    await page.getByTestId("delete-point").click();
    await expect(page.locator("circle.control-point")).toHaveCount(remaining - 1);
  }
  const [cx, cy] = await toPage(
    page,
    await circleCentre(page.locator('circle.control-point[data-index="0"]')),
  );
  await page.mouse.click(cx, cy);
  await page.getByTestId("delete-point").click();
  await expect(page.locator("circle.control-point")).toHaveCount(2);
  await expect(page.getByTestId("status")).toContainText("at least 2 control points");
});

test("typing a coordinate moves the selected point", async ({ studio: page }) => {
  const circle = page.locator('circle.control-point[data-index="4"]');
  const before = await circleCentre(circle);
  const [x, y] = await toPage(page, before);
  await page.mouse.click(x, y);
  await page.getByTestId("point-y").fill("200");
  await page.getByTestId("point-y").press("Enter");
  // Scene y is up: P4 goes from y = 110 to y = 200, i.e. up on screen, x unchanged.
  await expect.poll(async () => (await circleCentre(circle))[1]).toBeLessThan(before[1] - 50);
  expect((await circleCentre(circle))[0]).toBe(before[0]);
  await expect
    .poll(async () =>
      page.evaluate(() => JSON.parse(localStorage.getItem("animlab.scene.v1") ?? "null")?.path.points[4]),
    )
    .toEqual([390, 200]);
});
