import { buildSceneMorph, type MorphScene, parseSceneOfKind } from "@animlab/core";
import type { Page } from "@playwright/test";
import { decodeGif, distinctFrames } from "../../../scripts/test/media.js";
import {
  expect,
  exportAnimation,
  openAnimationDialog,
  type Point,
  parsePoints,
  savedScene,
  setAnimationSettings,
  setRange,
  test,
} from "./fixtures.js";

// The Morph lab's drawing tools end to end, from a blank canvas: two outlines drawn with the
// pen (the second as a new keyframe), the morph between them (the in-between at t = 0.5 is
// core's, vertex for vertex), feature points marked on both keyframes for the feature-point +
// spline method (with its message while they are missing), a GIF exported through "Export
// animation…" and decoded; then the keyframes on the timeline: duplicate, retime by dragging a
// mark, move, delete, a blank keyframe drawn freehand, Escape.

const view = (page: Page) => page.getByTestId("morph-view");

async function openMorphLab(page: Page): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
}

/** The view's drawing size (its viewBox). */
async function drawingSize(page: Page): Promise<[number, number]> {
  const box = (await view(page).getAttribute("viewBox"))!.split(/\s+/).map(Number);
  return [box[2]!, box[3]!];
}

/** Page coordinates of a drawing position of the Morph view. */
async function pageAt(page: Page, point: Point): Promise<Point> {
  return view(page).evaluate((svg, [x, y]) => {
    const p = new DOMPoint(x, y).matrixTransform((svg as SVGSVGElement).getScreenCTM()!);
    return [p.x, p.y] as Point;
  }, point);
}

async function clickAt(page: Page, point: Point): Promise<void> {
  const [x, y] = await pageAt(page, point);
  await page.mouse.click(x, y);
}

async function outline(page: Page, tag: string): Promise<Point[]> {
  const shape = view(page).locator(`.curve[data-tag="${tag}"]`);
  await expect(shape).toHaveCount(1);
  return parsePoints(await shape.getAttribute("points"));
}

/** The view transform (scale, offsets) that maps `scene` points onto `drawn` ones (two of them suffice). */
function transformFrom(scene: Point[], drawn: Point[]) {
  const scale = (drawn[1]![0] - drawn[0]![0]) / (scene[1]![0] - scene[0]![0]);
  return {
    scale,
    offsetX: drawn[0]![0] - scale * scene[0]![0],
    offsetY: drawn[0]![1] + scale * scene[0]![1],
  };
}

function expectClose(shown: Point[], expected: Point[], tolerance: number): void {
  expect(shown).toHaveLength(expected.length);
  shown.forEach((p, i) => {
    expect(Math.abs(p[0] - expected[i]![0]), `x of ${i}`).toBeLessThanOrEqual(tolerance);
    expect(Math.abs(p[1] - expected[i]![1]), `y of ${i}`).toBeLessThanOrEqual(tolerance);
  });
}

/** Core's in-between of the saved scene at `time`, in the view's coordinates. */
function coreFrame(scene: MorphScene, time: number, transform: ReturnType<typeof transformFrom>): Point[] {
  const flat = buildSceneMorph(parseSceneOfKind(scene, "morph")).frameAt(time).points;
  const points: Point[] = [];
  for (let i = 0; i < flat.length; i += 2)
    points.push([
      transform.offsetX + transform.scale * flat[i]!,
      transform.offsetY - transform.scale * flat[i + 1]!,
    ]);
  return points;
}

