import { execFileSync } from "node:child_process";
import { readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import type { Page } from "@playwright/test";
import { type CanvasImage, readCanvas } from "./canvasPixels.js";
import { controlPoints, openFfdExample } from "./ffdHelpers.js";
import { expect, openSceneFile, test } from "./fixtures.js";

// Issue 15, selection and lattice placement in the FFD lab: box select (Ctrl+drag, B then drag,
// Shift adds) picks the control points inside the rectangle, drawn in the selection orange;
// G, R, S with X/Y/Z and typed numbers move, turn and scale the selection about its centre and
// the lattice box about its own, one undo step each, Escape restoring the scene exactly; the
// Lattice box fields shear it. Every saved file is validated by `animlab validate`, and
// `animlab sample` gives the studio's lattice and vertices to 1e-9.

const root = resolve(import.meta.dirname, "../../..");
const cli = join(root, "packages/cli/dist/bin.js");

test.use({ viewport: { width: 1440, height: 900 } });

type Vec3 = [number, number, number];
type Rgb = [number, number, number];
const SELECTION_ORANGE: Rgb = [0xff, 0x8c, 0x1a];
/** RGB distance within which a pixel is the colour (the spheres are unlit: exact inside). */
const CLOSE = 12;

interface SavedFfd {
  lattice: { divisions: Vec3; fit?: unknown; frame?: { origin: Vec3; s: Vec3; t: Vec3; u: Vec3 } };
  animation: { keyframes: { time: number; moves: { point: Vec3; offset: Vec3 }[] }[] };
}

interface Shown {
  time: number;
  shown: number[];
  exact: number[];
}

interface Frame {
  origin: Vec3;
  s: Vec3;
  t: Vec3;
  u: Vec3;
}

/** A small scene: a cylinder in a fitted 3 × 3 × 3 lattice, nothing animated yet. */
const SCENE = {
  version: 2,
  kind: "ffd",
  title: "Selection and placement",
  mesh: { type: "builtin", name: "cylinder", resolution: 24 },
  lattice: { divisions: [2, 2, 2], fit: { margin: 0.05 } },
  animation: { duration: 1, fps: 4 },
  display: { showLattice: true, camera: { azimuth: 35, elevation: 20, distance: 2.6 } },
};

/** [i, j, k] of a flat index of the 3 × 3 × 3 lattice: ((i (m + 1)) + j)(n + 1) + k. */
function ijk(index: number): Vec3 {
  return [Math.floor(index / 9), Math.floor(index / 3) % 3, index % 3];
}

async function openScene(page: Page): Promise<void> {
  await page.getByTestId("lab-ffd").click();
  await openFfdExample(page, "ffd-twisting-rod");
  await openSceneFile(page, "selection.json", SCENE);
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 3 x 3 = 27 control points");
  const dismiss = page.getByTestId("first-step-dismiss");
  if (await dismiss.isVisible()) await dismiss.click();
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await stillPoints(page);
}

/** Waits until the drawn control points hold still (the canvas has its size), and returns them. */
async function stillPoints(page: Page): Promise<[number, number][]> {
  let last = "";
  await expect
    .poll(async () => {
      const now = JSON.stringify([
        await page.getByTestId("ffd-canvas").boundingBox(),
        await controlPoints(page),
      ]);
      const still = now === last;
      last = now;
      return still;
    })
    .toBe(true);
  return controlPoints(page);
}

/** The studio's vertices (ffdTestHooks) once no deformation step is out. */
async function shownPositions(page: Page): Promise<Shown> {
  const canvas = page.getByTestId("ffd-canvas");
  await expect
    .poll(() =>
      canvas.evaluate(
        (node) => !(node as unknown as { ffdTestHooks: { pending(): boolean } }).ffdTestHooks.pending(),
      ),
    )
    .toBe(true);
  return canvas.evaluate((node) =>
    (node as unknown as { ffdTestHooks: { shownPositions(): Shown } }).ffdTestHooks.shownPositions(),
  );
}

async function shownLattice(page: Page): Promise<Frame> {
  return JSON.parse((await page.getByTestId("ffd-canvas").getAttribute("data-lattice"))!) as Frame;
}

async function canvasPoint(page: Page, [x, y]: [number, number]): Promise<[number, number]> {
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  return [box.x + x, box.y + y];
}

/** Pixels of `colour` within `radius` CSS px (a square) of canvas point (x, y). */
function pixelsNear(image: CanvasImage, [x, y]: [number, number], radius: number, colour: Rgb): number {
  const cx = Math.round(x / image.cssPerPixel);
  const cy = Math.round(y / image.cssPerPixel);
  const r = Math.round(radius / image.cssPerPixel);
  let count = 0;
  for (let py = Math.max(0, cy - r); py <= Math.min(image.height - 1, cy + r); py++)
    for (let px = Math.max(0, cx - r); px <= Math.min(image.width - 1, cx + r); px++) {
      const i = 4 * (py * image.width + px);
      const d = Math.hypot(
        image.rgba[i]! - colour[0],
        image.rgba[i + 1]! - colour[1],
        image.rgba[i + 2]! - colour[2],
      );
      if (d <= CLOSE) count++;
    }
  return count;
}

/** Saves the scene (the Save button) to a file; its path and parsed content. */
async function save(page: Page): Promise<{ path: string; scene: SavedFfd }> {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  const path = join(tmpdir(), `ffd-selection-${process.pid}-${Date.now()}.json`);
  writeFileSync(path, readFileSync((await download.path())!));
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  return { path, scene: JSON.parse(readFileSync(path, "utf8")) as SavedFfd };
}

/**
 * `animlab validate` accepts the saved file, and `animlab sample` gives the studio's lattice box,
 * control points and vertices at t = 0 to 1e-9 (the studio's double-precision evaluation of its
 * scene; the drawn float32 vertices to 1e-6).
 */
async function checkWithCli(page: Page, path: string): Promise<void> {
  expect(execFileSync("node", [cli, "validate", path], { encoding: "utf8" })).toMatch(/^ok /);
  const sampled = JSON.parse(
    execFileSync("node", [cli, "sample", path], { encoding: "utf8", maxBuffer: 1 << 30 }),
  ) as {
    lattice: Frame;
    frames: { time: number; positions: number[]; controlPoints: number[][] | number[] }[];
  };
  const lattice = await shownLattice(page);
  for (const key of ["origin", "s", "t", "u"] as const)
    for (let a = 0; a < 3; a++)
      expect(Math.abs(sampled.lattice[key][a]! - lattice[key][a]!)).toBeLessThanOrEqual(1e-9);
  const studio = await shownPositions(page);
  expect(studio.time).toBe(0);
  const frame = sampled.frames[0]!;
  expect(frame.time).toBe(0);
  expect(frame.positions.length).toBe(studio.exact.length);
  let exactError = 0;
  let shownError = 0;
  for (let i = 0; i < frame.positions.length; i++) {
    exactError = Math.max(exactError, Math.abs(frame.positions[i]! - studio.exact[i]!));
    shownError = Math.max(shownError, Math.abs(Math.fround(frame.positions[i]!) - studio.shown[i]!));
  }
  console.log(
    `${studio.exact.length / 3} vertices: |CLI - studio (double)| <= ${exactError}, |CLI (float32) - shown| <= ${shownError}`,
  );
  expect(exactError).toBeLessThanOrEqual(1e-9);
  expect(shownError).toBeLessThanOrEqual(1e-6);
}

/** A Ctrl+drag (or a plain drag after B) from canvas point `from` to `to`, with Shift when `add`. */
async function boxDrag(
  page: Page,
  from: [number, number],
  to: [number, number],
  { add = false, withB = false } = {},
): Promise<void> {
  const [x0, y0] = await canvasPoint(page, from);
  const [x1, y1] = await canvasPoint(page, to);
  await page.mouse.move(x0, y0);
  if (withB) await page.keyboard.press("b");
  const modifiers = [...(withB ? [] : ["Control"]), ...(add ? ["Shift"] : [])];
  for (const key of modifiers) await page.keyboard.down(key);
  await page.mouse.down();
  await page.mouse.move((x0 + x1) / 2, (y0 + y1) / 2, { steps: 4 });
  await expect(page.getByTestId("ffd-box")).toBeVisible();
  await page.mouse.move(x1, y1, { steps: 4 });
  await page.mouse.up();
  for (const key of modifiers.reverse()) await page.keyboard.up(key);
  await expect(page.getByTestId("ffd-box")).toBeHidden();
}

/** The points inside a rectangle (edges included), in index order. */
function inside(points: [number, number][], a: [number, number], b: [number, number]): number[] {
  const [left, right] = [Math.min(a[0], b[0]), Math.max(a[0], b[0])];
  const [top, bottom] = [Math.min(a[1], b[1]), Math.max(a[1], b[1])];
  return points.flatMap(([x, y], i) => (x >= left && x <= right && y >= top && y <= bottom ? [i] : []));
}

/** A rectangle around the points left of the widest gap between their x's (a proper subset). */
function leftGroup(points: [number, number][]): { from: [number, number]; to: [number, number] } {
  const xs = [...new Set(points.map(([x]) => x))].sort((a, b) => a - b);
  let split = xs[0]!;
  let gap = 0;
  for (let i = 1; i < xs.length; i++)
    if (xs[i]! - xs[i - 1]! > gap) {
      gap = xs[i]! - xs[i - 1]!;
      split = (xs[i]! + xs[i - 1]!) / 2;
    }
  const ys = points.map(([, y]) => y);
  return { from: [xs[0]! - 12, Math.min(...ys) - 12], to: [split, Math.max(...ys) + 12] };
}

async function selectedText(page: Page, indices: number[]): Promise<void> {
  for (const index of indices)
    await expect(page.getByTestId("ffd-selection")).toContainText(`P${ijk(index).join("")}`);
}

test("box select: Ctrl+drag picks the points inside, drawn in the selection orange; B then Shift+drag adds", async ({
  studio: page,
}) => {
  await openScene(page);
  const points = await stillPoints(page);
  const { from, to } = leftGroup(points);
  const expected = inside(points, from, to);
  expect(expected.length).toBeGreaterThan(1);
  expect(expected.length).toBeLessThan(27);

  await boxDrag(page, from, to);
  await selectedText(page, expected);
  // Pixels: every boxed point is orange (but the primary one, the last, under the gizmo's
  // handles, which the gizmo's data says it is on); the points far from them show none.
  const primary = expected.at(-1)!;
  await expect
    .poll(
      async () => JSON.parse((await page.getByTestId("ffd-canvas").getAttribute("data-gizmo")) ?? "{}").index,
    )
    .toBe(primary);
  await page.mouse.move(5, 5);
  await expect
    .poll(async () => {
      const image = await readCanvas(page.getByTestId("ffd-canvas"));
      return expected
        .filter((i) => i !== primary)
        .every((i) => pixelsNear(image, points[i]!, 3, SELECTION_ORANGE) > 4);
    })
    .toBe(true);
  const image = await readCanvas(page.getByTestId("ffd-canvas"));
  const far = points
    .map((p, i) => ({ p, i }))
    .filter(
      ({ i, p }) =>
        !expected.includes(i) &&
        expected.every((e) => Math.hypot(points[e]![0] - p[0], points[e]![1] - p[1]) > 30),
    );
  expect(far.length).toBeGreaterThan(0);
  for (const { p } of far) expect(pixelsNear(image, p, 3, SELECTION_ORANGE)).toBe(0);

  // B, then a drag with Shift around the rightmost points: added to the selection.
  const maxX = Math.max(...points.map(([x]) => x));
  const ys = points.map(([, y]) => y);
  const right = {
    from: [maxX - 6, Math.min(...ys) - 12] as [number, number],
    to: [maxX + 12, Math.max(...ys) + 12] as [number, number],
  };
  const added = inside(points, right.from, right.to).filter((i) => !expected.includes(i));
  expect(added.length).toBeGreaterThan(0);
  await boxDrag(page, right.from, right.to, { add: true, withB: true });
  await selectedText(page, [...expected, ...added]);
  // A box without Shift replaces the selection; an empty box clears it.
  await boxDrag(page, right.from, right.to);
  for (const index of expected.filter((i) => !inside(points, right.from, right.to).includes(i)))
    await expect(page.getByTestId("ffd-selection")).not.toContainText(`P${ijk(index).join("")}`);
});

test("G X 0.5 moves the selection by exactly 0.5; R and S about its centre; Escape restores exactly; one undo step each; animlab sample agrees", async ({
  studio: page,
}) => {
  // Several saves, each validated and sampled by the CLI (a Node process each).
  test.slow();
  await openScene(page);
  const points = await stillPoints(page);
  const { from, to } = leftGroup(points);
  const chosen = inside(points, from, to);
  await boxDrag(page, from, to);
  await selectedText(page, chosen);
  const canvas = page.getByTestId("ffd-canvas");
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.3);

  // G X 0.5 Enter: every chosen point's offset is exactly [0.5, 0, 0] (a static scene: one key at t = 0).
  for (const key of ["g", "x", "0", ".", "5"]) await page.keyboard.press(key);
  await expect
    .poll(async () => JSON.parse((await canvas.getAttribute("data-gesture")) ?? "{}").translation)
    .toEqual([0.5, 0, 0]);
  await expect(page.getByTestId("ffd-gesture")).toContainText("X");
  await page.keyboard.press("Enter");
  await expect(canvas).not.toHaveAttribute("data-gesture");
  let saved = await save(page);
  const key = saved.scene.animation.keyframes;
  expect(key).toHaveLength(1);
  expect(key[0]!.moves.map((m) => m.point).sort()).toEqual(chosen.map(ijk).sort());
  for (const move of key[0]!.moves) expect(move.offset).toEqual([0.5, 0, 0]);
  await checkWithCli(page, saved.path);

  // R, a mouse turn, then Escape: the scene and the vertices are exactly as before.
  const before = await shownPositions(page);
  const centre = JSON.parse((await canvas.getAttribute("data-control-points"))!) as [number, number][];
  const [cx, cy] = await canvasPoint(page, centre[chosen[0]!]!);
  await page.mouse.move(cx + 90, cy);
  await page.keyboard.press("r");
  await page.mouse.move(cx + 60, cy + 70, { steps: 5 });
  await expect
    .poll(async () => (await shownPositions(page)).exact.some((v, i) => v !== before.exact[i]))
    .toBe(true);
  await page.keyboard.press("Escape");
  await expect(canvas).not.toHaveAttribute("data-gesture");
  const restored = await shownPositions(page);
  expect(restored.exact).toEqual(before.exact);
  expect(restored.shown).toEqual(before.shown);
  // Escape ended the gesture only: the selection is still there.
  await selectedText(page, chosen);
  // A right click cancels too.
  await page.keyboard.press("s");
  await page.mouse.move(cx + 140, cy, { steps: 3 });
  await page.mouse.click(cx + 140, cy, { button: "right" });
  await expect(canvas).not.toHaveAttribute("data-gesture");
  expect((await shownPositions(page)).exact).toEqual(before.exact);

  // R Z 90 Enter: about the selection's centre, distances to it kept.
  const shownBefore = await save(page);
  for (const k of ["r", "z", "9", "0", "Enter"]) await page.keyboard.press(k);
  await expect(canvas).not.toHaveAttribute("data-gesture");
  // S X 1.5 Enter (the turned points lie along x now).
  for (const k of ["s", "x", "1", ".", "5", "Enter"]) await page.keyboard.press(k);
  await expect(canvas).not.toHaveAttribute("data-gesture");
  saved = await save(page);
  // The offsets are what the turn and the scale about the centre make of the grabbed points
  // (rest P_ijk = X0 + (i/2) S + (j/2) T + (k/2) U of the fitted box; stored to 1e-6).
  const f = await shownLattice(page);
  const grabbedPoints = chosen.map((index) => {
    const [i, j, k] = ijk(index);
    return [0, 1, 2].map(
      (a) => f.origin[a]! + (i / 2) * f.s[a]! + (j / 2) * f.t[a]! + (k / 2) * f.u[a]! + (a === 0 ? 0.5 : 0),
    );
  });
  const c = [0, 1, 2].map((a) => grabbedPoints.reduce((sum, p) => sum + p[a]!, 0) / grabbedPoints.length);
  for (const [n, index] of chosen.entries()) {
    const p = grabbedPoints[n]!;
    // R Z 90: (x, y) - c turns to (-(y - cy), x - cx); then S X 1.5 about c.
    const expected = [c[0]! - 1.5 * (p[1]! - c[1]!), c[1]! + (p[0]! - c[0]!), p[2]!];
    const [i, j, k] = ijk(index);
    const rest = [0, 1, 2].map(
      (a) => f.origin[a]! + (i / 2) * f.s[a]! + (j / 2) * f.t[a]! + (k / 2) * f.u[a]!,
    );
    const move = saved.scene.animation.keyframes[0]!.moves.find((m) => m.point.join() === [i, j, k].join())!;
    for (let a = 0; a < 3; a++)
      expect(Math.abs(move.offset[a]! - (expected[a]! - rest[a]!))).toBeLessThanOrEqual(1e-6);
  }
  await checkWithCli(page, saved.path);
  // Two undo steps back to the grabbed scene, exactly.
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  expect((await save(page)).scene).toEqual(shownBefore.scene);
  expect((await shownPositions(page)).exact).toEqual(before.exact);
});

