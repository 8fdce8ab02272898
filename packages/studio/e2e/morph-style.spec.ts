import { execFileSync } from "node:child_process";
import { readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { mixColorsOklab } from "@animlab/core";
import type { Page } from "@playwright/test";
import { decodeGif } from "../../../scripts/test/media.js";
import {
  expect,
  exportAnimation,
  openAnimationDialog,
  openSceneFile,
  savedScene,
  setAnimationSettings,
  setRange,
  test,
} from "./fixtures.js";

// The Morph lab's pen and brush panel on its default scene (the flipped pencil): a fill on both
// keyframes, a pen colour and width; the in-between shown at t = 0.5 is filled with core's OKLab
// blend; one undo step per gesture; the saved file carries the fields and `animlab render` of it
// draws the same fills as the studio's onion skin; autosave keeps them over a reload.

const root = resolve(import.meta.dirname, "../../..");
const cli = join(root, "packages/cli/dist/bin.js");

const FILL_A = "#ff8800";
const FILL_B = "#2266cc";
const STROKE_A = "#111111";

async function openMorphLab(page: Page): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("lab-morph")).toHaveAttribute("aria-selected", "true");
  await expect(page.getByTestId("morph-style")).toBeVisible();
}

/** Picks `color` in an `<input type="color">` as the picker does: input, then change when it closes. */
async function pickColor(page: Page, testId: string, color: string): Promise<void> {
  await page.getByTestId(testId).evaluate((input, value) => {
    const picker = input as HTMLInputElement;
    picker.value = value;
    picker.dispatchEvent(new Event("input", { bubbles: true }));
    picker.dispatchEvent(new Event("change", { bubbles: true }));
  }, color);
}

/** The fill of every onion-skin shape, by its tag ("keyframe 0", "t = 0.111"). */
async function onionFills(page: Page): Promise<Record<string, string>> {
  return page
    .locator('[data-testid="morph-view"] .curve[data-tag^="fill "]')
    .evaluateAll((shapes) =>
      Object.fromEntries(
        shapes.map((s) => [s.getAttribute("data-tag")!.slice("fill ".length), s.getAttribute("fill")!]),
      ),
    );
}

