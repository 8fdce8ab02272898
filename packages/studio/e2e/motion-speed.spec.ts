import { expect, type Point, test } from "./fixtures.js";
import { centreOnPage, dragOnPage, openMotionLab, plotPoints, speedGraphToPage } from "./motionHelpers.js";

/** The y values of the points whose x lies in [from, to] of the plot's time range. */
function ysBetween(points: Point[], from: number, to: number): number[] {
  const x0 = points[0]![0];
  const x1 = points.at(-1)![0];
  return points.filter(([x]) => x >= x0 + from * (x1 - x0) && x <= x0 + to * (x1 - x0)).map(([, y]) => y);
}

test("the speed preset changes v(t): accelerate-cruise-decelerate is flat in the middle, constant flat throughout", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  const acd = await plotPoints(page, "v");
  expect(acd.length).toBeGreaterThan(200);
  const middle = ysBetween(acd, 0.3, 0.7);
  expect(Math.max(...middle) - Math.min(...middle)).toBeLessThan(0.02); // cruising
  // Starts and ends at rest: v = 0 is lower on screen (larger y) than the cruise.
  expect(acd[0]![1]).toBeGreaterThan(middle[0]! + 20);
  expect(acd.at(-1)![1]).toBeGreaterThan(middle[0]! + 20);
  // Rising through the acceleration, falling through the deceleration.
  const rising = ysBetween(acd, 0, 0.24);
  for (let i = 1; i < rising.length; i++) expect(rising[i]!).toBeLessThan(rising[i - 1]!);
  await expect(page.getByTestId("cruise-speed")).toBeVisible();
  await expect(page.locator(".speed-handle")).toHaveCount(2);

  await page.getByTestId("speed-preset").selectOption("constant");
  await expect.poll(() => plotPoints(page, "v")).not.toEqual(acd);
  const constant = await plotPoints(page, "v");
  const ys = constant.map(([, y]) => y);
  expect(Math.max(...ys) - Math.min(...ys)).toBeLessThan(0.02);
  await expect(page.getByTestId("cruise-speed")).toBeHidden();
  await expect(page.locator(".speed-handle")).toHaveCount(0);

  await page.getByTestId("speed-preset").selectOption("sine");
  await expect.poll(() => plotPoints(page, "v")).not.toEqual(constant);
  const sine = (await plotPoints(page, "v")).map(([, y]) => y);
  // A bell: the peak (smallest y) in the middle.
  const peak = sine.indexOf(Math.min(...sine));
  expect(Math.abs(peak - (sine.length - 1) / 2)).toBeLessThanOrEqual(1);
  // One undo step per preset change.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("speed-preset")).toHaveValue("constant");
});

test("dragging an ease handle of accelerate-cruise-decelerate changes the profile and its cruise speed", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  const cruise = await page.getByTestId("cruise-speed").getAttribute("data-value");
  const handle = page.getByTestId("speed-handle-0").locator("circle");
  const from = await centreOnPage(handle);
  const to = await speedGraphToPage(page, 0.4, 0);
  await dragOnPage(page, from, [to[0], from[1]]);
  await expect(page.getByTestId("accelerate-until-number")).toHaveValue("0.4");
  expect(await page.getByTestId("cruise-speed").getAttribute("data-value")).not.toBe(cruise);
  // v0 = 2 / (t2 - t1 + 1) grows as the cruise gets shorter.
  expect(Number(await page.getByTestId("cruise-speed").getAttribute("data-value"))).toBeGreaterThan(
    Number(cruise),
  );
  const middle = ysBetween(await plotPoints(page, "v"), 0.45, 0.7);
  expect(Math.max(...middle) - Math.min(...middle)).toBeLessThan(0.02);
});