test("the lattice box: G Y typed, R Z typed and a shear typed in S move it with the deformed lattice; animlab sample agrees", async ({
  studio: page,
}) => {
  // Several saves, each validated and sampled by the CLI (a Node process each).
  test.slow();
  await openScene(page);
  const points = await stillPoints(page);
  const { from, to } = leftGroup(points);
  await boxDrag(page, from, to);
  const canvas = page.getByTestId("ffd-canvas");
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.3);
  for (const key of ["g", "x", "0", ".", "5", "Enter"]) await page.keyboard.press(key);
  await expect(canvas).not.toHaveAttribute("data-gesture");
  const grabbed = (await save(page)).scene;

  // The fitted box is in the fields; G, R, S now act on it.
  const fitted = await shownLattice(page);
  await expect
    .poll(async () => Number((await page.getByTestId("ffd-frame-origin-y").inputValue()).replace("−", "-")))
    .toBeCloseTo(fitted.origin[1], 3);
  await page.getByTestId("ffd-transform-target").selectOption("frame");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.3);
  for (const key of ["g", "y", "0", ".", "2", "5", "Enter"]) await page.keyboard.press(key);
  await expect(canvas).not.toHaveAttribute("data-gesture");
  let saved = await save(page);
  const moved = saved.scene.lattice.frame!;
  expect(saved.scene.lattice.fit).toBeUndefined();
  expect(moved.origin[0]).toBe(fitted.origin[0]);
  expect(Math.abs(moved.origin[1] - (fitted.origin[1] + 0.25))).toBeLessThanOrEqual(1e-15);
  expect(moved.s).toEqual(fitted.s);
  // A move keeps the offsets (the linear part is I).
  expect(saved.scene.animation).toEqual(grabbed.animation);
  await checkWithCli(page, saved.path);

  // R Z 90: the box turns about its centre; every offset [0.5, 0, 0] turns into [0, 0.5, 0].
  for (const key of ["r", "z", "9", "0", "Enter"]) await page.keyboard.press(key);
  await expect(canvas).not.toHaveAttribute("data-gesture");
  saved = await save(page);
  const turned = saved.scene.lattice.frame!;
  const centre = (f: Frame) => [0, 1, 2].map((a) => f.origin[a]! + (f.s[a]! + f.t[a]! + f.u[a]!) / 2);
  for (let a = 0; a < 3; a++)
    expect(Math.abs(centre(turned)[a]! - centre(moved)[a]!)).toBeLessThanOrEqual(1e-12);
  expect(Math.abs(turned.s[1] - moved.s[0])).toBeLessThanOrEqual(1e-12);
  for (const move of saved.scene.animation.keyframes[0]!.moves) {
    expect(Math.abs(move.offset[0])).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(move.offset[1] - 0.5)).toBeLessThanOrEqual(1e-12);
  }
  await checkWithCli(page, saved.path);

  // A shear typed in the fields: T gets an x component (T.x = 0.4); one undo step for the entry.
  const tx = page.getByTestId("ffd-frame-t-x");
  await tx.focus();
  await tx.fill("0.4");
  await tx.press("Enter");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await expect.poll(async () => (await shownLattice(page)).t[0]).toBe(0.4);
  saved = await save(page);
  expect(saved.scene.lattice.frame!.t[0]).toBe(0.4);
  expect(saved.scene.lattice.frame!.origin).toEqual(turned.origin);
  await checkWithCli(page, saved.path);
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await shownLattice(page)).t[0]).toBe(turned.t[0]);
});