test("from a blank canvas: two pen outlines, their morph, feature points, feature-spline and a GIF", async ({
  studio: page,
}) => {
  test.setTimeout(180_000);
  await openMorphLab(page);
  await page.getByTestId("morph-new").click();
  await expect(view(page)).toHaveAttribute("data-draft", "scene");
  await expect(view(page)).toHaveAttribute("data-tool", "pen");
  await expect(view(page).locator(".curve")).toHaveCount(0);
  await expect(view(page).locator("circle.control-point")).toHaveCount(0);
  await expect(page.getByTestId("morph-main-title")).toContainText("draw keyframe 1");

  const [w, h] = await drawingSize(page);
  const square: Point[] = [
    [0.2 * w, 0.3 * h],
    [0.4 * w, 0.3 * h],
    [0.4 * w, 0.6 * h],
    [0.2 * w, 0.6 * h],
  ];
  const diamond: Point[] = [
    [0.7 * w, 0.25 * h],
    [0.8 * w, 0.45 * h],
    [0.7 * w, 0.65 * h],
    [0.6 * w, 0.45 * h],
  ];
  // Keyframe 1: four clicks, then a click on the first point closes it.
  for (const p of square) await clickAt(page, p);
  await expect(view(page).locator("circle.phantom-point")).toHaveCount(4);
  await clickAt(page, square[0]!);
  await expect(view(page).locator('polygon.control-polygon[data-tag="draft 0"]')).toHaveCount(1);
  await expect(view(page).locator("circle.phantom-point")).toHaveCount(0);
  await expect(page.getByTestId("morph-main-title")).toContainText("draw keyframe 2");

  // Keyframe 2, as a new keyframe: four clicks and Enter.
  await page.getByTestId("morph-key-new").click();
  await expect(page.getByTestId("status")).toContainText("draw keyframe 2");
  for (const p of diamond) await clickAt(page, p);
  await page.keyboard.press("Enter");
  await expect(view(page)).toHaveAttribute("data-draft", "none");
  await expect(view(page).locator('polygon.curve[data-tag="keyframe 0"]')).toHaveCount(1);
  await expect(view(page).locator('polygon.curve[data-tag="keyframe 1"]')).toHaveCount(1);
  // M = 9: 8 in-betweens between the two drawn outlines; two marks on the timeline.
  await expect(view(page).locator('polygon.curve[data-tag^="t = "]')).toHaveCount(8);
  await expect(page.locator(".morph-key-mark")).toHaveCount(2);
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", "1");

  // The outlines are where the pen put them, and the saved scene holds them.
  const saved = await savedScene<MorphScene>(page);
  expect(saved.keyframes.map((k) => k.time)).toEqual([0, 1]);
  expect(saved.keyframes.map((k) => k.shape.points.length)).toEqual([4, 4]);
  expect(saved.closed).toBe(true);
  expectClose(await outline(page, "keyframe 0"), square, 0.5);
  expectClose(await outline(page, "keyframe 1"), diamond, 0.5);
  const transform = transformFrom(
    saved.keyframes[0]!.shape.points as Point[],
    await outline(page, "keyframe 0"),
  );

  // The in-between at t = 0.5 is core's (vector method), to the SVG's 0.001 px.
  await setRange(page.getByTestId("scrubber"), [0.5]);
  await expect(page.getByTestId("morph-at-time")).toBeChecked();
  expectClose(await outline(page, "t = 0.5"), coreFrame(saved, 0.5, transform), 2e-3);

  // Feature-spline with no feature points: a message saying what to do, the keyframes only.
  await page.getByTestId("morph-method").selectOption("feature-spline");
  const notice = page.getByTestId("morph-feature-notice");
  await expect(notice).toBeVisible();
  await expect(notice).toContainText("none are marked");
  await expect(notice).toContainText("Feature points tool");
  await expect(page.getByTestId("morph-explain-feature-notice")).toBeVisible();
  await expect(page.getByTestId("morph-main-title")).toContainText("mark feature points");
  await expect(view(page).locator('.curve[data-tag^="t = "]')).toHaveCount(0);

  // Mark all four points of keyframe 2 (edited now), then of keyframe 1 (chosen by its mark).
  await page.getByTestId("morph-tool-features").click();
  await expect(view(page)).toHaveAttribute("data-keyframe", "1");
  for (const index of [0, 1, 2])
    await view(page).locator(`circle.control-point[data-index="${index}"]`).click();
  await expect(view(page).locator('polygon.highlight[data-tag^="feature 1 "]')).toHaveCount(3);
  await expect(notice).toContainText("mark more on keyframe 1");
  await view(page).locator('circle.control-point[data-index="3"]').click();
  await page.getByTestId("morph-key-mark-0").click();
  await expect(view(page)).toHaveAttribute("data-keyframe", "0");
  for (const index of [0, 1, 2, 3])
    await view(page).locator(`circle.control-point[data-index="${index}"]`).click();
  await expect(notice).toBeHidden();
  await expect(view(page).locator('polygon.highlight[data-tag^="feature 0 "]')).toHaveCount(4);
  await expect(view(page).locator('polygon.highlight[data-tag^="feature 1 "]')).toHaveCount(4);
  await expect(view(page).locator("text.label")).toHaveText(["1", "2", "3", "4", "1", "2", "3", "4"]);

  // One undo takes back one mark: the counts differ (3 against 4) and the message says so.
  await page.getByTestId("undo").click();
  await expect(notice).toContainText("keyframe 1 has 3, keyframe 2 has 4");
  await page.getByTestId("redo").click();
  await expect(notice).toBeHidden();

  // Now the feature-spline in-between at t = 0.5 is core's: a closed Cardinal spline through
  // the 4 interpolated feature points (grain 12: 48 samples).
  // (Choosing keyframe 1 by its mark moved the playhead to its time.)
  await setRange(page.getByTestId("scrubber"), [0.5]);
  const featured = await savedScene<MorphScene>(page);
  expect(featured.morph.method).toBe("feature-spline");
  expect(featured.keyframes.map((k) => k.shape.features)).toEqual([
    [0, 1, 2, 3],
    [0, 1, 2, 3],
  ]);
  const spline = await outline(page, "t = 0.5");
  expect(spline).toHaveLength(48);
  expectClose(spline, coreFrame(featured, 0.5, transform), 2e-3);

  // The GIF: 11 frames at 10 fps over 1 s, pictures that change from frame to frame.
  await openAnimationDialog(page, "morph");
  await setAnimationSettings(page, {
    format: "gif",
    fps: 10,
    duration: 1,
    width: 240,
    height: 160,
    loop: false,
  });
  const gif = decodeGif((await exportAnimation(page)).bytes);
  expect([gif.width, gif.height]).toEqual([240, 160]);
  expect(gif.frames).toHaveLength(11);
  expect(distinctFrames(gif.frames)).toBeGreaterThan(5);
  const first = gif.frames[0]!;
  const last = gif.frames[10]!;
  let differing = 0;
  for (let i = 0; i < first.length; i += 4)
    if (first[i] !== last[i] || first[i + 1] !== last[i + 1] || first[i + 2] !== last[i + 2]) differing++;
  expect(differing).toBeGreaterThan(200);
  await page.keyboard.press("Escape");

  // Autosaved: a reload brings back the drawn scene with its feature points.
  await page.reload();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await expect(page.getByTestId("morph-method")).toHaveValue("feature-spline");
  await expect(view(page).locator('polygon.highlight[data-tag^="feature 1 "]')).toHaveCount(4);
  await expect(notice).toBeHidden();
});

