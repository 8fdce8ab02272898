// Takes the README screenshots of the studio at 1280 x 800: docs/images/studio-path-lab.png, the
// Path lab on its default scene with the pointer on segment 2 (so the Explain panel and the
// highlighted segment show), and docs/images/studio-motion-lab.png, the Motion lab on the car
// road (motion-car-road) mid-animation; then every lab on its default scene at a phone's, a
// tablet's and a laptop's size: docs/images/studio/<lab>-<width>x<height>.png (the first-step
// hints dismissed), in the light and the dark theme (…-dark.png). Run
// `npm run build -w @animlab/studio` first, then `npm run screenshot -w @animlab/studio`.
import { mkdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { preview } from "vite";

const studio = join(dirname(fileURLToPath(import.meta.url)), "..");
const output = join(studio, "../../docs/images/studio-path-lab.png");
const motionOutput = join(studio, "../../docs/images/studio-motion-lab.png");
const sizesOutput = join(studio, "../../docs/images/studio");
const SIZES = [
  [390, 844],
  [1024, 768],
  [1440, 900],
];
const LABS = ["path", "motion", "morph", "ffd"];
/** Each size in the light theme, then in the dark one (prefers-color-scheme: dark): <lab>-<w>x<h>-dark.png. */
const SCHEMES = ["light", "dark"];
/** Runs in the page before the studio: the first-step hints are dismissed (a clean canvas). */
const dismissFirstSteps = () => {
  localStorage.setItem("animlab.studio.firstStepDismissed.v1", '["path","motion","morph","ffd"]');
};
/** The Motion lab's picture is taken at this time of the car's 6 s drive (cruising). */
const MOTION_TIME = 2.6;
const port = Number(process.env.PORT ?? 4179);

const server = await preview({ root: studio, preview: { port, strictPort: true, host: "127.0.0.1" } });
let browser;
try {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  await page.addInitScript(dismissFirstSteps);
  await page.goto(`http://127.0.0.1:${port}/`);
  await page.locator("circle.control-point").nth(7).waitFor();
  // Point at segment 2 (core draws 48 chords per segment).
  const points = (await page.locator("polyline.curve").getAttribute("points")).split(" ");
  const at = points[2 * 48 + 20].split(",").map(Number);
  const [x, y] = await page.locator('[data-testid="path-view"]').evaluate((svg, [vx, vy]) => {
    const p = new DOMPoint(vx, vy).matrixTransform(svg.getScreenCTM());
    return [p.x, p.y];
  }, at);
  await page.mouse.move(x, y);
  await page.locator("polyline.highlight").waitFor();
  mkdirSync(dirname(output), { recursive: true });
  await page.screenshot({ path: output });
  console.log(`wrote ${output}`);

  // The Motion lab opens on the car road; the scrubber puts the car mid-way.
  await page.mouse.move(0, 0);
  await page.locator('[data-testid="lab-motion"]').click();
  await page.locator("circle.arc-length-marker").nth(24).waitFor();
  await page.locator('[data-testid="scrubber"]').evaluate((input, time) => {
    input.value = String(time);
    input.dispatchEvent(new Event("input", { bubbles: true }));
  }, MOTION_TIME);
  await page
    .locator('[data-testid="time-display"]')
    .filter({ hasText: `${MOTION_TIME.toFixed(2)} s` })
    .waitFor();
  await page.screenshot({ path: motionOutput });
  console.log(`wrote ${motionOutput}`);

  // Every lab at three sizes.
  mkdirSync(sizesOutput, { recursive: true });
  for (const scheme of SCHEMES) {
    for (const [width, height] of SIZES) {
      const context = await browser.newContext({
        viewport: { width, height },
        deviceScaleFactor: 1,
        colorScheme: scheme,
      });
      await context.addInitScript(dismissFirstSteps);
      const sized = await context.newPage();
      await sized.goto(`http://127.0.0.1:${port}/`);
      await sized.locator("circle.control-point").nth(7).waitFor();
      for (const lab of LABS) {
        await sized.locator(`[data-testid="lab-${lab}"]`).click();
        await sized.locator(`.studio[data-lab="${lab}"]`).waitFor();
        if (lab === "ffd") {
          await sized.locator('[data-testid="ffd-view-host"] canvas').waitFor();
          // The mesh is built off the main thread: wait until its statistics are shown.
          await sized.locator('[data-testid="ffd-mesh-stats"]').filter({ hasText: "vertices" }).waitFor();
        }
        // Two animation frames: the lab has drawn (WebGL included) before the picture is taken.
        await sized.evaluate(
          () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
        );
        const suffix = scheme === "dark" ? "-dark" : "";
        const file = join(sizesOutput, `${lab}-${width}x${height}${suffix}.png`);
        await sized.screenshot({ path: file });
        console.log(`wrote ${file}`);
      }
      await context.close();
    }
  }
} finally {
  await browser?.close();
  await server.close();
}