interface GizmoState {
  pivot?: boolean;
  index?: number;
  mode: string;
  gizmo: [number, number];
}

async function gizmo(page: Page): Promise<GizmoState | null> {
  const text = await page.getByTestId("ffd-canvas").getAttribute("data-gizmo");
  return text ? (JSON.parse(text) as GizmoState) : null;
}

/** A drag of the gizmo's centre handle by (dx, dy) CSS px. */
async function dragGizmoCentre(page: Page, dx: number, dy: number): Promise<void> {
  const [x, y] = await canvasPoint(page, (await gizmo(page))!.gizmo);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 4 });
  await page.mouse.move(x + dx, y + dy, { steps: 4 });
  await page.mouse.up();
}

test("the gizmo on the centre: the lattice box moved by its handle, a selection scaled about its centre; one undo step each; animlab sample agrees", async ({
  studio: page,
}) => {
  // Several saves, each validated and sampled by the CLI (a Node process each).
  test.slow();
  await openScene(page);
  const fitted = await shownLattice(page);
  await page.getByTestId("ffd-transform-target").selectOption("frame");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await expect.poll(async () => (await gizmo(page))?.pivot).toBe(true);
  await stillPoints(page);
  await dragGizmoCentre(page, 70, -30);
  await expect.poll(async () => (await shownLattice(page)).origin).not.toEqual(fitted.origin);
  let saved = await save(page);
  const frame = saved.scene.lattice.frame!;
  // A move: the axes are the fitted box's, bit for bit; the centre handle moves in the view's plane.
  expect([frame.s, frame.t, frame.u]).toEqual([fitted.s, fitted.t, fitted.u]);
  expect(frame.origin).not.toEqual(fitted.origin);
  await checkWithCli(page, saved.path);
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await shownLattice(page)).origin).toEqual(fitted.origin);

  // The selection, scaled with the centre handle of the gizmo in scale mode.
  await page.getByTestId("ffd-transform-target").selectOption("points");
  await page.getByTestId("ffd-gizmo-mode").selectOption("scale");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const points = await stillPoints(page);
  const { from, to } = leftGroup(points);
  const chosen = inside(points, from, to);
  await boxDrag(page, from, to);
  await expect.poll(async () => await gizmo(page)).toMatchObject({ pivot: true, mode: "scale" });
  await page.mouse.move(5, 5);
  const unscaled = JSON.stringify(await controlPoints(page));
  await dragGizmoCentre(page, 60, -60);
  await expect.poll(async () => JSON.stringify(await controlPoints(page))).not.toBe(unscaled);
  saved = await save(page);
  // Every chosen point is c + k (P − c) for one factor k (offsets stored to 1e-6).
  const rest = chosen.map((index) => {
    const [i, j, k] = ijk(index);
    return [0, 1, 2].map(
      (a) => fitted.origin[a]! + (i / 2) * fitted.s[a]! + (j / 2) * fitted.t[a]! + (k / 2) * fitted.u[a]!,
    );
  });
  const c = [0, 1, 2].map((a) => rest.reduce((sum, p) => sum + p[a]!, 0) / rest.length);
  const moved = chosen.map((index, n) => {
    const move = saved.scene.animation.keyframes[0]!.moves.find((m) => m.point.join() === ijk(index).join());
    return [0, 1, 2].map((a) => rest[n]![a]! + (move?.offset[a] ?? 0));
  });
  const far = rest.reduce(
    (best, p, n) =>
      Math.hypot(...p.map((v, a) => v - c[a]!)) > Math.hypot(...rest[best]!.map((v, a) => v - c[a]!))
        ? n
        : best,
    0,
  );
  const factor =
    Math.hypot(...moved[far]!.map((v, a) => v - c[a]!)) / Math.hypot(...rest[far]!.map((v, a) => v - c[a]!));
  expect(Math.abs(factor - 1)).toBeGreaterThan(0.01);
  for (const [n, p] of rest.entries())
    for (let a = 0; a < 3; a++)
      expect(Math.abs(moved[n]![a]! - (c[a]! + factor * (p[a]! - c[a]!)))).toBeLessThanOrEqual(2e-5);
  await checkWithCli(page, saved.path);
  await page.keyboard.press("Control+z");
  await expect.poll(async () => JSON.stringify(await controlPoints(page))).toBe(unscaled);
  expect((await save(page)).scene.animation.keyframes).toEqual([]);
});

