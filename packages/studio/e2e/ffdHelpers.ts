import type { Page } from "@playwright/test";
import { type ColourTest, countPixels, readCanvas } from "./canvasPixels.js";
import { expect } from "./fixtures.js";

/** The FFD lab's lit mesh colour (#8fb3d9 and its shades). */
export const meshBlue: ColourTest = (r, g, b) => b > r + 25 && b > 120 && g > r;

/** Every control point on screen, in CSS pixels from the canvas's top left (the view publishes them). */
export async function controlPoints(page: Page): Promise<[number, number][]> {
  return JSON.parse((await page.getByTestId("ffd-canvas").getAttribute("data-control-points")) ?? "[]");
}

/** Page coordinates of control point `index`. */
export async function controlPoint(page: Page, index: number): Promise<[number, number]> {
  const box = (await page.getByTestId("ffd-canvas").boundingBox())!;
  const [x, y] = (await controlPoints(page))[index]!;
  return [box.x + x, box.y + y];
}

/** Opens an FFD example and waits until more than `minBlue` pixels of its mesh are drawn. */
export async function openFfdExample(page: Page, id: string, minBlue = 500): Promise<void> {
  await page.getByTestId("examples").selectOption(id);
  await expect(page.getByTestId("ffd-canvas")).toBeVisible();
  await expect
    .poll(async () => countPixels((await readCanvas(page.getByTestId("ffd-canvas"))).rgba, meshBlue))
    .toBeGreaterThan(minBlue);
}

/** Opens the FFD lab's Performance section (it starts collapsed), where the timings and "Measure deform" are. */
export async function openPerformance(page: Page): Promise<void> {
  const section = page.getByTestId("ffd-performance");
  if (!(await section.evaluate((node) => (node as HTMLDetailsElement).open)))
    await section.locator("summary").click();
  await expect(page.getByTestId("ffd-measure")).toBeVisible();
}

/**
 * Keeps the FFD lab's deformation on the CPU whatever the mesh's size (the GPU path's test hook,
 * ffd/gpuTestHooks.ts): for specs that measure or check the CPU step itself.
 */
export async function forceCpuDeformation(page: Page): Promise<void> {
  await page.waitForFunction(() => "animlabFfdGpu" in window);
  await page.evaluate(() =>
    (
      window as unknown as { animlabFfdGpu: { force(mode: "cpu" | "gpu" | "auto"): void } }
    ).animlabFfdGpu.force("cpu"),
  );
}
