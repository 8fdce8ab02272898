import type { Page } from "@playwright/test";
import { countPixels, decodeImage, readCanvas } from "./canvasPixels.js";
import { expect, openSceneFile, test } from "./fixtures.js";

/**
 * The dark theme follows prefers-color-scheme from the design tokens (styles.css): page,
 * panels and text, the 2D view's canvas and core's curve colours, the 3D view's clear colour;
 * and the light theme is what it was.
 */

type Rgb = [number, number, number];

/** "rgb(13, 17, 23)" or "rgba(…)" -> [13, 17, 23]. */
function rgb(css: string): Rgb {
  const match = /rgba?\((\d+),\s*(\d+),\s*(\d+)/.exec(css);
  if (!match) throw new Error(`not an rgb() colour: ${css}`);
  return [Number(match[1]), Number(match[2]), Number(match[3])];
}

/** WCAG 2 relative luminance of an sRGB colour (0..255 a channel). */
function luminance([r, g, b]: Rgb): number {
  const linear = (c: number) => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
}

/** WCAG 2 contrast ratio (L1 + 0.05) / (L2 + 0.05), lighter over darker. */
function contrast(a: Rgb, b: Rgb): number {
  const [high, low] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (high! + 0.05) / (low! + 0.05);
}

/** Computed colours of the page, a panel, its text and the 2D view's drawing. */
async function colours(page: Page) {
  return page.evaluate(() => {
    const style = (selector: string) => getComputedStyle(document.querySelector(selector)!);
    return {
      page: style("body").backgroundColor,
      text: style("body").color,
      panel: style(".side-panel.left").backgroundColor,
      muted: style(".status-hint").color,
      status: style(".status").backgroundColor,
      viewBackground: style('[data-testid="path-view"] rect.background').fill,
      curve: style('[data-testid="path-view"] polyline.curve').stroke,
      controlPoint: style('[data-testid="path-view"] circle.control-point').fill,
    };
  });
}

/** The 2D view as the screen shows it, decoded to RGBA (CSS px = picture px at scale 1). */
async function viewPixels(page: Page) {
  const png = await page.getByTestId("path-view").screenshot();
  return decodeImage(page, `data:image/png;base64,${png.toString("base64")}`);
}

const near = (target: Rgb, tolerance: number) => (r: number, g: number, b: number) =>
  Math.abs(r - target[0]) <= tolerance &&
  Math.abs(g - target[1]) <= tolerance &&
  Math.abs(b - target[2]) <= tolerance;

const LIGHT = {
  page: [238, 240, 243] as Rgb, // --bg #eef0f3
  panel: [255, 255, 255] as Rgb,
  text: [31, 35, 40] as Rgb, // --text #1f2328
  canvas: [255, 255, 255] as Rgb,
  curve: [31, 78, 156] as Rgb, // core's CURVE colour #1f4e9c
  control: [214, 39, 40] as Rgb, // core's CONTROL_POINT_COLOR #d62728
};

const DARK = {
  page: [13, 17, 23] as Rgb, // #0d1117
  panel: [22, 27, 34] as Rgb, // #161b22
  text: [230, 237, 243] as Rgb, // #e6edf3
  canvas: [17, 22, 29] as Rgb, // --canvas #11161d
  curve: [121, 166, 246] as Rgb, // --course-curve #79a6f6
  control: [255, 107, 107] as Rgb, // --course-control #ff6b6b
};

test("the light theme is unchanged: tokens, the 2D view's white canvas and core's colours", async ({
  studio: page,
}) => {
  await page.emulateMedia({ colorScheme: "light" });
  const shown = await colours(page);
  expect(rgb(shown.page)).toEqual(LIGHT.page);
  expect(rgb(shown.panel)).toEqual(LIGHT.panel);
  expect(rgb(shown.text)).toEqual(LIGHT.text);
  expect(rgb(shown.viewBackground)).toEqual(LIGHT.canvas);
  expect(rgb(shown.curve)).toEqual(LIGHT.curve);
  expect(rgb(shown.controlPoint)).toEqual(LIGHT.control);
  const view = await viewPixels(page);
  // The corner of the drawing is the white canvas; the curve's blue is drawn.
  const corner = 4 * (6 * view.width + 6);
  expect([view.rgba[corner], view.rgba[corner + 1], view.rgba[corner + 2]]).toEqual(LIGHT.canvas);
  expect(countPixels(view.rgba, near(LIGHT.curve, 12))).toBeGreaterThan(300);
});

test("prefers-color-scheme: dark darkens page, panels, canvas and views, with readable text and curves", async ({
  studio: page,
}) => {
  await page.emulateMedia({ colorScheme: "dark" });
  const shown = await colours(page);
  expect(rgb(shown.page)).toEqual(DARK.page);
  expect(rgb(shown.panel)).toEqual(DARK.panel);
  expect(rgb(shown.text)).toEqual(DARK.text);
  expect(rgb(shown.viewBackground)).toEqual(DARK.canvas);
  expect(rgb(shown.curve)).toEqual(DARK.curve);
  expect(rgb(shown.controlPoint)).toEqual(DARK.control);
  // Text and the course's colours read on the dark panels and canvas (WCAG AA: 4.5 for text,
  // 3 for graphics).
  expect(contrast(rgb(shown.text), rgb(shown.panel))).toBeGreaterThanOrEqual(4.5);
  expect(contrast(rgb(shown.muted), rgb(shown.status))).toBeGreaterThanOrEqual(4.5);
  expect(contrast(DARK.curve, DARK.canvas)).toBeGreaterThanOrEqual(3);
  expect(contrast(DARK.control, DARK.canvas)).toBeGreaterThanOrEqual(3);

  // The pixels on screen: a dark canvas with the light curve on it, no white left.
  const view = await viewPixels(page);
  const corner = 4 * (6 * view.width + 6);
  expect([view.rgba[corner], view.rgba[corner + 1], view.rgba[corner + 2]]).toEqual(DARK.canvas);
  expect(countPixels(view.rgba, near(DARK.curve, 12))).toBeGreaterThan(300);
  expect(countPixels(view.rgba, near(LIGHT.curve, 12))).toBe(0);
  expect(countPixels(view.rgba, (r, g, b) => r > 245 && g > 245 && b > 245)).toBe(0);

  // The FFD lab's 3D view clears to the same dark canvas (a scene's default white background).
  await page.getByTestId("lab-ffd").click();
  const canvas = page.getByTestId("ffd-canvas");
  await expect(canvas).toBeVisible();
  await expect
    .poll(
      async () => {
        const image = await readCanvas(canvas);
        const at = 4 * (3 * image.width + 3);
        return [image.rgba[at], image.rgba[at + 1], image.rgba[at + 2]];
      },
      { timeout: 30_000 },
    )
    .toEqual(DARK.canvas);

  // Back to light: the same page returns to the light tokens at once.
  await page.emulateMedia({ colorScheme: "light" });
  await page.getByTestId("lab-path").click();
  const light = await colours(page);
  expect(rgb(light.page)).toEqual(LIGHT.page);
  expect(rgb(light.viewBackground)).toEqual(LIGHT.canvas);
});

/**
 * A 1,000-point open path (a serpentine of 25 rows of 40 points, 20 units apart, grain 2, so
 * the curve shows between the grain points): its curve and 1,999 grain points are painted on
 * the view's dense canvas (over 2,000 shapes with the control points and labels).
 */
function densePathScene() {
  const points = Array.from({ length: 1000 }, (_, i) => {
    const row = Math.floor(i / 40);
    const step = i % 40;
    return [(row % 2 === 0 ? step : 39 - step) * 20, row * 24];
  });
  return { version: 1, kind: "path", title: "dense", path: { points, grain: 2 } };
}

test("dark theme: a dense path's canvas paints core's colours as the SVG shows them, no light-palette pixel left", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await page.emulateMedia({ colorScheme: "dark" });
  await openSceneFile(page, "dense.json", densePathScene());
  await expect(page.locator("circle.control-point")).toHaveCount(1000);
  const canvas = page.getByTestId("path-view-dense");
  await expect(canvas).toBeVisible();
  await expect(page.locator("circle.sample")).toHaveCount(0);
  const SAMPLE: Rgb = [34, 34, 34]; // core's SAMPLE_COLOR #222222 (the dark theme's #d0d7de on screen)
  const GRAIN_DARK: Rgb = [208, 215, 222];
  const check = async () => {
    const image = await readCanvas(canvas);
    const corner = 4 * (3 * image.width + 3);
    return {
      corner: [image.rgba[corner], image.rgba[corner + 1], image.rgba[corner + 2]],
      lightCurve: countPixels(image.rgba, near(LIGHT.curve, 12)),
      white: countPixels(image.rgba, (r, g, b) => r > 245 && g > 245 && b > 245),
      lightGrain: countPixels(image.rgba, near(SAMPLE, 4)),
      darkCurve: countPixels(image.rgba, near(DARK.curve, 12)),
      darkGrain: countPixels(image.rgba, near(GRAIN_DARK, 12)),
    };
  };
  const dark = await check();
  expect(dark.corner).toEqual(DARK.canvas);
  expect(dark.lightCurve).toBe(0);
  expect(dark.white).toBe(0);
  expect(dark.lightGrain).toBe(0);
  expect(dark.darkCurve).toBeGreaterThan(1000);
  expect(dark.darkGrain).toBeGreaterThan(1000);

  // The light theme again: the canvas repaints in core's own colours.
  await page.emulateMedia({ colorScheme: "light" });
  await expect.poll(async () => (await check()).corner).toEqual(LIGHT.canvas);
  const light = await check();
  expect(light.lightCurve).toBeGreaterThan(1000);
  expect(light.darkCurve).toBe(0);
});