test("dragging a velocity-curve key changes the s(t) plot; undo puts it back", async ({ studio: page }) => {
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-velocity-curve");
  await expect(page.locator(".speed-key")).toHaveCount(5);
  const key = page.getByTestId("speed-key-2");
  await expect(key).toHaveAttribute("data-s", "0.5");
  const before = await plotPoints(page, "s");
  const curveBefore = await page.getByTestId("speed-curve").getAttribute("points");
  const from = await centreOnPage(key);
  const to = await speedGraphToPage(page, 0.45, 0.3);
  await dragOnPage(page, from, [from[0], to[1]]);
  await expect(key).toHaveAttribute("data-t", "0.45");
  const s = Number(await key.getAttribute("data-s"));
  expect(s).toBeGreaterThan(0.28);
  expect(s).toBeLessThan(0.32);
  await expect(page.getByTestId("key-s")).toHaveValue(String(s));
  expect(await plotPoints(page, "s")).not.toEqual(before);
  expect(await page.getByTestId("speed-curve").getAttribute("points")).not.toBe(curveBefore);
  // The s(t) plot at t = 0.45 T now reads lower: distance 0.3 D instead of 0.5 D.
  await page.getByTestId("undo").click();
  await expect(key).toHaveAttribute("data-s", "0.5");
  await expect.poll(() => plotPoints(page, "s")).toEqual(before);
});

test("a key dragged back past its neighbour in time is refused: the error shows and the curve is kept", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-velocity-curve");
  await expect(page.locator(".speed-key")).toHaveCount(5); // drawn
  const key = page.getByTestId("speed-key-2");
  const before = await plotPoints(page, "s");
  const curveBefore = await page.getByTestId("speed-curve").getAttribute("points");
  const from = await centreOnPage(key);
  const to = await speedGraphToPage(page, 0.15, 0.5); // key 1 is at t = 0.25
  await dragOnPage(page, from, to, 1);
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText("motion.profile.keys[2].t");
  await expect(status).toContainText("times must increase");
  await expect(page.getByTestId("speed-error")).toBeVisible();
  await expect(page.getByTestId("speed-error")).toContainText("times must increase");
  await expect(key).toHaveAttribute("data-t", "0.45");
  expect(await page.getByTestId("speed-curve").getAttribute("points")).toBe(curveBefore);
  expect(await plotPoints(page, "s")).toEqual(before);
  await expect(page.getByTestId("undo")).toBeEnabled(); // only the example load is undoable
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("speed-preset")).toHaveValue("accelerate-cruise-decelerate");
});

test("click the graph to add a key, Delete removes the selected key, end keys stay", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await page.getByTestId("speed-preset").selectOption("velocity-curve");
  // The new curve's keys sit on the previous profile's curve at t = 0, 1/4, 1/2, 3/4, 1.
  await expect(page.locator(".speed-key")).toHaveCount(5);
  await expect(page.getByTestId("speed-key-2")).toHaveAttribute("data-s", "0.5");
  const at = await speedGraphToPage(page, 0.62, 0.7);
  await page.mouse.click(at[0], at[1]);
  await expect(page.locator(".speed-key")).toHaveCount(6);
  const added = page.getByTestId("speed-key-3");
  await expect(added).toHaveClass(/selected/);
  expect(Number(await added.getAttribute("data-t"))).toBeCloseTo(0.62, 2);
  await page.keyboard.press("Delete");
  await expect(page.locator(".speed-key")).toHaveCount(5);
  // Select the first key: it cannot be deleted, and the path's points are never deleted from here.
  await page.getByTestId("speed-key-0").click();
  await expect(page.getByTestId("delete-speed-key")).toBeDisabled();
  await page.keyboard.press("Delete");
  await expect(page.locator(".speed-key")).toHaveCount(5);
  await expect(page.locator("circle.control-point")).toHaveCount(10);
});

test("a velocity curve that dips backwards is drawn, with a warning naming the keys", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-velocity-curve");
  await expect(page.getByTestId("speed-warning")).toBeHidden();
  await page.getByTestId("velocity-tension-number").fill("0.5");
  await expect(page.getByTestId("speed-warning")).toBeVisible();
  await expect(page.getByTestId("speed-warning")).toContainText("keys 2 and 3");
});
