// The FFD lab's frame on the CPU path against the GPU path, in headless Chromium (issue 17,
// goal 2): how the studio's threshold GPU_DEFORM_VERTICES (packages/studio/src/ffd/gpuDeformPath.ts)
// was measured. For planes of 25k to 1M vertices (binary PLY files opened as the lab's mesh) in
// a 3×3×3 and a 5×5×5 Bernstein lattice bent over two seconds, each path forced in turn
// (window.animlabFfdGpu.force), the timeline is moved to a new time and the page times, from the
// input event, the first picture drawn (a readPixels after
// the draw waits for the renderer) and the complete picture (on the CPU path a large mesh's
// normals come from a worker and are drawn again); beside them the step's own figure from the
// Performance section (CPU: evaluation, normals copy, fold-over, colours, bounds; GPU: the
// upload of the lattice). Medians and spread of 8 frames after 2
// warm-ups. Run after building the studio:
//   (cd packages/studio && npx vite build)   # or ANIMLAB_STUDIO_OUTDIR=/some/dir npx vite build
//   node bench/ffd-gpu-studio.bench.mjs [--sizes 25000,100000] [--lattices 2,4]
// Chromium here has no GPU: WebGL2 is SwiftShader, the vertex shader runs on the same two CPU
// cores as core's kernel, so these are a software renderer's figures; on a real GPU the shader's
// cost is another matter and must be measured there.
import { readFileSync, statSync } from "node:fs";
import { createServer } from "node:http";
import { loadavg } from "node:os";
import { dirname, extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const dist = process.env.ANIMLAB_STUDIO_OUTDIR ?? join(root, "packages/studio/dist");
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1].split(",").map(Number) : fallback;
};
const SIZES = arg("sizes", [25_000, 100_000, 250_000, 500_000, 1_000_000]);
const LATTICES = arg("lattices", [2, 4]);
const FRAMES = 8;
const WARM = 2;

/** A square plane of about `vertices` vertices (side 4, in y = 0) as binary little-endian PLY. */
function planePly(vertices) {
  const side = Math.max(2, Math.round(Math.sqrt(vertices)));
  const count = side * side;
  const faces = 2 * (side - 1) * (side - 1);
  const header = `ply\nformat binary_little_endian 1.0\nelement vertex ${count}\nproperty float x\nproperty float y\nproperty float z\nelement face ${faces}\nproperty list uchar int vertex_indices\nend_header\n`;
  const head = Buffer.from(header, "ascii");
  const body = Buffer.alloc(12 * count + 13 * faces);
  let o = 0;
  for (let i = 0; i < side; i++)
    for (let j = 0; j < side; j++) {
      body.writeFloatLE(4 * (j / (side - 1) - 0.5), o);
      body.writeFloatLE(0, o + 4);
      body.writeFloatLE(4 * (i / (side - 1) - 0.5), o + 8);
      o += 12;
    }
  for (let i = 0; i + 1 < side; i++)
    for (let j = 0; j + 1 < side; j++) {
      const a = i * side + j;
      for (const [p, q, r] of [
        [a, a + side, a + 1],
        [a + 1, a + side, a + side + 1],
      ]) {
        body.writeUInt8(3, o);
        body.writeInt32LE(p, o + 1);
        body.writeInt32LE(q, o + 5);
        body.writeInt32LE(r, o + 9);
        o += 13;
      }
    }
  return { count, buffer: Buffer.concat([head, body]) };
}

