import type { Page } from "@playwright/test";
import type { FfdTestHooks } from "../src/ffd/ffdView.js";
import { readCanvas } from "./canvasPixels.js";
import { controlPoint, forceCpuDeformation } from "./ffdHelpers.js";
import { expect, openSceneFile, setRange, test } from "./fixtures.js";

// A 200k-vertex mesh's deformation step is split between the main thread and a worker
// (src/ffd/deformPipeline.ts). What the user sees must not depend on it: after a drag, a fast
// scrub and an undo, the shown positions equal a synchronous core evaluation of the stored
// scene bit for bit (the canvas's ffdTestHooks), and the picture changes with the drag.
// Steps are split for every lattice but the 3 x 3 x 3 Bernstein one: here a 3 x 3 x 3 B-spline
// lattice, evaluated by core's power-form WebAssembly kernel (the Bernstein one runs core's
// quadratic kernel on the main thread, unsplit: ffd-speed.spec.ts).

/** A 448 x 448 plane (200,704 vertices) in a 3 x 3 x 3 B-spline lattice, bent over two seconds. */
const PLANE_SCENE = {
  version: 1,
  kind: "ffd",
  title: "200k plane",
  mesh: { type: "builtin", name: "plane", resolution: 447 },
  lattice: { divisions: [2, 2, 2], basis: "bspline" },
  animation: { duration: 2, deformers: [{ type: "bend", axis: "s", from: 0, to: 1.2 }] },
};

type Comparison = ReturnType<FfdTestHooks["compareWithSynchronous"]>;

/** Once no split step is out: the shown positions against a synchronous evaluation. */
async function settledComparison(page: Page): Promise<Comparison> {
  const canvas = page.getByTestId("ffd-canvas");
  await expect
    .poll(
      () =>
        canvas.evaluate((node) => (node as unknown as { ffdTestHooks: FfdTestHooks }).ffdTestHooks.pending()),
      { timeout: 60_000 }, // a 200k-vertex step on a loaded 2-core machine
    )
    .toBe(false);
  return canvas.evaluate((node) =>
    (node as unknown as { ffdTestHooks: FfdTestHooks }).ffdTestHooks.compareWithSynchronous(),
  );
}

/** The canvas's RGBA pixels. */
async function canvasPixels(page: Page): Promise<Uint8Array | Uint8ClampedArray> {
  return (await readCanvas(page.getByTestId("ffd-canvas"))).rgba;
}

function changedPixels(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let changed = 0;
  for (let i = 0; i < a.length; i += 4)
    if (Math.abs(a[i]! - b[i]!) + Math.abs(a[i + 1]! - b[i + 1]!) + Math.abs(a[i + 2]! - b[i + 2]!) > 30)
      changed++;
  return changed;
}

test("a 200k-vertex plane's split steps show exactly core's synchronous evaluation: drag, scrub, undo", async ({
  studio: page,
}) => {
  test.setTimeout(180_000);
  await page.getByTestId("lab-ffd").click();
  // The CPU step is what this spec measures: a 200,704-vertex mesh would deform in the vertex
  // shader (ffd/gpuDeformPath.ts, from 100,000 vertices on a small Bernstein lattice).
  await forceCpuDeformation(page);
  await openSceneFile(page, "plane.json", PLANE_SCENE);
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("200704 vertices", { timeout: 60_000 }); // 12 s under load
  await expect(page.getByTestId("ffd-deform-time")).toContainText("(WebAssembly SIMD)");
  // Hidden fold-over keeps the deferred Jacobian test from repainting while the test reads pixels.
  await page.getByTestId("ffd-show-foldover").setChecked(false);

  // A bent frame, reached through a fast scrub (many steps asked for while one is out).
  await setRange(
    page.getByTestId("ffd-time"),
    Array.from({ length: 30 }, (_, i) => 0.02 * (i + 1)),
  );
  await expect(page.getByTestId("ffd-time-readout")).toContainText("0.6");
  const scrubbed = await settledComparison(page);
  expect(scrubbed.time).toBeCloseTo(0.6, 12);
  expect(scrubbed.vertices).toBe(200_704);
  expect(scrubbed.moved).toBeGreaterThan(100_000);
  expect(scrubbed).toMatchObject({ mismatches: 0, firstMismatch: null });
  // The step was split: the lab reports both halves.
  await expect(page.getByTestId("ffd-step-time")).toContainText(
    "split: 100352 vertices here + 100352 in a worker",
  );

  // Drag the top middle control point with the gizmo: stored on release, then evaluated split.
  await page.waitForTimeout(300);
  const before = await canvasPixels(page);
  const boundsBefore = await page.getByTestId("ffd-bounds").textContent();
  const [x, y] = await controlPoint(page, 13);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toContainText("Selected: P");
  await page.waitForTimeout(100);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 10, y - 30, { steps: 4 });
  await page.mouse.move(x + 20, y - 60, { steps: 4 });
  await page.mouse.up();
  await expect(page.getByTestId("undo")).toBeEnabled();
  await expect.poll(async () => page.getByTestId("ffd-bounds").textContent()).not.toBe(boundsBefore);
  const dragged = await settledComparison(page);
  expect(dragged).toMatchObject({ mismatches: 0, firstMismatch: null, vertices: 200_704 });
  await page.waitForTimeout(300);
  const after = await canvasPixels(page);
  expect(changedPixels(before, after)).toBeGreaterThan(2000);

  // Undo: the scene before the drag, at the same time, again exactly.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("ffd-bounds")).toHaveText(boundsBefore!);
  const undone = await settledComparison(page);
  expect(undone).toMatchObject({ mismatches: 0, firstMismatch: null, moved: scrubbed.moved });
});
