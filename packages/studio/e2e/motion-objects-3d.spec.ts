import { mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { buildSceneMotion, type MotionScene, parseScene } from "@animlab/core";
import type { Page } from "@playwright/test";
import { expect, savedScene, test } from "./fixtures.js";
import { canvasPixels, openMotionLab, scrubTo } from "./motionHelpers.js";

// Issue 15, "the moving object: … the user's own (… a mesh in 3D), with its size; several
// objects on one path with time offsets", in the 3D Motion view: followers are drawn there,
// each at core's sample at t − offset, and an OBJ file (read by @animlab/three's mesh reader)
// replaces the first object, at the object's size, kept across a reload.

type Placed = { kind: string; offset: number; size: number; position: number[] };

const placed = async (page: Page): Promise<Placed[]> =>
  JSON.parse((await page.getByTestId("path-view-3d").getAttribute("data-objects")) ?? "[]") as Placed[];

/** A dart 4 long (x), 1 high (y), 2 wide (z): nose at +x. */
const DART_OBJ = [
  "# a dart, nose along +x",
  "v 2 0 0",
  "v -2 0 1",
  "v -2 0 -1",
  "v -2 1 0",
  "f 1 2 3",
  "f 1 3 4",
  "f 1 4 2",
  "f 2 4 3",
  "",
].join("\n");

async function openFlight(page: Page): Promise<void> {
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-flight-3d");
  // The 3D view (fetched with the first 3D scene) has placed the object.
  await expect.poll(async () => (await placed(page)).length).toBe(1);
  await expect(page.getByTestId("path-canvas-3d")).toBeVisible();
}

test("followers in the 3D view: each at core's sample at t − offset (to 1e-9 of L)", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openFlight(page);
  await page.getByTestId("follower-add").click();
  await page.getByTestId("follower-add").click();
  await expect.poll(async () => (await placed(page)).length).toBe(3);
  await page.getByTestId("follower-model-1").selectOption("car");
  await scrubTo(page, 3);
  await expect
    .poll(async () => (await placed(page))[0]?.position)
    .not.toEqual((await placed(page))[1]?.position);
  const objects = await placed(page);
  expect(objects.map((o) => [o.kind, o.offset])).toEqual([
    ["arrow", 0],
    ["arrow", objects[1]!.offset],
    ["car", objects[2]!.offset],
  ]);
  expect(objects[1]!.offset).toBeGreaterThan(0);
  expect(objects[2]!.offset).toBeGreaterThan(objects[1]!.offset);

  const scene = parseScene(await savedScene(page)) as MotionScene;
  expect(scene.motion.followers!.map((f) => f.offset)).toEqual([objects[1]!.offset, objects[2]!.offset]);
  const { motion, arc } = buildSceneMotion(scene);
  const L = arc.totalLength;
  for (const object of objects) {
    const expected = motion.sampleAt(3 - object.offset).position;
    expect(Math.hypot(...expected.map((c, axis) => c - object.position[axis]!))).toBeLessThan(1e-9 * L);
  }
});

test("an OBJ file as the 3D object: drawn at the object's size, kept after a reload, and back to the model", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openFlight(page);
  await expect(page.getByTestId("object-mesh-row")).toBeVisible();
  await expect(page.getByTestId("object-mesh-name")).toHaveText("the car or arrow");
  await scrubTo(page, 2);
  await expect.poll(async () => (await canvasPixels(page)).ink).toBeGreaterThan(5000);
  const before = await canvasPixels(page);
  const modelSize = (await placed(page))[0]!.size;

  await page
    .getByTestId("object-mesh-input")
    .setInputFiles({ name: "dart.obj", mimeType: "text/plain", buffer: Buffer.from(DART_OBJ) });
  await expect(page.getByTestId("object-mesh-row")).toHaveAttribute("data-mesh", "dart.obj");
  await expect(page.getByTestId("status")).toContainText("dart.obj (4 triangles)");
  await expect.poll(async () => (await placed(page))[0]?.kind).toBe("mesh:dart.obj");
  // The mesh takes the object's size (the scene's, or the view's default as the model had).
  expect((await placed(page))[0]!.size).toBe(modelSize);
  await expect.poll(async () => (await canvasPixels(page)).url).not.toBe(before.url);
  // Not an edit of the scene: nothing to undo, and the saved file has no trace of it.
  expect(JSON.stringify(await savedScene(page))).not.toContain("dart");

  await page.reload();
  await openMotionLab(page);
  await expect(page.getByTestId("object-mesh-row")).toHaveAttribute("data-mesh", "dart.obj");
  await expect.poll(async () => (await placed(page))[0]?.kind).toBe("mesh:dart.obj");

  await page.getByTestId("object-mesh-clear").click();
  await expect(page.getByTestId("object-mesh-row")).toHaveAttribute("data-mesh", "");
  await expect.poll(async () => (await placed(page))[0]?.kind).toBe("arrow");
});

test("a mesh file that does not read is refused naming the file and the line", async ({ studio: page }) => {
  await openFlight(page);
  const bad = "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
  await page
    .getByTestId("object-mesh-input")
    .setInputFiles({ name: "broken.obj", mimeType: "text/plain", buffer: Buffer.from(bad) });
  await expect(page.getByTestId("status")).toContainText("broken.obj");
  await expect(page.getByTestId("object-mesh-row")).toHaveAttribute("data-mesh", "");
  expect((await placed(page))[0]!.kind).toBe("arrow");
});

test("3D objects screens at 390x844, 1024x768 and 1440x900", async ({ studio: page }) => {
  const out = join(tmpdir(), "motion-objects-3d-screens");
  mkdirSync(out, { recursive: true });
  await openFlight(page);
  await page.getByTestId("follower-add").click();
  await page
    .getByTestId("object-mesh-input")
    .setInputFiles({ name: "dart.obj", mimeType: "text/plain", buffer: Buffer.from(DART_OBJ) });
  await expect(page.getByTestId("object-mesh-row")).toHaveAttribute("data-mesh", "dart.obj");
  await scrubTo(page, 2);
  for (const [width, height] of [
    [390, 844],
    [1024, 768],
    [1440, 900],
  ] as const) {
    await page.setViewportSize({ width, height });
    const canvas = page.getByTestId("path-canvas-3d");
    await canvas.scrollIntoViewIfNeeded();
    await expect.poll(async () => (await canvasPixels(page)).ink).toBeGreaterThan(2000);
    await page.screenshot({ path: join(out, `view-${width}x${height}.png`) });
    const row = page.getByTestId("object-mesh-row");
    if (!(await row.isVisible())) {
      const toggle = page.getByTestId("panels-toggle");
      if (await toggle.isVisible()) await toggle.click();
    }
    await row.scrollIntoViewIfNeeded();
    await expect(row).toBeVisible();
    const panel = (await page.getByTestId("objects-panel").boundingBox())!;
    const box = (await row.boundingBox())!;
    expect(box.x + box.width).toBeLessThanOrEqual(panel.x + panel.width + 1);
    await page.screenshot({ path: join(out, `objects-${width}x${height}.png`) });
  }
});
