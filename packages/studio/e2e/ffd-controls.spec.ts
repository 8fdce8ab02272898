import type { Page } from "@playwright/test";
import { countPixels, readCanvas } from "./canvasPixels.js";
import { controlPoint, controlPoints, meshBlue, openFfdExample } from "./ffdHelpers.js";
import { expect, openSceneFile, savedScene, test } from "./fixtures.js";

/** Pixels of the FFD canvas: mesh-blue, fold-over red, and the PNG data URL. */
async function pixels(page: Page): Promise<{ blue: number; red: number; url: string }> {
  const { rgba, url } = await readCanvas(page.getByTestId("ffd-canvas"));
  return {
    blue: countPixels(rgba, meshBlue),
    red: countPixels(rgba, (r, g, b) => r > 120 && g < 60 && b < 60),
    url,
  };
}

test("a drag of a scene without keyframes is stored as one keyframe at t = 0", async ({ studio: page }) => {
  await openFfdExample(page, "ffd-twisting-rod");
  const [x, y] = await controlPoint(page, 28);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toContainText("Selected: P");
  await page.waitForTimeout(100);
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 50, y, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => page.getByTestId("ffd-bounds").textContent()).not.toBe(bounds);
  const scene = (await savedScene(page)) as {
    animation: { keyframes: { time: number; moves: unknown[] }[] };
  };
  expect(scene.animation.keyframes).toHaveLength(1);
  expect(scene.animation.keyframes[0]!.time).toBe(0);
  expect(scene.animation.keyframes[0]!.moves).toHaveLength(1);
  // One undo step for the whole drag.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("ffd-bounds")).toHaveText(bounds!);
});

test("lattice controls go through core: divisions, basis; a refused value keeps the scene", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  await page.getByTestId("ffd-div-m").fill("2");
  await page.getByTestId("ffd-div-m").press("Enter");
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 3 x 3 = 27 control points");
  await expect.poll(async () => controlPoints(page)).toHaveLength(27);
  await page.getByTestId("ffd-basis").selectOption("bspline");
  await page.getByTestId("ffd-outside").selectOption("clamp");
  await page.getByTestId("ffd-div-l").fill("0");
  await page.getByTestId("ffd-div-l").press("Enter");
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText("lattice.divisions");
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 3 x 3 = 27 control points");
  const scene = (await savedScene(page)) as {
    lattice: { divisions: number[]; basis: string; outside: string };
  };
  expect(scene.lattice).toMatchObject({ divisions: [2, 2, 2], basis: "bspline", outside: "clamp" });
});

test("the squashing teapot plays; the bunny and the plane load", async ({ studio: page }) => {
  await openFfdExample(page, "ffd-teapot-squash");
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 3 x 3 = 27 control points");
  const bounds = await page.getByTestId("ffd-bounds").textContent();
  await page.getByTestId("ffd-time").fill("1");
  await expect.poll(async () => page.getByTestId("ffd-bounds").textContent()).not.toBe(bounds);
  await page.getByTestId("ffd-mesh").selectOption("bunny");
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("1839 vertices");
  await expect.poll(async () => (await pixels(page)).blue).toBeGreaterThan(500);
  await page.getByTestId("ffd-mesh").selectOption("plane");
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("vertices");
  await expect(page.getByTestId("ffd-mesh-stats")).not.toContainText("1839 vertices");
});

test("a lattice folded over itself colours the inverted vertices red", async ({ studio: page }) => {
  const moves = [0, 1, 2].flatMap((i) => [0, 1, 2].map((k) => ({ point: [i, 4, k], offset: [0, -7, 0] })));
  const scene = {
    version: 1,
    kind: "ffd",
    title: "Folded rod",
    mesh: { type: "builtin", name: "cylinder", resolution: 24 },
    lattice: { divisions: [2, 4, 2] },
    animation: { keyframes: [{ time: 0, moves }] },
    display: { showFoldOver: true, showLattice: false },
  };
  await page.getByTestId("lab-ffd").click();
  await openSceneFile(page, "folded.json", scene);
  await expect(page.getByTestId("ffd-mesh-stats")).not.toContainText(" 0 folded");
  await expect.poll(async () => (await pixels(page)).red).toBeGreaterThan(200);
  await page.getByTestId("ffd-show-foldover").uncheck();
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText(" 0 folded");
  await expect.poll(async () => (await pixels(page)).red).toBeLessThan(50);
});

test("shift+click selects several control points; one drag moves them together", async ({ studio: page }) => {
  await openFfdExample(page, "ffd-twisting-rod");
  // P(0, 4, 0) and P(2, 4, 2), diagonal corners of the top (not along a gizmo arrow): flat
  // indices (0 * 5 + 4) * 3 + 0 = 12 and (2 * 5 + 4) * 3 + 2 = 44.
  const [ax, ay] = await controlPoint(page, 12);
  await page.mouse.click(ax, ay);
  const [bx, by] = await controlPoint(page, 44);
  await page.keyboard.down("Shift");
  await page.mouse.click(bx, by);
  await page.keyboard.up("Shift");
  await expect(page.getByTestId("ffd-selection")).toContainText(",");
  await page.waitForTimeout(100);
  await page.mouse.move(bx, by);
  await page.mouse.down();
  await page.mouse.move(bx + 40, by + 20, { steps: 6 });
  await page.mouse.up();
  await expect(page.getByTestId("undo")).toBeEnabled();
  const scene = (await savedScene(page)) as { animation: { keyframes: { moves: { offset: number[] }[] }[] } };
  const moves = scene.animation.keyframes[0]!.moves;
  expect(moves).toHaveLength(2);
  expect(moves[0]!.offset).toEqual(moves[1]!.offset);
});

test("the Explain panel's weights of a vertex inside the lattice sum to 1; edits are autosaved", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.getByTestId("ffd-explain-body")).toContainText("Σ w = 1.0000");
  await expect(page.getByTestId("ffd-weights").locator("tr")).toHaveCount(9); // header + 8 largest
  await page.getByTestId("ffd-div-n").fill("3");
  await page.getByTestId("ffd-div-n").press("Enter");
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 5 x 4 = 60 control points");
  await page.waitForTimeout(400); // the autosave's debounce
  await page.reload();
  await page.getByTestId("lab-ffd").click();
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText("3 x 5 x 4 = 60 control points");
});
