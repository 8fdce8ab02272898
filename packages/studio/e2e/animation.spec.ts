import type { Page } from "@playwright/test";
import { unzipSync } from "fflate";
import { containerOf, decodeGif, distinctFrames, pngSize, probeVideo } from "../../../scripts/test/media.js";
import { expect, exportAnimation, openAnimationDialog, setAnimationSettings, test } from "./fixtures.js";

// "Export animation…" in the Path lab: the τ-sweep animation (core's FrameSource) exported as
// GIF, WebM, MP4 and a zipped PNG sequence, decoded here on the Node side. Small and short
// (320 × 240, 12 frames) so the tests stay fast.

type Format = "gif" | "webm" | "mp4" | "png-zip";

async function openDialog(
  page: Page,
  settings: { format: Format; fps: number; duration: number; loop?: boolean },
) {
  await openAnimationDialog(page, "tension");
  await setAnimationSettings(page, { ...settings, width: 320, height: 240, loop: settings.loop ?? false });
}

test("exports the τ sweep as a GIF with the expected frames and size, whose frames differ", async ({
  studio: page,
}) => {
  await openDialog(page, { format: "gif", fps: 11, duration: 1 });
  await expect(page.getByTestId("animation-summary")).toHaveText("12 frames · 320 × 240 px · 1 s at 11 fps");
  const { name, bytes } = await exportAnimation(page);
  expect(name).toBe("cardinal-spline-through-eight-control-points-tau-0-5-tension.gif");
  const gif = decodeGif(bytes);
  expect([gif.width, gif.height]).toEqual([320, 240]);
  expect(gif.frames.length).toBe(12);
  expect(distinctFrames(gif.frames)).toBe(12);
  expect(gif.delays.slice(0, 11).reduce((a, b) => a + b, 0)).toBe(100); // 1 s over 11 intervals
  expect(gif.loopCount).toBeNull();
  await expect(page.getByTestId("animation-progress-text")).toHaveText("12 / 12 frames");
  await expect(page.getByTestId("animation-status")).toHaveText(`Exported ${name} (12 frames, 320 × 240 px)`);
  await expect(page.getByTestId("status")).toContainText(`Exported ${name}`);

  // The same settings give the same file (deterministic frames and encoder).
  const again = await exportAnimation(page);
  expect(again.bytes.equals(bytes)).toBe(true);
});

for (const [format, codec] of [
  ["webm", "vp9"],
  ["mp4", "h264"],
] as const) {
  test(`exports the τ sweep as ${format.toUpperCase()} (${codec}) that ffmpeg decodes`, async ({
    studio: page,
  }) => {
    await openDialog(page, { format, fps: 11, duration: 1 });
    await expect(page.getByTestId("animation-codec-note")).toBeHidden();
    const { name, bytes, path } = await exportAnimation(page);
    expect(name.endsWith(`.${format}`)).toBe(true);
    expect(containerOf(bytes)).toBe(format);
    const probe = probeVideo(path);
    expect(probe).toMatchObject({ codec, width: 320, height: 240, frameCount: 12 });
    expect(probe.distinctFrames).toBeGreaterThan(6);
  });
}

test("exports a zip of PNG frames named as the CLI names them", async ({ studio: page }) => {
  await openDialog(page, { format: "png-zip", fps: 11, duration: 1, loop: true });
  await expect(page.getByTestId("animation-summary")).toContainText("11 frames");
  const { name, bytes } = await exportAnimation(page);
  expect(name.endsWith("-tension-frames.zip")).toBe(true);
  expect(containerOf(bytes)).toBe("zip");
  const files = unzipSync(new Uint8Array(bytes));
  expect(Object.keys(files)).toEqual(
    Array.from({ length: 11 }, (_, i) => `frame-${String(i).padStart(4, "0")}.png`),
  );
  for (const png of Object.values(files)) expect(pngSize(png)).toEqual({ width: 320, height: 240 });
  expect(Buffer.from(files["frame-0000.png"]!).equals(Buffer.from(files["frame-0010.png"]!))).toBe(false);
});