const types = {
  ".html": "text/html",
  ".js": "text/javascript",
  ".css": "text/css",
  ".json": "application/json",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".webmanifest": "application/manifest+json",
  ".wasm": "application/wasm",
};
const server = createServer((request, response) => {
  let path = normalize(decodeURIComponent(new URL(request.url, "http://x").pathname));
  if (path.endsWith("/")) path += "index.html";
  const file = join(dist, path);
  try {
    if (!file.startsWith(dist) || !statSync(file).isFile()) throw new Error("missing");
    response.writeHead(200, { "content-type": types[extname(file)] ?? "application/octet-stream" });
    response.end(readFileSync(file));
  } catch {
    response.writeHead(404);
    response.end();
  }
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const base = `http://127.0.0.1:${server.address().port}/`;

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const range = (values) => `${Math.min(...values).toFixed(1)}–${Math.max(...values).toFixed(1)}`;

/** One frame in the page: move the timeline to `time`, time the step, the first and the complete picture. */
async function frame(page, time, path) {
  return page.evaluate(
    async ({ time, path }) => {
      const canvas = document.querySelector('[data-testid="ffd-canvas"]');
      const input = document.querySelector('[data-testid="ffd-time"]');
      const gl = canvas.getContext("webgl2");
      const hooks = window.animlabFfdGpu;
      const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      const before = hooks.frames[path];
      const t0 = performance.now();
      input.value = String(time);
      input.dispatchEvent(new Event("input", { bubbles: true }));
      while (hooks.frames[path] === before) await nextFrame();
      sync();
      const drawn = performance.now() - t0;
      // The step's own figure, as the Performance section reports it ("last step: … ms").
      const text = document.querySelector('[data-testid="ffd-step-time"]').textContent;
      const step = Number(/([\d.]+) ms/.exec(text.replaceAll(",", ""))?.[1] ?? Number.NaN);
      let complete = drawn;
      if (canvas.dataset.normalsPending === "true") {
        // The view publishes data-normals-pending when it draws: "false" is written by the draw
        // that shows the worker's normals.
        while (canvas.dataset.normalsPending === "true") await nextFrame();
        sync();
        complete = performance.now() - t0;
      }
      return { step, drawn, complete, shown: canvas.dataset.deformPath };
    },
    { time, path },
  );
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
});
try {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 800 },
    serviceWorkers: "block",
  });
  const page = await context.newPage();
  await page.goto(base);
  const renderer = await page.evaluate(() => {
    const gl = document.createElement("canvas").getContext("webgl2");
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  console.log(
    `FFD lab frame, CPU path against GPU path; WebGL2 renderer: ${renderer}; load ${loadavg()
      .map((v) => v.toFixed(1))
      .join(" ")}`,
  );
  console.log(
    "ms: the step (Performance section), and from the time change the first picture drawn and the complete picture (CPU: normals landed); median [min–max] of 8 frames",
  );
  await page.getByTestId("lab-ffd").click();
  for (const d of LATTICES) {
    for (const size of SIZES) {
      const scene = {
        version: 1,
        kind: "ffd",
        title: "bench",
        mesh: { type: "builtin", name: "plane", resolution: 8 },
        lattice: { divisions: [d, d, d] },
        animation: { duration: 2, deformers: [{ type: "bend", axis: "s", from: 0, to: 1.2 }] },
      };
      await page.getByTestId("open-file").setInputFiles({
        name: "bench.json",
        mimeType: "application/json",
        buffer: Buffer.from(JSON.stringify(scene)),
      });
      await page.getByTestId("ffd-mesh-stats").filter({ hasText: "81 vertices" }).waitFor();
      const { count, buffer } = planePly(size);
      await page
        .getByTestId("ffd-open-mesh-input")
        .setInputFiles({ name: `plane-${count}.ply`, mimeType: "application/octet-stream", buffer });
      await page
        .getByTestId("ffd-mesh-stats")
        .filter({ hasText: `${count} vertices` })
        .waitFor({ timeout: 120_000 });
      const row = { cpu: null, gpu: null };
      for (const path of ["cpu", "gpu"]) {
        await page.evaluate((p) => window.animlabFfdGpu.force(p), path);
        const frames = [];
        for (let f = 0; f < WARM + FRAMES; f++) {
          const result = await frame(page, 0.1 + (1.8 * f) / (WARM + FRAMES), path);
          if (result.shown !== path) throw new Error(`forced ${path}, drawn ${result.shown}`);
          if (f >= WARM) frames.push(result);
        }
        row[path] = frames;
      }
      await page.evaluate(() => window.animlabFfdGpu.force("auto"));
      const cell = (frames, key) =>
        `${median(frames.map((f) => f[key])).toFixed(1)} [${range(frames.map((f) => f[key]))}]`;
      const ratio = median(row.gpu.map((f) => f.complete)) / median(row.cpu.map((f) => f.complete));
      const drawnRatio = median(row.gpu.map((f) => f.drawn)) / median(row.cpu.map((f) => f.drawn));
      console.log(
        `${d + 1}³, ${String(count).padStart(8)} vertices | CPU step ${cell(row.cpu, "step")}, drawn ${cell(row.cpu, "drawn")}, complete ${cell(row.cpu, "complete")} | GPU step ${cell(row.gpu, "step")}, drawn ${cell(row.gpu, "drawn")} | GPU/CPU drawn ${drawnRatio.toFixed(2)}, complete ${ratio.toFixed(2)}`,
      );
    }
  }
} finally {
  await browser.close();
  server.close();
}