test("keyframes on the timeline: duplicate, retime by dragging a mark, move, delete, a freehand keyframe", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await openMorphLab(page);
  await page.getByTestId("examples").selectOption("morph-rectangles");
  await expect(page.locator(".morph-key-mark")).toHaveCount(2);
  const start = await outline(page, "keyframe 0");

  // Duplicate keyframe 1 at the timeline's time (0.5).
  await setRange(page.getByTestId("scrubber"), [0.5]);
  await page.getByTestId("morph-key-duplicate").click();
  await expect(page.locator(".morph-key-mark")).toHaveCount(3);
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", "0.5");
  await expect(view(page)).toHaveAttribute("data-keyframe", "1");
  await expect(page.getByTestId("morph-key-time")).toHaveValue("0.5");

  // Drag its mark to a quarter of the timeline: one undo step.
  const marks = (await page.getByTestId("morph-key-marks").boundingBox())!;
  const mark = (await page.getByTestId("morph-key-mark-1").boundingBox())!;
  await page.mouse.move(mark.x + mark.width / 2, mark.y + mark.height / 2);
  await page.mouse.down();
  const target = marks.x + 8 + (marks.width - 16) * 0.25;
  await page.mouse.move(target, mark.y + mark.height / 2, { steps: 8 });
  await page.mouse.up();
  const markTime = async () => Number(await page.getByTestId("morph-key-mark-1").getAttribute("data-time"));
  await expect.poll(async () => Math.abs((await markTime()) - 0.25)).toBeLessThan(0.01);
  const dragged = await markTime();
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", "0.5");
  await page.getByTestId("redo").click();
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", String(dragged));
  // → on the focused mark: one frame (1/24 s) later, one undo step; the playhead stays.
  await page.getByTestId("morph-key-mark-1").focus();
  await page.keyboard.press("ArrowRight");
  const nudged = Number((Math.round((dragged + 1 / 24) / 0.001) * 0.001).toFixed(3));
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", String(nudged));
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", "0.5");
  await page.keyboard.press("Control+z");
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", String(dragged));

  // Move the copy one place later: the times stay, the outlines swap; the last is the copy.
  await page.getByTestId("morph-at-time").uncheck();
  const end = await outline(page, "keyframe 2");
  await page.getByTestId("morph-key-later").click();
  await expect(view(page)).toHaveAttribute("data-keyframe", "2");
  await expect.poll(() => outline(page, "keyframe 2")).toEqual(start);
  expect(await outline(page, "keyframe 1")).toEqual(end);
  await page.getByTestId("morph-key-earlier").click();
  await expect(view(page)).toHaveAttribute("data-keyframe", "1");
  await expect.poll(() => outline(page, "keyframe 2")).toEqual(end);

  // Delete the copy; then two are left and Delete is disabled.
  await page.getByTestId("morph-key-delete").click();
  await expect(page.locator(".morph-key-mark")).toHaveCount(2);
  await expect(page.getByTestId("morph-key-mark-1")).toHaveAttribute("data-time", "1");
  await expect(page.getByTestId("morph-key-delete")).toBeDisabled();

  // A blank keyframe, cancelled with Escape (the pen's points first, then the keyframe).
  await setRange(page.getByTestId("scrubber"), [0.5]);
  await page.getByTestId("morph-key-new").click();
  await expect(view(page)).toHaveAttribute("data-draft", "keyframe");
  const [w, h] = await drawingSize(page);
  await clickAt(page, [0.3 * w, 0.3 * h]);
  await clickAt(page, [0.4 * w, 0.3 * h]);
  await page.keyboard.press("Escape");
  await expect(view(page).locator("circle.phantom-point")).toHaveCount(0);
  await expect(view(page)).toHaveAttribute("data-draft", "keyframe");
  await page.keyboard.press("Escape");
  await expect(view(page)).toHaveAttribute("data-draft", "none");
  await expect(page.locator(".morph-key-mark")).toHaveCount(2);

  // A blank keyframe drawn freehand: a circle simplified to at most 8 points.
  await page.getByTestId("morph-key-new").click();
  await page.getByTestId("morph-tool-freehand").click();
  await page.getByTestId("morph-freehand-budget").fill("8");
  const centre = await pageAt(page, [0.5 * w, 0.5 * h]);
  const pxPerUnit = await view(page).evaluate((svg) => (svg as SVGSVGElement).getScreenCTM()!.a);
  await page.mouse.move(centre[0] + 60, centre[1]);
  await page.mouse.down();
  for (let i = 1; i <= 48; i++) {
    const a = (2 * Math.PI * i) / 48;
    await page.mouse.move(centre[0] + 60 * Math.cos(a), centre[1] + 60 * Math.sin(a));
  }
  await page.mouse.up();
  await expect(page.locator(".morph-key-mark")).toHaveCount(3);
  await expect(page.getByTestId("status")).toContainText("correspondence switched to automatic");
  const scene = await savedScene<MorphScene>(page);
  expect(scene.keyframes.map((k) => k.time)).toEqual([0, 0.5, 1]);
  expect(scene.keyframes[1]!.shape.points.length).toBeLessThanOrEqual(8);
  expect(scene.keyframes[1]!.shape.points.length).toBeGreaterThanOrEqual(6);
  expect(scene.morph.correspondence.mode).toBe("auto");
  // Every kept point lies on the drawn circle (radius 60 px on screen when drawn), in drawing units.
  const kept = await view(page)
    .locator("circle.control-point")
    .evaluateAll((circles) =>
      circles.map((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]),
    );
  expect(kept.length).toBe(scene.keyframes[1]!.shape.points.length);
  for (const [x, y] of kept)
    expect(Math.abs(Math.hypot(x! - 0.5 * w, y! - 0.5 * h) - 60 / pxPerUnit)).toBeLessThan(1.5 / pxPerUnit);
});
