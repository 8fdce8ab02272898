import type { Page } from "@playwright/test";
import { boxGlb, CUBE_OBJ } from "../test/meshFixtures.js";
import { expect, openSceneFile, savedScene, test } from "./fixtures.js";

async function openMesh(page: Page, name: string, buffer: Buffer): Promise<void> {
  await page
    .getByTestId("ffd-open-mesh-input")
    .setInputFiles({ name, mimeType: "application/octet-stream", buffer });
}

async function lattice(page: Page): Promise<{ origin: number[]; s: number[]; t: number[]; u: number[] }> {
  return JSON.parse((await page.getByTestId("ffd-canvas").getAttribute("data-lattice")) ?? "null");
}

type FfdScene = { mesh: unknown; lattice: Record<string, unknown> };

function expectClose(actual: number[], expected: number[]): void {
  expect(actual).toHaveLength(expected.length);
  for (const [i, v] of actual.entries()) expect(v).toBeCloseTo(expected[i]!, 5);
}

test("an OBJ opens as the lab's mesh with a fitted lattice, and a reload keeps it", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-ffd").click();
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("vertices");
  await openMesh(page, "cube.obj", Buffer.from(CUBE_OBJ));
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("8 vertices, 12 triangles, 0 folded");
  await expect(page.getByTestId("ffd-bounds")).toHaveText(
    "bounds: [0.000, 0.000, 0.000] – [1.000, 1.000, 1.000]",
  );
  await expect(page.getByTestId("status")).toContainText("Opened cube.obj: 8 vertices, 12 triangles");
  // The lattice is fitted around the cube with the 5 % margin: from -0.05 to 1.05 on each axis.
  const fitted = await lattice(page);
  expectClose(fitted.origin, [-0.05, -0.05, -0.05]);
  expectClose(fitted.s, [1.1, 0, 0]);
  expectClose(fitted.t, [0, 1.1, 0]);
  expectClose(fitted.u, [0, 0, 1.1]);
  await expect(page.getByTestId("ffd-mesh")).toHaveValue("file");
  await expect(page.getByTestId("ffd-mesh").locator("option:checked")).toHaveText("file: cube.obj");
  expect((await savedScene<FfdScene>(page)).mesh).toEqual({ type: "file", path: "cube.obj" });

  await page.waitForTimeout(400); // the autosave's debounce
  await page.reload();
  await page.getByTestId("lab-ffd").click();
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("8 vertices, 12 triangles, 0 folded");
  await expect(page.getByTestId("ffd-bounds")).toHaveText(
    "bounds: [0.000, 0.000, 0.000] – [1.000, 1.000, 1.000]",
  );
  expectClose((await lattice(page)).origin, [-0.05, -0.05, -0.05]);
});

test("a GLB's meshes are merged with their node transforms; a dropped file opens too", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-ffd").click();
  await openMesh(page, "box.glb", Buffer.from(await boxGlb()));
  // 24 box corners weld to 8, plus the triangle's 3; 12 + 1 triangles.
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("11 vertices, 13 triangles, 0 folded");
  await expect(page.getByTestId("ffd-bounds")).toHaveText(
    "bounds: [0.000, 0.000, 0.000] – [3.000, 2.000, 3.000]",
  );
  const fitted = await lattice(page);
  expectClose(fitted.origin, [-0.15, -0.1, -0.15]);
  expectClose(fitted.s, [3.3, 0, 0]);
  // Undo goes back to the built-in mesh.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("ffd-mesh")).toHaveValue("cylinder");

  // Drag and drop of an OBJ on the 3D view.
  await page.getByTestId("ffd-view-host").evaluate((host, obj) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([obj], "dropped.obj", { type: "model/obj" }));
    host.dispatchEvent(new DragEvent("drop", { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, CUBE_OBJ);
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("8 vertices, 12 triangles, 0 folded");
  await expect(page.getByTestId("ffd-mesh").locator("option:checked")).toHaveText("file: dropped.obj");
});

test("truncated, NaN and out-of-range files show the error and leave the scene as it was", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-ffd").click();
  await openMesh(page, "box.glb", Buffer.from(await boxGlb()));
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("11 vertices, 13 triangles, 0 folded");
  const scene = await savedScene<FfdScene>(page);
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  const status = page.getByTestId("status");
  const glb = Buffer.from(await boxGlb());
  const bad: [string, Buffer, string][] = [
    ["cut.glb", glb.subarray(0, glb.length - 40), "Open mesh: cut.glb: the GLB loader failed"],
    ["nan.obj", Buffer.from(CUBE_OBJ.replace("v 1 1 1", "v 1 NaN 1")), "Open mesh: nan.obj: vertex"],
    [
      "range.obj",
      Buffer.from(`${CUBE_OBJ}f 1 2 12\n`),
      "Open mesh: range.obj: line 16: face index 12 is out of range (8 vertices so far)",
    ],
    ["empty.stl", Buffer.alloc(0), "Open mesh: empty.stl: the file is empty"],
  ];
  for (const [name, buffer, message] of bad) {
    await openMesh(page, name, buffer);
    await expect(status).toHaveAttribute("data-kind", "error");
    await expect(status).toContainText(message);
    expect(await status.textContent()).not.toContain("\n");
    await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("11 vertices, 13 triangles, 0 folded");
    await expect(page.getByTestId("ffd-bounds")).toHaveText(bounds!);
    expect(await savedScene<FfdScene>(page)).toEqual(scene);
  }
});

test("a scene naming a mesh file this browser does not have says so", async ({ studio: page }) => {
  await page.getByTestId("lab-ffd").click();
  await openSceneFile(page, "elsewhere.json", {
    version: 1,
    kind: "ffd",
    mesh: { type: "file", path: "statue.stl" },
  });
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText(
    `mesh.path: "statue.stl" is not in this browser's mesh store; open the file with "Open mesh…"`,
  );
  // Opening the file then shows the scene's mesh.
  await openMesh(
    page,
    "statue.stl",
    Buffer.from(
      `solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n`,
    ),
  );
  await expect(page.getByTestId("ffd-mesh-stats")).toHaveText("3 vertices, 1 triangle, 0 folded");
});
