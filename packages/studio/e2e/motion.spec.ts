import {
  controlPoints,
  curvePoints,
  exampleScene,
  expect,
  openSceneFile,
  type Point,
  test,
} from "./fixtures.js";
import {
  angleBetween,
  carPose,
  centroid,
  nearestOnPolyline,
  openMotionLab,
  scrubTo,
} from "./motionHelpers.js";

test("the Motion lab opens on the car road: the path, 25 arc-length and 25 uniform-u markers, the car", async ({
  studio: page,
}) => {
  await expect(page.getByTestId("lab-path")).toHaveAttribute("aria-selected", "true");
  await openMotionLab(page);
  await expect(page.getByTestId("lab-path")).toHaveAttribute("aria-selected", "false");
  // The path is drawn by the Path lab's view: the curve through 10 control points.
  await expect(page.locator("circle.control-point")).toHaveCount(10);
  const curve = await curvePoints(page);
  expect(curve.length).toBeGreaterThan(9 * 48);
  await expect(page.locator("circle.arc-length-marker")).toHaveCount(25);
  await expect(page.locator("circle.uniform-marker")).toHaveCount(25);
  await expect(page.locator("polygon.object")).toHaveCount(2); // body and windscreen
  // Every marker lies on the curve.
  const markers = await page
    .locator("circle.arc-length-marker, circle.uniform-marker")
    .evaluateAll((circles) =>
      circles.map((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]),
    );
  for (const marker of markers) expect(nearestOnPolyline(curve, marker as Point).distance).toBeLessThan(0.6);
  // Equal time steps are not equal u steps: the two kinds of markers part somewhere.
  const arc = markers.slice(25);
  const uniform = markers.slice(0, 25);
  const gap = Math.max(...arc.map((p, i) => Math.hypot(p[0]! - uniform[i]![0]!, p[1]! - uniform[i]![1]!)));
  expect(gap).toBeGreaterThan(10);
  await expect(page.getByTestId("speed-preset")).toHaveValue("accelerate-cruise-decelerate");
  await expect(page.getByTestId("time-display")).toHaveText("0.00 s / 6.00 s");
  await expect(page).toHaveTitle(/Motion lab/);
});

test("scrubbing moves the car along the path with its heading on the tangent", async ({ studio: page }) => {
  await openMotionLab(page);
  const curve = await curvePoints(page);
  const centres: Point[] = [];
  for (const time of [0.8, 2, 3.1, 4.5, 5.4]) {
    await scrubTo(page, time);
    const car = await carPose(page);
    const near = nearestOnPolyline(curve, car.centre);
    expect(near.distance, `car at t = ${time} on the path`).toBeLessThan(1);
    expect(angleBetween(car.direction, near.direction), `heading at t = ${time}`).toBeLessThan(3);
    centres.push(centroid(car.points));
    // The numbers panel reads the same instant.
    await expect(page.getByTestId("motion-time")).toHaveAttribute("data-value", String(time));
  }
  for (let i = 1; i < centres.length; i++) {
    expect(
      Math.hypot(centres[i]![0] - centres[i - 1]![0], centres[i]![1] - centres[i - 1]![1]),
    ).toBeGreaterThan(20);
  }
  // The speed at mid-time is the cruise speed shown by the speed panel.
  await scrubTo(page, 3);
  const cruise = Number(await page.getByTestId("cruise-speed").getAttribute("data-value"));
  const speed = Number(await page.getByTestId("motion-speed").getAttribute("data-value"));
  expect(speed).toBeCloseTo(cruise, 6);
  // v0 = 2 / (t2 - t1 + 1) of the path length per duration.
  const length = Number(await page.getByTestId("motion-length").getAttribute("data-value"));
  expect(cruise).toBeCloseTo(((2 / (0.75 - 0.25 + 1)) * length) / 6, 6);
});

test("at t = duration the car is on the last control point, at t = 0 on the first (within 1 px)", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  const points = await controlPoints(page);
  await scrubTo(page, 6);
  const end = (await carPose(page)).centre;
  expect(Math.hypot(end[0] - points[9]![0], end[1] - points[9]![1])).toBeLessThan(1);
  await expect(page.getByTestId("motion-s")).toHaveAttribute(
    "data-value",
    (await page.getByTestId("motion-length").getAttribute("data-value"))!,
  );
  await scrubTo(page, 0);
  const start = (await carPose(page)).centre;
  expect(Math.hypot(start[0] - points[0]![0], start[1] - points[0]![1])).toBeLessThan(1);
  await expect(page.getByTestId("motion-s")).toHaveAttribute("data-value", "0");
});

test("Play runs the motion in real time and Pause stops it", async ({ studio: page }) => {
  await openMotionLab(page);
  const before = centroid((await carPose(page)).points);
  const play = page.getByTestId("play");
  await play.click();
  await expect(play).toHaveAttribute("aria-pressed", "true");
  await expect(play).toHaveAccessibleName("Pause");
  await expect
    .poll(async () => Number(await page.getByTestId("time-display").getAttribute("data-value")))
    .toBeGreaterThan(0.4);
  await play.click();
  await expect(play).toHaveAttribute("aria-pressed", "false");
  const paused = Number(await page.getByTestId("time-display").getAttribute("data-value"));
  expect(paused).toBeGreaterThan(0.4);
  expect(paused).toBeLessThan(6);
  const after = centroid((await carPose(page)).points);
  expect(Math.hypot(after[0] - before[0], after[1] - before[1])).toBeGreaterThan(0.5);
  // Paused: the time stays (the scrubber agrees).
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", String(paused));
  expect(Number(await page.getByTestId("scrubber").inputValue())).toBeCloseTo(paused, 9);
});

