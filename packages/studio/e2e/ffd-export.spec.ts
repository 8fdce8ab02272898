import type { Page } from "@playwright/test";
import { unzipSync } from "fflate";
import { containerOf, decodeGif, distinctFrames, pngSize, probeVideo } from "../../../scripts/test/media.js";
import { pixelCentroid } from "./canvasPixels.js";
import { meshBlue } from "./ffdHelpers.js";
import { expect, exportAnimation, openAnimationDialog, setAnimationSettings, test } from "./fixtures.js";

// "Export animation…" in the FFD lab: the twisting rod's lattice animation, each frame rendered
// by the lab's WebGL view, through the shared export module (same dialog, same encoders as the
// SVG labs), decoded here on the Node side. Small (200 × 150) so the tests stay fast.

async function openDialog(page: Page, settings: { format: string; fps: number; duration: number }) {
  await page.getByTestId("examples").selectOption("ffd-twisting-rod");
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("vertices");
  await openAnimationDialog(page, "ffd");
  // The scene's own timing is the default: 4 s at 24 fps.
  await expect(page.getByTestId("animation-duration")).toHaveValue("4");
  await expect(page.getByTestId("animation-fps")).toHaveValue("24");
  await setAnimationSettings(page, { ...settings, width: 200, height: 150 });
}

test("exports the twisting rod as a GIF: the expected frames and size, the rod in each, frames that differ", async ({
  studio: page,
}) => {
  const bounds = await (async () => {
    await page.getByTestId("examples").selectOption("ffd-twisting-rod");
    await expect(page.getByTestId("ffd-bounds")).toContainText("bounds: [");
    return page.getByTestId("ffd-bounds").textContent();
  })();
  await openDialog(page, { format: "gif", fps: 6, duration: 4 });
  await expect(page.getByTestId("animation-summary")).toHaveText("25 frames · 200 × 150 px · 4 s at 6 fps");
  const { name, bytes } = await exportAnimation(page);
  expect(name).toMatch(/-ffd\.gif$/);
  const gif = decodeGif(bytes);
  expect([gif.width, gif.height]).toEqual([200, 150]);
  expect(gif.frames.length).toBe(25);
  expect(distinctFrames(gif.frames)).toBeGreaterThan(20);
  await expect(page.getByTestId("animation-progress-text")).toHaveText("25 / 25 frames");
  // Every frame shows the rod (the lit blue mesh), and it moves: the bend carries it sideways.
  const first = pixelCentroid(gif.frames[0]!, 200, meshBlue);
  const last = pixelCentroid(gif.frames[24]!, 200, meshBlue);
  for (const frame of gif.frames) expect(pixelCentroid(frame, 200, meshBlue).count).toBeGreaterThan(200);
  expect(Math.hypot(last.cx - first.cx, last.cy - first.cy)).toBeGreaterThan(3);
  let changed = 0;
  for (let i = 0; i < gif.frames[0]!.length; i += 4) if (gif.frames[0]![i] !== gif.frames[24]![i]) changed++;
  expect(changed).toBeGreaterThan(500);
  // After the export the lab shows its own time again.
  await page.getByTestId("animation-cancel").click();
  await expect(page.getByTestId("ffd-bounds")).toHaveText(bounds!);
});

test("exports the lattice animation as a PNG sequence (zip) with one picture per frame", async ({
  studio: page,
}) => {
  await openDialog(page, { format: "png-zip", fps: 4, duration: 1 });
  await expect(page.getByTestId("animation-summary")).toHaveText("5 frames · 200 × 150 px · 1 s at 4 fps");
  const { name, bytes } = await exportAnimation(page);
  expect(name).toMatch(/-ffd-frames\.zip$/);
  expect(containerOf(bytes)).toBe("zip");
  const files = unzipSync(bytes);
  expect(Object.keys(files).sort()).toEqual([0, 1, 2, 3, 4].map((i) => `frame-000${i}.png`));
  for (const png of Object.values(files)) expect(pngSize(png)).toEqual({ width: 200, height: 150 });
  expect(new Set(Object.values(files).map((png) => Buffer.from(png).toString("base64"))).size).toBe(5);
});

test("exports the lattice animation as WebM (VP9) that ffmpeg decodes", async ({ studio: page }) => {
  await openDialog(page, { format: "webm", fps: 6, duration: 1 });
  const { path, bytes } = await exportAnimation(page);
  expect(containerOf(bytes)).toBe("webm");
  const probe = probeVideo(path);
  expect(probe).toMatchObject({ codec: "vp9", width: 200, height: 150, frameCount: 7 });
  expect(probe.distinctFrames).toBeGreaterThan(3);
});