test("a fill on two keyframes: the in-between at t = 0.5 has core's OKLab blend; saved, rendered by the CLI, autosaved", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await openMorphLab(page);
  const view = page.getByTestId("morph-view");
  await expect(page.getByTestId("morph-style-key")).toContainText("keyframe 1 (t = 0)");
  // No fill yet: the brush's colour is disabled until "Fill" is ticked.
  await expect(page.getByTestId("morph-style-fill")).toBeDisabled();
  await expect(view.locator('.curve[data-tag^="fill "]')).toHaveCount(0);

  // Keyframe 1: fill on (one step), its colour (one step), a pen colour.
  await page.getByTestId("morph-style-fill-on").check();
  await expect(page.getByTestId("morph-style-fill")).toBeEnabled();
  await pickColor(page, "morph-style-fill", "#00ff00");
  await expect(view.locator('.curve[data-tag="fill keyframe 0"]')).toHaveAttribute("fill", "#00ff00");
  await pickColor(page, "morph-style-fill", FILL_A);
  await expect(view.locator('.curve[data-tag="fill keyframe 0"]')).toHaveAttribute("fill", FILL_A);
  // One undo step per pick: undo brings back the green, not the tint before it.
  await page.getByTestId("undo").click();
  await expect(view.locator('.curve[data-tag="fill keyframe 0"]')).toHaveAttribute("fill", "#00ff00");
  await page.getByTestId("redo").click();
  await expect(view.locator('.curve[data-tag="fill keyframe 0"]')).toHaveAttribute("fill", FILL_A);
  await pickColor(page, "morph-style-stroke", STROKE_A);
  await expect(view.locator('polygon.curve[data-tag="keyframe 0"]')).toHaveAttribute("stroke", STROKE_A);

  // Keyframe 2: fill on with its colour, a wider pen (the slider: one undo step per drag).
  await page.getByTestId("morph-keyframe").selectOption("1");
  await expect(page.getByTestId("morph-style-key")).toContainText("keyframe 2 (t = 1)");
  await expect(page.getByTestId("morph-style-fill-on")).not.toBeChecked();
  await page.getByTestId("morph-style-fill-on").check();
  await pickColor(page, "morph-style-fill", FILL_B);
  await setRange(page.getByTestId("morph-style-width-range"), [3, 4, 5, 6]);
  await expect(view.locator('polygon.curve[data-tag="keyframe 1"]')).toHaveAttribute("stroke-width", "6");
  await page.getByTestId("undo").click();
  await expect(view.locator('polygon.curve[data-tag="keyframe 1"]')).toHaveAttribute("stroke-width", "2.5");
  await page.getByTestId("redo").click();
  await expect(view.locator('polygon.curve[data-tag="keyframe 1"]')).toHaveAttribute("stroke-width", "6");

  // The onion skin: each in-between at t = j / 9 filled with core's blend (under every outline).
  const fills = await onionFills(page);
  expect(fills["keyframe 0"]).toBe(FILL_A);
  expect(fills["keyframe 1"]).toBe(FILL_B);
  for (let j = 1; j < 9; j++) {
    const tag = `t = ${Math.round((j / 9) * 1000) / 1000}`;
    expect(fills[tag], tag).toBe(mixColorsOklab(FILL_A, FILL_B, j / 9));
  }

  // The in-between shown at t = 0.5 (the timeline): fill, pen and width blended.
  await setRange(page.getByTestId("scrubber"), [0.5]);
  await expect(page.getByTestId("morph-at-time")).toBeChecked();
  const shown = view.locator('polygon.curve[data-tag="t = 0.5"]');
  await expect(shown).toHaveAttribute("fill", mixColorsOklab(FILL_A, FILL_B, 0.5));
  await expect(shown).toHaveAttribute("stroke", mixColorsOklab(STROKE_A, "#1f77b4", 0.5));
  await expect(shown).toHaveAttribute("stroke-width", String((2.5 + 6) / 2));
  expect(mixColorsOklab(FILL_A, FILL_B, 0.5)).not.toBe(FILL_A);

  // The saved file carries the pens and brushes.
  const saved = await savedScene<{ keyframes: Record<string, unknown>[] }>(page);
  expect(saved.keyframes[0]).toMatchObject({ fill: FILL_A, stroke: STROKE_A });
  expect(saved.keyframes[0]!.strokeWidth).toBeUndefined();
  expect(saved.keyframes[1]).toMatchObject({ fill: FILL_B, strokeWidth: 6 });
  expect(saved.keyframes[1]!.stroke).toBeUndefined();

  // `animlab render` of the saved file draws the same fills as the studio's onion skin.
  const path = join(tmpdir(), `animlab-e2e-morph-style-${Date.now()}.json`);
  writeFileSync(path, JSON.stringify(saved));
  expect(execFileSync("node", [cli, "validate", path], { encoding: "utf8" })).toMatch(/^ok /);
  const svgPath = path.replace(/\.json$/, ".svg");
  execFileSync("node", [cli, "render", path, "-o", svgPath, "-q"]);
  const svg = readFileSync(svgPath, "utf8");
  const cliFills = Object.fromEntries(
    [...svg.matchAll(/data-tag="fill ([^"]+)" points="[^"]*" fill="([^"]+)"/g)].map((m) => [m[1], m[2]]),
  );
  await page.getByTestId("morph-at-time").uncheck();
  // The onion skin comes back on the view's next frame: wait for it before comparing.
  await expect.poll(() => onionFills(page)).toEqual(cliFills);
  expect(Object.keys(cliFills)).toHaveLength(10);

  // Autosave: a reload keeps them, and the panel shows keyframe 1's brush again.
  await page.reload();
  await openMorphLab(page);
  await expect(page.getByTestId("morph-style-fill-on")).toBeChecked();
  await expect(page.getByTestId("morph-style-fill")).toHaveValue(FILL_A);
  await expect(page.getByTestId("morph-style-stroke")).toHaveValue(STROKE_A);
  await expect(view.locator('.curve[data-tag="fill keyframe 1"]')).toHaveAttribute("fill", FILL_B);

  // "Role colour" drops keyframe 1's pen from the file (one step); "Fill" off writes none.
  await page.getByTestId("morph-style-stroke-default").click();
  await expect(view.locator('polygon.curve[data-tag="keyframe 0"]')).toHaveAttribute("stroke", "#e377c2");
  await page.getByTestId("morph-style-fill-on").uncheck();
  await expect(view.locator('.curve[data-tag="fill keyframe 0"]')).toHaveCount(0);
  const after = await savedScene<{ keyframes: Record<string, unknown>[] }>(page);
  expect(after.keyframes[0]!.stroke).toBeUndefined();
  expect(after.keyframes[0]!.fill).toBe("none");
});

