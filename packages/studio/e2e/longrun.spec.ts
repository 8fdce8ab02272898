import { readdirSync } from "node:fs";
import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";

// Long running: every animated example (motion, morph, FFD) plays without its heap growing
// (10,000 frames for one example of each 2D code path, see framesFor). The page runs on Playwright's fake clock, so 10,000 animation frames
// (16 ms each) pass in one call instead of 167 s; the heap is read after a forced full GC
// (CDP HeapProfiler.collectGarbage, --expose-gc for window.gc) after a tenth of the frames and
// at the end. A growth over the bound must repeat over as many frames again to fail (a leak
// does; a one-time allocation such as a late JIT tier-up under load does not).
// Path scenes do not play (they have no timeline), so they are not in this list.

/**
 * Largest heap growth allowed from frame 1,000 to frame 10,000, in bytes. A leak of one small
 * object per frame (an SVG node, a listener, a 100-byte array) would add 0.9 MB or more over
 * those 9,000 frames; the studio's steady state stays within a few kB of noise.
 */
const MAX_HEAP_GROWTH_BYTES = 512 * 1024;
const FRAME_MS = 16; // the fake clock's animation-frame interval
/**
 * Frames played per example. Playing all 18 animated examples for 10,000 frames takes about
 * 17 minutes here (the FFD lab draws every frame with three.js in Chromium's software WebGL,
 * about 57 ms a frame; the 3D motion 22 ms; the 2D labs 2-4 ms), too long for every `npm test`.
 * So by default one example of each 2D code path plays the full 10,000 frames (the car on its
 * road: arc-length motion; the walk cycle: four keyframes, smooth timing; the apple and jar:
 * intrinsic blending), and every other example plays 1,000 frames (heap read at 100 and
 * 1,000), which still catches a leak of a kilobyte a frame but not a 100-byte one.
 * LONGRUN_FULL=1 plays every example the full 10,000 frames.
 */
const FULL_RUN = new Set(["motion-car-road", "morph-walk-cycle", "morph-apple-jar"]);
const framesFor = (id: string) => (process.env.LONGRUN_FULL === "1" || FULL_RUN.has(id) ? 10_000 : 1_000);

test.use({
  launchOptions: {
    executablePath: process.env.CHROMIUM_PATH ?? "/usr/bin/chromium",
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--enable-unsafe-swiftshader",
      "--use-angle=swiftshader",
      "--js-flags=--expose-gc",
    ],
  },
});

const examplesDir = new URL("../../../examples/", import.meta.url);
const ANIMATED = readdirSync(examplesDir)
  .filter((name) => /^(motion|morph|ffd)-.*\.json$/.test(name))
  .map((name) => name.replace(/\.json$/, ""))
  .sort();

/** Used JS heap after a full garbage collection (CDP), in bytes. */
async function heapAfterGc(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("HeapProfiler.enable");
  for (let i = 0; i < 3; i++) {
    await page.evaluate(() => (window as unknown as { gc?: () => void }).gc?.());
    await cdp.send("HeapProfiler.collectGarbage");
  }
  const { usedSize } = await cdp.send("Runtime.getHeapUsage");
  await cdp.detach();
  return usedSize;
}

/** Advances the fake clock by `frames` animation frames, in chunks; returns the frames seen. */
async function playFrames(page: Page, frames: number): Promise<void> {
  const chunk = 500;
  for (let done = 0; done < frames; done += chunk)
    await page.clock.runFor(Math.min(chunk, frames - done) * FRAME_MS);
}

// A full run of an FFD example is 10,000 software-WebGL frames (about 10 minutes on its own).
test.describe.configure({ timeout: process.env.LONGRUN_FULL === "1" ? 3_600_000 : 600_000 });

test.beforeEach(async ({ page }) => {
  await page.clock.install();
});

for (const id of ANIMATED) {
  test(`${id} plays ${framesFor(id)} frames without heap growth`, async ({ studio: page }) => {
    await page.getByTestId("examples").selectOption(id);
    const kind = id.split("-")[0]!;
    await expect(page.locator(".studio")).toHaveAttribute("data-lab", kind);
    // A frame counter beside the lab's own loop: proof that the frames were really produced.
    await page.evaluate(() => {
      const w = window as unknown as { __frames: number };
      w.__frames = 0;
      const count = () => {
        w.__frames++;
        requestAnimationFrame(count);
      };
      requestAnimationFrame(count);
    });
    if (kind === "ffd") {
      await expect(page.locator(".ffd-stage canvas, canvas").first()).toBeVisible();
      await page.getByTestId("ffd-play").click();
      await expect(page.getByTestId("ffd-play")).toHaveText("Pause");
    } else {
      await page.getByTestId("loop").check();
      await page.getByTestId("play").click();
    }
    const readout = kind === "ffd" ? page.getByTestId("ffd-time-readout") : page.getByTestId("time-display");
    const before = await readout.textContent();

    const total = framesFor(id);
    await playFrames(page, total / 10);
    const at1000 = await heapAfterGc(page);
    await playFrames(page, total - total / 10);
    const at10000 = await heapAfterGc(page);

    const frames = await page.evaluate(() => (window as unknown as { __frames: number }).__frames);
    expect(frames).toBeGreaterThanOrEqual(total);
    await expect(readout).not.toHaveText(before ?? "");
    if (kind === "ffd") await expect(page.getByTestId("ffd-play")).toHaveText("Pause");
    const growth = at10000 - at1000;
    console.log(
      `${id}: heap ${at1000} B at frame ${total / 10}, ${at10000} B at ${total} (growth ${growth} B)`,
    );
    if (growth < MAX_HEAP_GROWTH_BYTES) return;
    // Over the bound: a leak grows again in the next window of as many frames; a one-time
    // allocation (a late tier-up of the JIT under load, a cache filled once) does not. The
    // bound per frame stays the same, only what does not repeat is forgiven.
    await playFrames(page, total - total / 10);
    const later = await heapAfterGc(page);
    console.log(`${id}: ${later} B after ${2 * total - total / 10} frames (growth ${later - at10000} B)`);
    expect(later - at10000).toBeLessThan(MAX_HEAP_GROWTH_BYTES);
  });
}
