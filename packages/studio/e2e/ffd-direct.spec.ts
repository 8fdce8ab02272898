import type { Page } from "@playwright/test";
import { pixelCentroid, readCanvas } from "./canvasPixels.js";
import { controlPoints, meshBlue, openFfdExample } from "./ffdHelpers.js";
import { expect, savedScene, test } from "./fixtures.js";

type Vec3 = [number, number, number];

/** What the FFD view publishes of the last direct-manipulation drag (canvas data-direct-drag). */
interface DirectDrag {
  vertex: number;
  start: Vec3;
  target: Vec3;
  position: Vec3;
  active: boolean;
  screen: [number, number];
  startScreen: [number, number];
  worldPerPixel: number;
}

/** The mesh's pixels (blue) on the FFD canvas: their count, centroid (CSS pixels) and the PNG data URL. */
async function meshPixels(page: Page): Promise<{ blue: number; cx: number; cy: number; url: string }> {
  const { rgba, width, url, cssPerPixel } = await readCanvas(page.getByTestId("ffd-canvas"));
  const { count, cx, cy } = pixelCentroid(rgba, width, meshBlue);
  return { blue: count, cx: cx * cssPerPixel, cy: cy * cssPerPixel, url };
}

async function directDrag(page: Page): Promise<DirectDrag | null> {
  const text = await page.getByTestId("ffd-canvas").getAttribute("data-direct-drag");
  return text ? (JSON.parse(text) as DirectDrag) : null;
}

const distance3 = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** A number as the panels write it (ui/format.ts formatFixed): a true minus sign, never −0.000. */
function panelFixed(value: number, decimals: number): string {
  const text = value.toFixed(decimals);
  return /^-0\.?0*$/.test(text) ? text.slice(1) : text.replace("-", "\u2212");
}

test("dragging a point of the mesh moves it with the cursor through the lattice (ΔP = B⁺ΔX); undo restores", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  await page.getByTestId("ffd-drag-mode").selectOption("mesh");
  const before = await meshPixels(page);
  const pointsBefore = await controlPoints(page);
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  // A point on the rod: the centroid of its pixels, a little above (the rod is vertical).
  const [x, y] = [box.x + before.cx, box.y + before.cy - 40];
  const [dx, dy] = [60, -25];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 5 });
  // Live while dragging: the lattice already moved before the button is released.
  await expect.poll(async () => (await directDrag(page))?.active).toBe(true);
  await expect
    .poll(async () => (await controlPoints(page)).some((p, i) => p[0] !== pointsBefore[i]![0]))
    .toBe(true);
  await page.mouse.move(x + dx, y + dy, { steps: 5 });
  await page.mouse.up();

  // (a) the picked vertex reached the target: in 3D within a tenth of a pixel's width at its
  // depth, and on screen it moved by the cursor's motion (it moves in the plane facing the camera).
  await expect.poll(async () => (await directDrag(page))?.active).toBe(false);
  await expect(page.getByTestId("undo")).toBeEnabled();
  const drag = (await directDrag(page))!;
  expect(distance3(drag.position, drag.target)).toBeLessThan(0.1 * drag.worldPerPixel);
  expect(distance3(drag.start, drag.target) / drag.worldPerPixel).toBeCloseTo(Math.hypot(dx, dy), -1);
  expect(Math.abs(drag.screen[0] - (drag.startScreen[0] + dx))).toBeLessThan(1);
  expect(Math.abs(drag.screen[1] - (drag.startScreen[1] + dy))).toBeLessThan(1);
  // The Explain panel explains the dragged vertex, at its new position.
  await expect(page.getByTestId("ffd-vertex")).toHaveText(`vertex ${drag.vertex}`);
  await expect(page.getByTestId("ffd-vertex-position")).toHaveText(
    `X′ = (${drag.position.map((v) => panelFixed(v, 4)).join(", ")})`,
  );

  // (b) the lattice moved: the control points that weigh on the vertex, on screen.
  const pointsAfter = await controlPoints(page);
  const moved = pointsAfter.filter(
    (p, i) => Math.hypot(p[0] - pointsBefore[i]![0], p[1] - pointsBefore[i]![1]) > 1,
  );
  expect(moved.length).toBeGreaterThan(1);
  // (c) the picture changed.
  const after = await meshPixels(page);
  expect(after.url).not.toBe(before.url);
  expect(Math.abs(after.cx - before.cx)).toBeGreaterThan(1);

  // Stored like a gizmo drag: one keyframe at t = 0 holding every control point's change.
  const scene = (await savedScene(page)) as {
    animation: { keyframes: { time: number; moves: { point: number[]; offset: number[] }[] }[] };
  };
  expect(scene.animation.keyframes).toHaveLength(1);
  // (Bernstein weights are all > 0 inside: every one of the 45 points changes, most visibly.)
  expect(scene.animation.keyframes[0]!.moves).toHaveLength(45);

  // One undo step restores the lattice and the mesh.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("ffd-bounds")).toHaveText(bounds!);
  await expect.poll(async () => controlPoints(page)).toEqual(pointsBefore);
});

test("off the mesh a press orbits; Alt+drag moves a mesh point in control-point mode", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  const before = await meshPixels(page);
  const pointsBefore = await controlPoints(page);
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  await page.keyboard.down("Alt");
  await page.mouse.move(box.x + before.cx, box.y + before.cy);
  await page.mouse.down();
  await page.mouse.move(box.x + before.cx - 40, box.y + before.cy, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up("Alt");
  await expect(page.getByTestId("undo")).toBeEnabled();
  const drag = (await directDrag(page))!;
  expect(distance3(drag.position, drag.target)).toBeLessThan(0.1 * drag.worldPerPixel);
  expect(Math.abs(drag.screen[0] - (drag.startScreen[0] - 40))).toBeLessThan(1);
  // Undo, then a press far from the mesh in mesh mode orbits the camera (the lattice stays).
  await page.getByTestId("undo").click();
  await expect.poll(async () => controlPoints(page)).toEqual(pointsBefore);
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  await page.getByTestId("ffd-drag-mode").selectOption("mesh");
  await page.mouse.move(box.x + 20, box.y + 20);
  await page.mouse.down();
  await page.mouse.move(box.x + 120, box.y + 20, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => controlPoints(page)).not.toEqual(pointsBefore);
  await expect(page.getByTestId("ffd-bounds")).toHaveText(bounds!);
});

test("mid-animation, where the twist and bend act, the dragged point stays where it was dropped", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  await page.getByTestId("ffd-time").fill("2");
  await expect.poll(async () => page.getByTestId("ffd-bounds").textContent()).not.toBe(bounds);
  await page.getByTestId("ffd-drag-mode").selectOption("mesh");
  const before = await meshPixels(page);
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  const [x, y] = [box.x + before.cx, box.y + before.cy];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 30, y + 20, { steps: 6 });
  await page.mouse.up();
  await expect(page.getByTestId("undo")).toBeEnabled();
  await expect.poll(async () => (await directDrag(page))?.active).toBe(false);
  // After the store round trip (offsets before the deformers, solved by core) the vertex is on
  // its target: within a tenth of a pixel, and moved on screen by the cursor's motion.
  const drag = (await directDrag(page))!;
  expect(distance3(drag.position, drag.target)).toBeLessThan(0.1 * drag.worldPerPixel);
  expect(Math.abs(drag.screen[0] - (drag.startScreen[0] + 30))).toBeLessThan(1);
  expect(Math.abs(drag.screen[1] - (drag.startScreen[1] + 20))).toBeLessThan(1);
  await expect(page.getByTestId("ffd-time-readout")).toContainText("t = 2.00 s");
});