test("Export SVG and Export animation carry the fills: the GIF's middle frame is filled with the OKLab blend", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  // Two squares 300 apart, linear, M = 2: the in-between at t = 0.5 stands alone between them.
  const square = (x: number) => [
    [x, 0],
    [x + 100, 0],
    [x + 100, 100],
    [x, 100],
  ];
  await openSceneFile(page, "squares.json", {
    version: 2,
    kind: "morph",
    title: "Two filled squares",
    keyframes: [
      { time: 0, shape: { points: square(0) }, fill: "#ff0000" },
      { time: 1, shape: { points: square(300) }, fill: "#0000ff" },
    ],
    morph: { method: "linear", steps: 2 },
    display: { width: 500, height: 200 },
  });
  const blend = mixColorsOklab("#ff0000", "#0000ff", 0.5);
  await expect(page.getByTestId("morph-view").locator('.curve[data-tag="fill t = 0.5"]')).toHaveAttribute(
    "fill",
    blend,
  );
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-svg").click(),
  ]);
  const svg = readFileSync(await download.path(), "utf8");
  expect(svg).toMatch(new RegExp(`data-tag="fill t = 0.5" points="[^"]+" fill="${blend}"`));
  expect(svg).toMatch(/data-tag="fill keyframe 1" points="[^"]+" fill="#0000ff"/);

  await openAnimationDialog(page, "morph");
  await setAnimationSettings(page, {
    format: "gif",
    fps: 4,
    duration: 1,
    width: 500,
    height: 200,
    loop: false,
  });
  const gif = decodeGif((await exportAnimation(page)).bytes);
  expect(gif.frames.length).toBe(5);
  // The view fits the 400 × 100 drawing with 40 px padding: x → 40 + 1.05 x, the middle row y = 100.
  const rgbAt = (frame: Uint8Array, x: number) => {
    const at = 4 * (100 * gif.width + Math.round(40 + 1.05 * x));
    return [frame[at]!, frame[at + 1]!, frame[at + 2]!];
  };
  const want = [1, 3, 5].map((i) => Number.parseInt(blend.slice(i, i + 2), 16));
  rgbAt(gif.frames[2]!, 200).forEach((channel, c) => {
    expect(Math.abs(channel - want[c]!)).toBeLessThanOrEqual(8); // the GIF palette's rounding
  });
  expect(rgbAt(gif.frames[0]!, 50)).toEqual([255, 0, 0]);
  expect(rgbAt(gif.frames[4]!, 350)).toEqual([0, 0, 255]);
});

for (const [width, height] of [
  [390, 844],
  [1024, 768],
  [1440, 900],
] as const) {
  test(`the pen and brush panel at ${width}x${height}`, async ({ studio: page }) => {
    await page.setViewportSize({ width, height });
    await page.getByTestId("lab-morph").click();
    await page.getByTestId("examples").selectOption("morph-apple-jar");
    const panel = page.getByTestId("morph-style");
    await expect(page.getByTestId("morph-keyframe")).toContainText("apple");
    // A tablet keeps the panels in a drawer (opened with Panels); a phone puts them below the canvas.
    const panelsButton = page.getByTestId("drawer-toggle");
    if ((await panelsButton.isVisible()) && (await panelsButton.getAttribute("aria-expanded")) === "false")
      await panelsButton.click();
    await panel.scrollIntoViewIfNeeded();
    await expect(panel).toBeVisible();
    const box = (await panel.boundingBox())!;
    expect(box.width).toBeGreaterThan(200);
    for (const id of ["morph-style-stroke", "morph-style-fill", "morph-style-width-number"]) {
      const field = (await page.getByTestId(id).boundingBox())!;
      expect(field.x + field.width, id).toBeLessThanOrEqual(box.x + box.width + 1);
    }
    const dir = process.env.ANIMLAB_SHOT_DIR ?? "test-results";
    await page.screenshot({ path: `${dir}/morph-style-${width}x${height}.png` });
  });
}
