import { containerOf, probeVideo, readAviHeader } from "../../../scripts/test/media.js";
import { expect, exportAnimation, openAnimationDialog, setAnimationSettings, test } from "./fixtures.js";

// Issue 13 §2: "Export animation…" offers AVI (Motion JPEG: each frame the canvas as a JPEG, in
// a RIFF AVI written by src/export/aviWriter.ts, no WebCodecs needed). The download is decoded on
// the Node side by the bundled ffmpeg and its RIFF headers are read.

test("exports the τ sweep as AVI (Motion JPEG): ffmpeg decodes 12 frames at 11 fps, the headers agree", async ({
  studio: page,
}) => {
  await openAnimationDialog(page, "tension");
  await setAnimationSettings(page, {
    format: "avi",
    fps: 11,
    duration: 1,
    width: 320,
    height: 240,
    loop: false,
  });
  await expect(page.getByTestId("animation-summary")).toHaveText("12 frames · 320 × 240 px · 1 s at 11 fps");
  await expect(page.getByTestId("animation-codec-note")).toBeHidden();
  const { name, bytes, path } = await exportAnimation(page);
  expect(name).toBe("cardinal-spline-through-eight-control-points-tau-0-5-tension.avi");
  expect(containerOf(bytes)).toBe("avi");
  const probe = probeVideo(path);
  expect(probe).toMatchObject({ codec: "mjpeg", width: 320, height: 240, frameCount: 12, fps: 11 });
  expect(probe.distinctFrames).toBeGreaterThan(6);
  expect(readAviHeader(bytes)).toMatchObject({
    totalFrames: 12,
    width: 320,
    height: 240,
    handler: "MJPG",
    rate: 11,
    scale: 1,
    length: 12,
    frameChunks: 12,
  });
  await expect(page.getByTestId("animation-status")).toHaveText(`Exported ${name} (12 frames, 320 × 240 px)`);
});