test("screens: the Lattice box and the G/R/S line at 390×844, 1024×768 and 1440×900", async ({
  studio: page,
}, info) => {
  await openScene(page);
  for (const [width, height] of [
    [1440, 900],
    [1024, 768],
    [390, 844],
  ] as const) {
    await page.setViewportSize({ width, height });
    const frame = page.getByTestId("ffd-frame");
    if (!(await frame.isVisible())) {
      const tab = page.getByTestId("panel-tabs").getByRole("tab").first();
      if (await tab.isVisible()) await tab.click();
      const toggle = page.getByTestId("drawer-toggle");
      if (!(await frame.isVisible()) && (await toggle.isVisible())) await toggle.click();
    }
    await frame.scrollIntoViewIfNeeded();
    await expect(frame).toBeVisible();
    // The twelve fields each keep room for a number.
    for (const vector of ["origin", "s", "t", "u"])
      for (const axis of ["x", "y", "z"]) {
        const field = (await page.getByTestId(`ffd-frame-${vector}-${axis}`).boundingBox())!;
        expect(field.width).toBeGreaterThan(40);
      }
    await page.screenshot({ path: info.outputPath(`ffd-frame-${width}x${height}.png`), fullPage: false });
  }
  await page.setViewportSize({ width: 1440, height: 900 });
  await stillPoints(page);
  const points = await controlPoints(page);
  const { from, to } = leftGroup(points);
  await boxDrag(page, from, to);
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.3);
  for (const key of ["r", "z", "4", "5"]) await page.keyboard.press(key);
  await expect(page.getByTestId("ffd-gesture")).toBeVisible();
  await page.screenshot({ path: info.outputPath("ffd-gesture-1440x900.png") });
  await page.keyboard.press("Escape");
});
