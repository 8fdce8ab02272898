// FFD on the GPU against core on the CPU, in one headless Chromium page (issue 17, goal 2): a
// cylinder of about 200,000 vertices deformed per frame by core's kernel in the page and by
// @animlab/three's vertex shader (transform feedback, vertex work only), for the 3×3×3 and
// 5×5×5 Bernstein and the 7×7×7 B-spline lattices; medians of 30 frames. Run: npm run bench, or
// node bench/ffd-gpu.bench.mjs (after npm run build -w @animlab/core -w @animlab/three).
//
// Here Chromium has no GPU: WebGL2 is SwiftShader, a software renderer on the CPU's cores, so
// the "GPU" figures are those of a CPU running the shader; absolute frame times on a real GPU are
// a different matter (a laptop's integrated GPU runs such a vertex shader over 200k vertices in
// well under a millisecond) and must be measured there.
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const folders = {
  "/core/": join(root, "packages/core/dist"),
  "/animlab-three/": join(root, "packages/three/dist"),
  "/zod/": join(root, "node_modules/zod"),
};
const page0 = `<!doctype html><script type="importmap">{"imports":{"zod":"/zod/index.js"}}</script>`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || "/usr/bin/chromium",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--disable-gpu"],
});
try {
  const page = await browser.newPage();
  await page.route("http://bench.invalid/**", (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === "/") return route.fulfill({ body: page0, contentType: "text/html" });
    for (const [prefix, folder] of Object.entries(folders))
      if (path.startsWith(prefix))
        return route.fulfill({
          body: readFileSync(join(folder, path.slice(prefix.length))),
          contentType: "text/javascript",
        });
    return route.fulfill({ status: 404 });
  });
  await page.goto("http://bench.invalid/");
  const renderer = await page.evaluate(() => {
    const gl = document.createElement("canvas").getContext("webgl2");
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  await page.evaluate(
    (params) => {
      globalThis.ffdGpuBenchParams = params;
    },
    {
      segments: 200,
      rings: 1000,
      frames: 30,
      renderer,
      lattices: [
        [2, 2, 2, "bernstein"],
        [4, 4, 4, "bernstein"],
        [6, 6, 6, "bspline"],
      ],
    },
  );
  await page.addScriptTag({
    type: "module",
    content: readFileSync(join(root, "bench/ffdGpuPage.js"), "utf8"),
  });
  const handle = await page.waitForFunction(() => globalThis.ffdGpuBench, undefined, { timeout: 600_000 });
  const { count, results } = await handle.jsonValue();
  console.log(`FFD per frame, ${count} vertices, WebGL2 renderer: ${renderer}`);
  console.log("lattice                  CPU kernel    CPU ms   GPU ms   CPU M/s  GPU M/s  GPU/CPU time");
  for (const r of results) {
    console.log(
      `${r.lattice.padEnd(24)} ${r.kernel.padEnd(12)} ${r.cpuMs.toFixed(2).padStart(7)} ${r.gpuMs.toFixed(2).padStart(8)} ${(count / r.cpuMs / 1e3).toFixed(1).padStart(8)} ${(count / r.gpuMs / 1e3).toFixed(1).padStart(8)} ${(r.gpuMs / r.cpuMs).toFixed(2).padStart(10)}`,
    );
  }
} finally {
  await browser.close();
}
