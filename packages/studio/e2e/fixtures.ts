import { readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { test as base, expect, type Locator, type Page } from "@playwright/test";

/**
 * Shared test fixture: every test starts on a fresh page of the built studio (each test has its
 * own browser context, so localStorage starts empty) and fails if the page logs a console
 * error or throws.
 */
export const test = base.extend<{ studio: Page }>({
  studio: async ({ page }, use) => {
    const problems: string[] = [];
    page.on("console", (message) => {
      if (message.type() === "error") problems.push(`console.error: ${message.text()}`);
    });
    page.on("pageerror", (error) => problems.push(`page error: ${error.message}`));
    await page.goto("./");
    await expect(page.locator("circle.control-point")).toHaveCount(8);
    await use(page);
    expect(problems, "no console errors or page errors").toEqual([]);
  },
});

export { expect };

export type Point = [number, number];

/** "x0,y0 x1,y1 ..." -> [[x0, y0], [x1, y1], ...] */
export function parsePoints(attribute: string | null): Point[] {
  if (!attribute) return [];
  return attribute
    .trim()
    .split(/\s+/)
    .map((pair) => {
      const [x, y] = pair.split(",").map(Number);
      return [x!, y!];
    });
}

export async function curvePoints(page: Page, selector = "polyline.curve"): Promise<Point[]> {
  return parsePoints(await page.locator(selector).first().getAttribute("points"));
}

export async function circleCentre(circle: Locator): Promise<Point> {
  const [cx, cy] = await Promise.all([circle.getAttribute("cx"), circle.getAttribute("cy")]);
  return [Number(cx), Number(cy)];
}

export async function controlPoints(page: Page): Promise<Point[]> {
  return page
    .locator("circle.control-point")
    .evaluateAll((circles) =>
      circles.map((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]),
    );
}

/** Maps drawing (SVG user) coordinates to page coordinates for page.mouse. */
export async function toPage(page: Page, point: Point): Promise<Point> {
  return page.locator('[data-testid="path-view"]').evaluate((svg, [x, y]) => {
    const matrix = (svg as SVGSVGElement).getScreenCTM();
    if (!matrix) throw new Error("no screen CTM");
    const p = new DOMPoint(x, y).matrixTransform(matrix);
    return [p.x, p.y] as [number, number];
  }, point);
}

/** CSS pixels per drawing unit of the on-screen SVG. */
export async function pageScale(page: Page): Promise<number> {
  return page.locator('[data-testid="path-view"]').evaluate((svg) => {
    const matrix = (svg as SVGSVGElement).getScreenCTM();
    return matrix ? Math.hypot(matrix.a, matrix.b) : 1;
  });
}

export function distance(a: Point, b: Point): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
}

/** Distance from p to the line through a and b. */
export function distanceToLine(p: Point, a: Point, b: Point): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const length = Math.hypot(dx, dy);
  if (length === 0) return distance(p, a);
  return Math.abs(dx * (p[1] - a[1]) - dy * (p[0] - a[0])) / length;
}

/** Drags from one drawing position to another with real mouse events. */
export async function dragInDrawing(page: Page, from: Point, to: Point, steps = 6): Promise<void> {
  const start = await toPage(page, from);
  const end = await toPage(page, to);
  await page.mouse.move(start[0], start[1]);
  await page.mouse.down();
  await page.mouse.move(end[0], end[1], { steps });
  await page.mouse.up();
}

/** Sets a range input's value and fires input + change, as a slider gesture does. */
export async function setRange(locator: Locator, values: number[]): Promise<void> {
  await locator.evaluate((input, list) => {
    const range = input as HTMLInputElement;
    for (const value of list) {
      range.value = String(value);
      range.dispatchEvent(new Event("input", { bubbles: true }));
    }
    range.dispatchEvent(new Event("change", { bubbles: true }));
  }, values);
}

/** Opens a scene file with the Open button: `scene` as JSON, or a string as the file's text. */
export async function openSceneFile(page: Page, name: string, scene: unknown): Promise<void> {
  const text = typeof scene === "string" ? scene : JSON.stringify(scene);
  await page
    .getByTestId("open-file")
    .setInputFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
}

/** Clicks Save and returns the downloaded scene file, parsed (of the type the caller names). */
export async function savedScene<T = Record<string, unknown>>(page: Page): Promise<T> {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  return JSON.parse(readFileSync(await download.path(), "utf8")) as T;
}

/** Opens the "Export animation…" dialog and checks the animation it offers (`kind`). */
export async function openAnimationDialog(page: Page, kind: string): Promise<void> {
  await page.getByTestId("export-animation").click();
  await expect(page.getByTestId("animation-dialog")).toBeVisible();
  await expect(page.getByTestId("animation-kind")).toHaveValue(kind);
}

/** Enters an export's settings in the open dialog (the Loop box only when `loop` is given). */
export async function setAnimationSettings(
  page: Page,
  settings: { format: string; fps: number; duration: number; width: number; height: number; loop?: boolean },
): Promise<void> {
  await page.getByTestId("animation-format").selectOption(settings.format);
  await page.getByTestId("animation-fps").fill(String(settings.fps));
  await page.getByTestId("animation-duration").fill(String(settings.duration));
  await page.getByTestId("animation-width").fill(String(settings.width));
  await page.getByTestId("animation-height").fill(String(settings.height));
  if (settings.loop !== undefined) await page.getByTestId("animation-loop").setChecked(settings.loop);
}

/**
 * Clicks Export in the "Export animation…" dialog with its current settings, waits until the
 * dialog reports the export done, and returns the downloaded file (kept in the temporary directory).
 */
export async function exportAnimation(page: Page): Promise<{ name: string; bytes: Buffer; path: string }> {
  const exportButton = page.getByTestId("animation-export");
  await expect(exportButton).toBeEnabled();
  const [download] = await Promise.all([page.waitForEvent("download"), exportButton.click()]);
  const path = join(tmpdir(), `animlab-e2e-${Date.now()}-${download.suggestedFilename()}`);
  await download.saveAs(path);
  await expect(page.getByTestId("animation-status")).toHaveAttribute("data-state", "done");
  return { name: download.suggestedFilename(), bytes: readFileSync(path), path };
}

/** An example scene of the repository (examples/<id>.json), as parsed JSON. */
export function exampleScene(id: string): Record<string, unknown> {
  const url = new URL(`../../../examples/${id}.json`, import.meta.url);
  return JSON.parse(readFileSync(url, "utf8")) as Record<string, unknown>;
}