test("Cancel stops a long export promptly: the progress bar had advanced, nothing is downloaded", async ({
  studio: page,
}) => {
  const downloads: string[] = [];
  page.on("download", (download) => downloads.push(download.suggestedFilename()));
  await openDialog(page, { format: "gif", fps: 24, duration: 60 });
  await expect(page.getByTestId("animation-summary")).toContainText("1441 frames");
  await page.getByTestId("animation-export").click();
  const progress = page.getByTestId("animation-progress");
  const done = async () => Number(await progress.getAttribute("data-done"));
  await expect.poll(done).toBeGreaterThanOrEqual(2);
  const first = await done();
  await expect.poll(done).toBeGreaterThan(first); // the bar advances
  await expect(page.getByTestId("animation-progress-text")).toContainText(
    / \/ 1441 frames · (about \d+ (s|min)|less than 1 s) /,
  );
  await expect(page.getByTestId("animation-status")).toHaveAttribute("data-state", "running");
  await expect(page.getByTestId("animation-fps")).toBeDisabled();

  await page.getByTestId("animation-cancel").click();
  const status = page.getByTestId("animation-status");
  await expect(status).toHaveAttribute("data-state", "cancelled", { timeout: 2000 });
  await expect(status).toContainText("cancelled");
  const stopped = await done();
  expect(stopped).toBeLessThan(1441);
  // Two more rendered frames of the page later, no frame was added and nothing was downloaded.
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve(null)))),
  );
  expect(await done()).toBe(stopped);
  expect(downloads).toEqual([]);
  await expect(page.getByTestId("animation-cancel")).toHaveText("Close");
  await expect(page.getByTestId("animation-fps")).toBeEnabled();
});

test("bad settings are named by core and block the export", async ({ studio: page }) => {
  await openDialog(page, { format: "gif", fps: 11, duration: 1 });
  await page.getByTestId("animation-fps").fill("0");
  await expect(page.getByTestId("animation-summary")).toHaveText(
    "fps must be a finite number in (0, 240]; got 0",
  );
  await expect(page.getByTestId("animation-fps")).toHaveAttribute("aria-invalid", "true");
  await expect(page.getByTestId("animation-export")).toBeDisabled();
  await page.getByTestId("animation-fps").fill("12");
  await page.getByTestId("animation-width").fill("8");
  await expect(page.getByTestId("animation-summary")).toContainText(
    "width must be an integer number of pixels",
  );
  await expect(page.getByTestId("animation-fps")).not.toHaveAttribute("aria-invalid", "true");
  await page.getByTestId("animation-width").fill("320");
  await expect(page.getByTestId("animation-export")).toBeEnabled();
  // H.264 needs an even size: MP4 says so and stays disabled.
  await page.getByTestId("animation-format").selectOption("mp4");
  await page.getByTestId("animation-height").fill("241");
  await expect(page.getByTestId("animation-codec-note")).toHaveText(
    /needs an even width and height; 320 × 241/,
  );
  await expect(page.getByTestId("animation-export")).toBeDisabled();
  // Close hides the dialog.
  await page.getByTestId("animation-cancel").click();
  await expect(page.getByTestId("animation-dialog")).toBeHidden();
});

test("says clearly when the browser has no WebCodecs encoder, and still exports a GIF", async ({
  studio: page,
}) => {
  await page.evaluate(() => {
    Reflect.deleteProperty(window, "VideoEncoder");
  });
  await openDialog(page, { format: "webm", fps: 11, duration: 1 });
  const note = page.getByTestId("animation-codec-note");
  await expect(note).toBeVisible();
  await expect(note).toHaveText(/WebM \(VP9\) is unavailable: this browser has no WebCodecs VideoEncoder/);
  await expect(page.getByTestId("animation-export")).toBeDisabled();
  await page.getByTestId("animation-format").selectOption("gif");
  await expect(note).toBeHidden();
  const { bytes } = await exportAnimation(page);
  expect(decodeGif(bytes).frames.length).toBe(12);
});
