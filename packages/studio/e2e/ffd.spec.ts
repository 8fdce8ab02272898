import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { validateBytes } from "gltf-validator";
import { countPixels, readCanvas } from "./canvasPixels.js";
import { controlPoint, controlPoints, meshBlue, openFfdExample, openPerformance } from "./ffdHelpers.js";
import { expect, test } from "./fixtures.js";

/** The FFD canvas read back: pixels off the background (#f4f5f7), and mesh-blue pixels. */
async function pixels(page: Page): Promise<{ ink: number; blue: number; url: string }> {
  const { rgba, url } = await readCanvas(page.getByTestId("ffd-canvas"));
  const ink = countPixels(
    rgba,
    (r, g, b) => Math.abs(r - 0xf4) + Math.abs(g - 0xf5) + Math.abs(b - 0xf7) > 30,
  );
  return { ink, blue: countPixels(rgba, meshBlue), url };
}

const openRod = (page: Page) => openFfdExample(page, "ffd-twisting-rod", 1000);

test("the FFD lab opens the twisting rod: the mesh is drawn inside its 3 x 5 x 3 lattice", async ({
  studio: page,
}) => {
  await openRod(page);
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 5 x 3 = 45 control points");
  expect(await controlPoints(page)).toHaveLength(45);
  const shot = await pixels(page);
  expect(shot.ink).toBeGreaterThan(5000);
  expect(shot.blue).toBeGreaterThan(1000);
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("vertices");
  await expect(page.getByTestId("ffd-deform-time")).toContainText(/deform: [\d.]+ ms/);
});

test("scrubbing to the end of the twisting rod changes the picture and the mesh's bounds", async ({
  studio: page,
}) => {
  await openRod(page);
  const before = await pixels(page);
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  await page.getByTestId("ffd-time").fill("4");
  await expect(page.getByTestId("ffd-time-readout")).toContainText("t = 4.00 s");
  await expect.poll(async () => page.getByTestId("ffd-bounds").textContent()).not.toBe(bounds);
  await expect.poll(async () => (await pixels(page)).url).not.toBe(before.url);
  // Play moves the time on.
  await page.getByTestId("ffd-time").fill("0");
  await page.getByTestId("ffd-play").click();
  await expect
    .poll(async () => page.getByTestId("ffd-time-readout").textContent())
    .not.toContain("t = 0.00 s");
  await page.getByTestId("ffd-play").click();
  await expect(page.getByTestId("ffd-play")).toHaveText("Play");
});

test("dragging a control point with the gizmo moves the mesh; undo restores it", async ({ studio: page }) => {
  await openRod(page);
  // Explain a vertex: point at the middle of the rod.
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.getByTestId("ffd-vertex-local")).toContainText("(s, t, u)");
  const position = await page.getByTestId("ffd-vertex-position").textContent();
  const picture = (await pixels(page)).url;

  // P(1, 4, 1): the top centre control point (flat index (1 * 5 + 4) * 3 + 1 = 28).
  const [x, y] = await controlPoint(page, 28);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toContainText("Selected: P");
  await page.waitForTimeout(100); // the gizmo is drawn
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y - 10, { steps: 8 });
  await page.mouse.up();
  await expect.poll(async () => page.getByTestId("ffd-vertex-position").textContent()).not.toBe(position);
  await expect.poll(async () => (await pixels(page)).url).not.toBe(picture);
  await expect(page.getByTestId("ffd-deform-time")).toContainText("drag update");

  await page.getByTestId("undo").click();
  await expect(page.getByTestId("ffd-vertex-position")).toHaveText(position!);
});

test("Export OBJ has one v line per vertex; Export GLB is binary glTF", async ({ studio: page }) => {
  await openRod(page);
  const stats = await page.getByTestId("ffd-mesh-stats").textContent();
  const vertices = Number(/(\d+) vertices/.exec(stats ?? "")![1]);
  expect(vertices).toBeGreaterThan(1000);

  const [obj] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("ffd-export-obj").click(),
  ]);
  expect(obj.suggestedFilename()).toMatch(/\.obj$/);
  const text = readFileSync((await obj.path())!, "utf8");
  expect(text.split("\n").filter((line) => line.startsWith("v ")).length).toBe(vertices);

  const [glb] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("ffd-export-glb").click(),
  ]);
  expect(glb.suggestedFilename()).toMatch(/\.glb$/);
  const bytes = readFileSync((await glb.path())!);
  expect(bytes.subarray(0, 4).toString("latin1")).toBe("glTF");
  // The Khronos validator, as the CLI's exports are checked (cli/test/animated-export.test.ts).
  const report = await validateBytes(new Uint8Array(bytes));
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  expect(errors.map((m) => `${m.code} at ${m.pointer}: ${m.message}`)).toEqual([]);
  expect(report.issues.numErrors).toBe(0);
  expect(report.issues.numWarnings).toBe(0);
});

test("the deform step is measured in the browser (teapot, bunny, 200k-vertex plane)", async ({
  studio: page,
}, testInfo) => {
  test.setTimeout(90_000);
  const lines: string[] = [];
  // The rod's 3 x 5 x 3 lattice (general sum) and the teapot's 3 x 3 x 3 (core's power-basis path).
  for (const example of ["ffd-twisting-rod", "ffd-teapot-squash"]) {
    await page.getByTestId("examples").selectOption(example);
    await expect.poll(async () => (await pixels(page)).blue).toBeGreaterThan(500);
    await openPerformance(page); // the timings sit in the Performance section, collapsed at first
    await page.getByTestId("ffd-measure").click();
    await expect(page.getByTestId("ffd-measure-result")).toContainText("plane", { timeout: 40_000 });
    lines.push(
      `${example}: ${await page.getByTestId("ffd-deform-time").textContent()}`,
      (await page.getByTestId("ffd-measure-result").textContent()) ?? "",
    );
  }
  const result = lines.join("\n");
  console.log(result);
  await testInfo.attach("ffd-deform-timings", { body: result, contentType: "text/plain" });
});