test("the path is edited with the Path lab's editor: drag a control point, the markers and car follow", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  const before = await curvePoints(page);
  const marker = page.locator("circle.arc-length-marker").nth(12);
  const markerBefore = await marker.getAttribute("cx");
  const point = page.locator('circle.control-point[data-index="4"]');
  const box = (await point.boundingBox())!;
  const at: Point = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(at[0], at[1]);
  await page.mouse.down();
  await page.mouse.move(at[0] + 30, at[1] + 40, { steps: 5 });
  await page.mouse.up();
  await expect(page.getByTestId("point-summary")).toContainText("P4 selected");
  expect(await curvePoints(page)).not.toEqual(before);
  expect(await marker.getAttribute("cx")).not.toBe(markerBefore);
  // The parameter panel's curve controls are the Path lab's.
  await expect(page.getByTestId("curve-type")).toHaveValue("catmull-rom");
  await page.getByTestId("alpha-uniform").click();
  await expect(page.getByTestId("alpha-number")).toHaveValue("0");
  // Two undo steps in the Motion lab; the Path lab's history is untouched.
  await page.getByTestId("lab-path").click();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.getByTestId("undo")).toBeDisabled();
  await page.getByTestId("lab-motion").click();
  await page.getByTestId("undo").click();
  await page.getByTestId("undo").click();
  await expect.poll(() => curvePoints(page)).toEqual(before);
  await expect(page.getByTestId("undo")).toBeDisabled();
});

test("marker toggles hide and show each kind of marker", async ({ studio: page }) => {
  await openMotionLab(page);
  await page.getByTestId("show-uniform-markers").uncheck();
  await expect(page.locator("circle.uniform-marker")).toHaveCount(0);
  await expect(page.locator("circle.arc-length-marker")).toHaveCount(25);
  await page.getByTestId("show-arc-length-markers").uncheck();
  await expect(page.locator("circle.arc-length-marker")).toHaveCount(0);
  await page.getByTestId("marker-count-number").fill("10");
  await page.getByTestId("show-uniform-markers").check();
  await expect(page.locator("circle.uniform-marker")).toHaveCount(10);
});

test("a reload restores the Motion lab, its scene and its time; the Path lab keeps its own", async ({
  studio: page,
}) => {
  await openMotionLab(page);
  await page.getByTestId("duration-number").fill("8");
  await page.getByTestId("duration-number").press("Enter");
  await page.getByTestId("speed-preset").selectOption("sine");
  await expect(page.getByTestId("time-display")).toContainText("/ 8.00 s");
  await scrubTo(page, 2.5);
  const car = await carPose(page);
  await page.waitForFunction(() => localStorage.getItem("animlab.scene.v1.motion")?.includes('"sine"'));
  expect(await page.evaluate(() => localStorage.getItem("animlab.studio.lab.v1"))).toBe("motion");
  await page.reload();
  await expect(page.getByTestId("lab-motion")).toHaveAttribute("aria-selected", "true");
  await expect(page.getByTestId("speed-preset")).toHaveValue("sine");
  await expect(page.getByTestId("duration-number")).toHaveValue("8");
  await expect(page.locator("circle.arc-length-marker")).toHaveCount(25);
  await expect(page.getByTestId("status")).toContainText("Restored");
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", "2.5");
  expect((await carPose(page)).points).toEqual(car.points);
  await page.getByTestId("lab-path").click();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await page.reload();
  await expect(page.getByTestId("lab-path")).toHaveAttribute("aria-selected", "true");
  await expect(page.locator("circle.control-point")).toHaveCount(8);
});

test("opening a motion file switches to the Motion lab; a bad one names the JSON path and changes nothing", async ({
  studio: page,
}) => {
  const before = await curvePoints(page);
  const bad = exampleScene("motion-velocity-curve");
  const profile = (bad.motion as { profile: { keys: { t: number; s: number }[]; tension: number } }).profile;
  // Keys 1 and 2 close in time between far neighbours: the (t, s) spline would go back in time.
  profile.keys = [
    { t: 0, s: 0 },
    { t: 0.45, s: 0.5 },
    { t: 0.5, s: 0.55 },
    { t: 1, s: 1 },
  ];
  profile.tension = 0.5;
  await openSceneFile(page, "time-goes-back.json", bad);
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText("time-goes-back.json");
  await expect(status).toContainText("motion.profile.keys[1]");
  await expect(status).toContainText("between keys 1 and 2");
  await expect(page.getByTestId("lab-path")).toHaveAttribute("aria-selected", "true");
  expect(await curvePoints(page)).toEqual(before);

  await openSceneFile(page, "velocity.json", exampleScene("motion-velocity-curve"));
  await expect(page.getByTestId("lab-motion")).toHaveAttribute("aria-selected", "true");
  await expect(page.getByTestId("speed-preset")).toHaveValue("velocity-curve");
  await expect(page.locator("circle.control-point")).toHaveCount(6);
  await expect(page.locator(".speed-key")).toHaveCount(5);
  // Back in the Path lab, its scene is as it was.
  await page.getByTestId("lab-path").click();
  expect(await curvePoints(page)).toEqual(before);
});

test("every control of the Motion lab has an accessible name", async ({ studio: page }) => {
  await openMotionLab(page);
  const unnamed = await page.locator("input, select, button").evaluateAll((controls) =>
    controls
      .filter((c) => (c as HTMLElement).offsetParent !== null && (c as HTMLInputElement).type !== "hidden")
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
