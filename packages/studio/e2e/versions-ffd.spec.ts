import {
  drawingToSvg,
  type FfdScene,
  ffdDrawing,
  LatticeAnimation,
  meshWireTrails,
  parseSceneOfKind,
} from "@animlab/core";
import { builtinMesh, readMeshFile, toTriangleMesh } from "@animlab/three";
import type { Page } from "@playwright/test";
import { CUBE_OBJ } from "../test/meshFixtures.js";
import { expect, savedScene, test } from "./fixtures.js";

// The Versions… panel shows FFD versions with a picture too (issue 18): core's 2D line drawing
// of the scene (render/ffdDrawing.ts: the deformed mesh's wire, the lattice lines and control
// points, from the scene's camera), as for the other labs' versions. The newest version's
// picture is checked against core's drawing of the saved scene, made here in Node.

/** The FFD lab's autosaved lattice divisions (the localStorage mirror of IndexedDB's record). */
function storedDivisions(page: Page): Promise<number[] | null> {
  return page.evaluate(() => {
    const text = localStorage.getItem("animlab.scene.v1.ffd");
    return text === null ? null : (JSON.parse(text) as FfdScene).lattice.divisions;
  });
}

/** The SVG text of a version's picture (its data: URL). */
async function thumbnailSvg(page: Page, row: number): Promise<string> {
  const src = await page.getByTestId("version-row").nth(row).locator("img").getAttribute("src");
  const prefix = "data:image/svg+xml;charset=utf-8,";
  expect(src?.startsWith(prefix)).toBe(true);
  return decodeURIComponent(src!.slice(prefix.length));
}

/** Core's line drawing of `scene` at t = 0 on `mesh`, as the panel draws it (192 × 128 px, the scene's colours). */
function coreDrawing(
  scene: FfdScene,
  mesh: { positions: ArrayLike<number>; indices: ArrayLike<number> },
): string {
  const positions = Float64Array.from(mesh.positions);
  const animation = new LatticeAnimation(scene, positions);
  animation.setTime(0);
  const binding = animation.ffd.bind(positions);
  const drawing = ffdDrawing({
    divisions: scene.lattice.divisions,
    controlPoints: Float64Array.from(animation.ffd.controlPoints),
    positions: animation.ffd.deform(binding, new Float64Array(positions.length)),
    wire: meshWireTrails(Uint32Array.from(mesh.indices), positions.length / 3),
    camera: scene.display.camera,
    width: 192,
    height: 128,
    padding: 8,
    background: scene.display.background,
    latticeColor: scene.display.latticeColor,
  });
  return drawingToSvg(drawing, scene.title);
}

/** Core's drawing of a scene of a built-in mesh. */
function coreThumbnail(scene: FfdScene): string {
  if (scene.mesh.type !== "builtin") throw new Error("a built-in mesh is expected here");
  return coreDrawing(scene, toTriangleMesh(builtinMesh(scene.mesh), scene.mesh.name));
}

test("Versions… in the FFD lab: each version with core's line drawing of its mesh and lattice", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await page.getByTestId("lab-ffd").click();
  // The FFD lab's first load (three.js and its meshes) can take more than 5 s on a loaded machine.
  await expect(page.getByTestId("ffd-canvas")).toBeVisible({ timeout: 30_000 });
  for (const [preset, divisions] of [
    ["course", [1, 2, 3]],
    ["cube3", [2, 2, 2]],
  ] as const) {
    await page.getByTestId("ffd-preset").selectOption(preset);
    await expect.poll(() => storedDivisions(page)).toEqual(divisions);
  }
  await page.getByTestId("versions-button").click();
  const panel = page.getByTestId("versions");
  await expect(panel).toBeVisible();
  const rows = panel.getByTestId("version-row");
  await expect.poll(() => rows.count()).toBeGreaterThanOrEqual(2);
  const count = await rows.count();
  await expect(panel.locator("img.version-thumb")).toHaveCount(count);

  // Newest first: the 3 × 3 × 3 lattice (27 control points), then the course's 2 × 3 × 4 (24).
  const newest = await thumbnailSvg(page, 0);
  const older = await thumbnailSvg(page, 1);
  expect(newest.match(/<circle class="control-point"/g)?.length).toBe(27);
  expect(older.match(/<circle class="control-point"/g)?.length).toBe(24);
  expect(newest).toContain('class="curve"'); // the mesh's wire
  await page.keyboard.press("Escape");
  await expect(panel).toBeHidden();
  const scene = parseSceneOfKind(await savedScene(page), "ffd");
  expect(newest).toBe(coreThumbnail(scene));
});

test("an FFD version of an imported mesh file has its picture too: the file's mesh from the lab's store", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await page.getByTestId("lab-ffd").click();
  await expect(page.getByTestId("ffd-canvas")).toBeVisible({ timeout: 30_000 });
  await page
    .getByTestId("ffd-open-mesh-input")
    .setInputFiles({ name: "cube.obj", mimeType: "application/octet-stream", buffer: Buffer.from(CUBE_OBJ) });
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("8 vertices, 12 triangles, 0 folded");
  await page.getByTestId("ffd-preset").selectOption("cube3");
  await expect.poll(() => storedDivisions(page)).toEqual([2, 2, 2]);
  await page.getByTestId("versions-button").click();
  const panel = page.getByTestId("versions");
  await expect(panel).toBeVisible();
  await expect.poll(() => panel.locator("img.version-thumb").count()).toBeGreaterThanOrEqual(1);
  const newest = await thumbnailSvg(page, 0);
  await page.keyboard.press("Escape");
  await expect(panel).toBeHidden();
  // The unit cube's wire (core's wire trails of its triangles) inside the 3 × 3 × 3 lattice.
  const scene = parseSceneOfKind(await savedScene(page), "ffd");
  expect(scene.mesh).toEqual({ type: "file", path: "cube.obj" });
  const expected = coreDrawing(scene, await readMeshFile("cube.obj", new TextEncoder().encode(CUBE_OBJ)));
  expect(newest.match(/<circle class="control-point"/g)?.length).toBe(27);
  const curves = (svg: string) => svg.match(/class="curve"/g)?.length ?? 0;
  expect(curves(newest)).toBeGreaterThan(0);
  expect(curves(newest)).toBe(curves(expected));
});
