import type { Page } from "@playwright/test";
import {
  buildSceneMotion,
  type MotionScene,
  type PlotFrame,
  parseSceneOfKind,
  plotDataX,
  plotPixelX,
  plotPixelY,
} from "../../core/src/index.js";
import { formatFixed, formatNumber } from "../src/ui/format.js";
import { exampleScene, expect, type Point, test } from "./fixtures.js";
import { openMotionLab } from "./motionHelpers.js";

/** core's build of an example motion scene: the values the studio's plots must show. */
function coreMotion(id: string) {
  return buildSceneMotion(parseSceneOfKind(exampleScene(id), "motion") as MotionScene);
}

/** A plot's frame as it is on screen (its data rectangle in the SVG's pixels and its x range). */
async function plotOnPage(page: Page, testId: string): Promise<{ frame: PlotFrame; box: Point }> {
  const svg = page.getByTestId(testId);
  await svg.scrollIntoViewIfNeeded();
  const data = await svg.evaluate((node) => ({ ...(node as SVGSVGElement).dataset }));
  const box = await svg.boundingBox();
  if (!box) throw new Error(`${testId} not visible`);
  const frame: PlotFrame = {
    plot: {
      left: Number(data.plotLeft),
      right: Number(data.plotRight),
      top: Number(data.plotTop),
      bottom: Number(data.plotBottom),
    },
    xRange: { min: Number(data.xMin), max: Number(data.xMax), step: 1 },
    yRange: { min: Number(data.yMin), max: Number(data.yMax), step: 1 },
  };
  return { frame, box: [box.x, box.y] };
}

/** Page coordinates of data x on a plot, at the middle of its height. */
function pageAt(plot: { frame: PlotFrame; box: Point }, x: number): Point {
  const { frame, box } = plot;
  return [box[0] + plotPixelX(frame, x), box[1] + (frame.plot.top + frame.plot.bottom) / 2];
}

async function readout(page: Page, key: string): Promise<{ text: string; value: number }> {
  const span = page.getByTestId(`plot-readout-${key}`);
  return {
    text: (await span.getAttribute("data-text"))!,
    value: Number(await span.getAttribute("data-value")),
  };
}

async function clockTime(page: Page): Promise<number> {
  return Number(await page.getByTestId("time-display").getAttribute("data-value"));
}

const SIZES = [
  [390, 844],
  [1024, 768],
  [1440, 900],
] as const;

for (const [width, height] of SIZES) {
  test(`at ${width}×${height} every control of the Motion stage can be scrolled into view and is not covered`, async ({
    studio: page,
  }) => {
    await page.setViewportSize({ width, height });
    await openMotionLab(page);
    for (const example of ["motion-car-road", "motion-velocity-curve"]) {
      await page.getByTestId("examples").selectOption(example);
      if (example === "motion-velocity-curve") {
        await expect(page.locator(".speed-key")).toHaveCount(5);
        // A selected key enables its t / s fields and Delete key.
        await page.getByTestId("speed-key-2").click();
        await expect(page.getByTestId("speed-key-2")).toHaveClass(/selected/);
      }
      const controls = page
        .getByTestId("motion-stage")
        .locator("input, select, button, [role='separator'], svg.motion-plot-svg, svg.speed-editor");
      const count = await controls.count();
      expect(count).toBeGreaterThan(12);
      const problems: string[] = [];
      for (let i = 0; i < count; i++) {
        const control = controls.nth(i);
        const problem = await control.evaluate((node) => {
          const element = node as HTMLElement;
          if (element.getClientRects().length === 0) return null; // hidden for this profile
          element.scrollIntoView({ block: "center", inline: "center" });
          const box = element.getBoundingClientRect();
          const x = box.left + box.width / 2;
          const y = box.top + box.height / 2;
          if (x < 0 || y < 0 || x > innerWidth || y > innerHeight)
            return `${element.outerHTML.slice(0, 90)}: centre off screen`;
          const hit = document.elementFromPoint(x, y);
          return hit === element || element.contains(hit)
            ? null
            : `${element.outerHTML.slice(0, 90)} is covered by ${hit?.outerHTML.slice(0, 90)}`;
        });
        if (problem) problems.push(problem);
      }
      expect(problems, example).toEqual([]);
    }
    // The key fields of a velocity curve are among them, and reachable.
    await expect(page.getByTestId("key-t")).toBeEnabled();
    // Nothing in the stage makes the page scroll sideways.
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(width);
  });
}

test("hovering v(t) shows the crosshair on s, v and a with core's values at that time", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const { motion } = coreMotion("motion-car-road");
  const plot = await plotOnPage(page, "plot-v");
  for (const target of [0.7, 2.2, 5.1]) {
    const [x, y] = pageAt(plot, target);
    await page.mouse.move(x, y);
    const crosshair = page.getByTestId("plot-v-crosshair");
    await expect(crosshair).toHaveAttribute("visibility", "visible");
    const t = (await readout(page, "t")).value;
    // The time under the pointer, through core's inverse map of the drawn plot.
    expect(t).toBeCloseTo(plotDataX(plot.frame, x - plot.box[0]), 5);
    expect(Math.abs(t - target)).toBeLessThan(0.05);
    // The crosshair's vertical line is under the pointer (within a pixel).
    const line = crosshair.locator("line").first();
    expect(Math.abs(Number(await line.getAttribute("x1")) + plot.box[0] - x)).toBeLessThanOrEqual(1);
    const at = motion.kinematicsAt(t);
    expect((await readout(page, "t")).text).toBe(formatFixed(at.time, 3));
    expect((await readout(page, "s")).text).toBe(formatNumber(at.s, 2));
    expect((await readout(page, "v")).text).toBe(formatNumber(at.speed, 2));
    expect((await readout(page, "a")).text).toBe(formatNumber(at.acceleration, 2));
    // Each plot's crosshair sits at that value; its label says it.
    for (const [name, value] of [
      ["s", at.s],
      ["v", at.speed],
      ["a", at.acceleration],
    ] as const) {
      const cross = page.getByTestId(`plot-${name}-crosshair`);
      await expect(cross).toHaveAttribute("visibility", "visible");
      expect(Number(await cross.getAttribute("data-y"))).toBe(value);
      await expect(cross.locator("text")).toHaveText(`${name} = ${formatNumber(value, 2)}`);
    }
  }
  const data = await page.getByTestId("plot-v").evaluate((node) => ({ ...(node as SVGSVGElement).dataset }));
  expect(Number(data.plotBottom)).toBeGreaterThan(Number(data.plotTop) + 60); // large enough to read
  await page.mouse.move(5, 5);
  await expect(page.getByTestId("plot-v-crosshair")).toHaveAttribute("visibility", "hidden");
  await expect(page.getByTestId("plot-readout")).toHaveAttribute("data-active", "false");
});

test("the crosshair's dot lies on the plotted curve", async ({ studio: page }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const plot = await plotOnPage(page, "plot-s");
  const [x, y] = pageAt(plot, 3.3);
  await page.mouse.move(x, y);
  const dot = page.getByTestId("plot-s-crosshair").locator("circle");
  const cx = Number(await dot.getAttribute("cx"));
  const cy = Number(await dot.getAttribute("cy"));
  const curve = (await page
    .locator('[data-testid="plot-s"] polyline.curve[data-tag="s"]')
    .getAttribute("points"))!
    .split(" ")
    .map((pair) => pair.split(",").map(Number) as Point);
  const nearest = Math.min(...curve.map(([px, py]) => Math.hypot(px - cx, py - cy)));
  expect(nearest).toBeLessThan(2);
  // Exactly where core's map of the plot puts the readout's (t, s).
  const t = (await readout(page, "t")).value;
  const s = (await readout(page, "s")).value;
  expect(cx).toBeCloseTo(plotPixelX(plot.frame, t), 1);
  expect(cy).toBeCloseTo(plotPixelY(plot.frame, s), 1);
});

test("hovering A(u) shows U, its segment and u, and core's A(U)", async ({ studio: page }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const { curve, arc } = coreMotion("motion-car-road");
  const plot = await plotOnPage(page, "motion-au-plot");
  const [x, y] = pageAt(plot, 4.4);
  await page.mouse.move(x, y);
  const U = (await readout(page, "U")).value;
  expect(Math.abs(U - 4.4)).toBeLessThan(0.05);
  const location = { segment: 0, u: 0 };
  curve.locate(U, location);
  expect((await readout(page, "segment")).value).toBe(location.segment);
  expect((await readout(page, "u")).text).toBe(formatFixed(location.u, 3));
  expect((await readout(page, "A")).text).toBe(
    formatNumber(arc.arcLengthAt(location.segment, location.u), 2),
  );
});

test("clicking a plot seeks the clock to that time (within one frame); dragging seeks continuously", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const frame = 1 / 30; // the car road's fps
  for (const name of ["plot-s", "plot-a"]) {
    const plot = await plotOnPage(page, name);
    for (const target of [1.25, 4.6]) {
      const [x, y] = pageAt(plot, target);
      await page.mouse.click(x, y);
      await expect.poll(() => clockTime(page).then((t) => Math.abs(t - target))).toBeLessThanOrEqual(frame);
      await expect(page.getByTestId("time-display")).toHaveText(
        `${formatFixed(await clockTime(page), 2)} s / 6.00 s`,
      );
      // The plots' time cursors follow the clock.
      const cursor = page.getByTestId(`${name}-cursor`);
      expect(Math.abs(Number(await cursor.getAttribute("data-x")) - target)).toBeLessThanOrEqual(frame);
    }
  }
  // A drag: the time follows the pointer at every step, in order, and ends under it.
  const plot = await plotOnPage(page, "plot-v");
  const from = pageAt(plot, 0.5);
  const to = pageAt(plot, 5.5);
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  const seen: number[] = [];
  for (let k = 1; k <= 5; k++) {
    const target = 0.5 + k;
    const at = pageAt(plot, target);
    await page.mouse.move(at[0], at[1], { steps: 2 });
    await expect.poll(() => clockTime(page).then((t) => Math.abs(t - target))).toBeLessThanOrEqual(frame);
    seen.push(await clockTime(page));
  }
  await page.mouse.up();
  for (let k = 1; k < seen.length; k++) expect(seen[k]!).toBeGreaterThan(seen[k - 1]!);
  expect(Math.abs((await clockTime(page)) - 5.5)).toBeLessThanOrEqual(frame);
  expect(to[0]).toBeGreaterThan(from[0]);
  await expect(page.getByTestId("play")).toHaveAttribute("aria-pressed", "false");
});

test("the plots area can be enlarged and resized; both are remembered after a reload", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const dock = page.getByTestId("plots-dock");
  const plotHeight = async () => (await page.getByTestId("plot-v").boundingBox())!.height;
  const before = await plotHeight();
  await page.getByTestId("plots-enlarge").click();
  await expect(page.getByTestId("plots-enlarge")).toHaveAttribute("aria-pressed", "true");
  await expect.poll(plotHeight).toBeGreaterThan(before + 60);
  // The view keeps a useful share of the stage.
  expect((await page.getByTestId("view-host").boundingBox())!.height).toBeGreaterThan(200);
  await page.reload();
  await openMotionLab(page);
  await expect(page.getByTestId("plots-enlarge")).toHaveAttribute("aria-pressed", "true");
  await page.getByTestId("plots-enlarge").click();
  await expect(page.getByTestId("plots-enlarge")).toHaveAttribute("aria-pressed", "false");

  // Drag the handle 80 px up: the dock grows by 80 px.
  const start = (await dock.boundingBox())!.height;
  const handle = (await page.getByTestId("plots-dock-handle").boundingBox())!;
  const hx = handle.x + handle.width / 2;
  const hy = handle.y + handle.height / 2;
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  await page.mouse.move(hx, hy - 80, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => (await dock.boundingBox())!.height).toBeCloseTo(start + 80, 0);
  // The keyboard moves it too.
  await page.getByTestId("plots-dock-handle").focus();
  await page.keyboard.press("ArrowDown");
  await expect.poll(async () => (await dock.boundingBox())!.height).toBeCloseTo(start + 56, 0);
  await page.reload();
  await openMotionLab(page);
  await expect.poll(async () => (await dock.boundingBox())!.height).toBeCloseTo(start + 56, 0);
});
