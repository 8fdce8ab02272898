import { readFileSync } from "node:fs";
import { LatticeAnimation, parseSceneOfKind } from "@animlab/core";
import type { Page } from "@playwright/test";
import { GPU_DEFORM_VERTICES } from "../src/ffd/gpuDeformPath.js";
import { countPixels, readCanvas } from "./canvasPixels.js";
import { controlPoint, meshBlue, openPerformance } from "./ffdHelpers.js";
import { expect, openSceneFile, savedScene, setRange, test } from "./fixtures.js";

// Issue 17, goal 2 in the studio: a mesh of GPU_DEFORM_VERTICES vertices or more deforms in the
// vertex shader (@animlab/three's FfdGpuDeformer), a smaller one on the CPU; the Performance
// section says which and why; without WebGL2 or with a shader that does not compile the CPU
// path takes over, saying so. The GPU's picture is the CPU's (pixel by pixel within a stated
// tolerance) and an exported OBJ is core's deform (the CPU's exact positions, not the GPU's).

/** A bend over two seconds in a 3 x 3 x 3 lattice; the mesh comes from a file. */
const BEND_SCENE = {
  version: 1,
  kind: "ffd",
  title: "GPU bend",
  mesh: { type: "builtin", name: "plane", resolution: 8 },
  lattice: { divisions: [2, 2, 2] },
  animation: { duration: 2, deformers: [{ type: "bend", axis: "s", from: 0, to: 1.2 }] },
};

/**
 * A square plane (side 4, in y = 0) of side x side vertices as binary PLY, and its float32
 * positions in the order the studio's mesh has them: the importer numbers vertices in the order
 * the triangles first use them, so `positions` is in that order (checked: an export is compared
 * with core's deform of it to 1e-6).
 */
function planePly(side: number): { buffer: Buffer; positions: Float32Array } {
  const count = side * side;
  const faces = 2 * (side - 1) * (side - 1);
  const head = Buffer.from(
    `ply\nformat binary_little_endian 1.0\nelement vertex ${count}\nproperty float x\nproperty float y\nproperty float z\nelement face ${faces}\nproperty list uchar int vertex_indices\nend_header\n`,
    "ascii",
  );
  const body = Buffer.alloc(12 * count + 13 * faces);
  const positions = new Float32Array(3 * count);
  let o = 0;
  for (let i = 0; i < side; i++)
    for (let j = 0; j < side; j++) {
      const v = i * side + j;
      positions[3 * v] = 4 * (j / (side - 1) - 0.5);
      positions[3 * v + 2] = 4 * (i / (side - 1) - 0.5);
      for (let a = 0; a < 3; a++) body.writeFloatLE(positions[3 * v + a]!, o + 4 * a);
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
        body.writeInt32LE(p!, o + 1);
        body.writeInt32LE(q!, o + 5);
        body.writeInt32LE(r!, o + 9);
        o += 13;
      }
    }
  const order: number[] = [];
  const seen = new Uint8Array(count);
  for (let f = 0; f < faces; f++)
    for (let c = 0; c < 3; c++) {
      const v = body.readInt32LE(12 * count + 13 * f + 1 + 4 * c);
      if (!seen[v]) {
        seen[v] = 1;
        order.push(v);
      }
    }
  const used = new Float32Array(3 * order.length);
  for (const [i, v] of order.entries()) used.set(positions.subarray(3 * v, 3 * v + 3), 3 * i);
  return { buffer: Buffer.concat([head, body]), positions: used };
}

/** The path the lab shows on its canvas and the window hooks' picture counts. */
async function gpuState(page: Page): Promise<{ path?: string; reason?: string; gpu: number; cpu: number }> {
  return page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="ffd-canvas"]')!;
    const hooks = (window as unknown as { animlabFfdGpu: { frames: { gpu: number; cpu: number } } })
      .animlabFfdGpu;
    return {
      path: canvas.dataset.deformPath,
      reason: canvas.dataset.deformPathReason,
      gpu: hooks.frames.gpu,
      cpu: hooks.frames.cpu,
    };
  });
}

async function force(page: Page, mode: "cpu" | "gpu" | "auto"): Promise<void> {
  await page.evaluate(
    (m) => (window as unknown as { animlabFfdGpu: { force(m: string): void } }).animlabFfdGpu.force(m),
    mode,
  );
}

async function fault(page: Page, kind: "none" | "noWebgl2" | "shaderError"): Promise<void> {
  await page.evaluate(
    (k) => (window as unknown as { animlabFfdGpu: { fault(k: string): void } }).animlabFfdGpu.fault(k),
    kind,
  );
}

/**
 * The canvas's picture once `path` has drawn a picture after `after` pictures and two reads
 * in a row agree (the drawing is complete: a CPU step's normals landed, the renderer finished).
 */
async function settledPicture(page: Page, path: "cpu" | "gpu", after: number): Promise<Uint8Array> {
  let last = "";
  let picture: Uint8Array = new Uint8Array(0);
  await expect
    .poll(
      async () => {
        const state = await gpuState(page);
        const pending = await page.getByTestId("ffd-canvas").getAttribute("data-normals-pending");
        if (state.path !== path || state[path] <= after || pending === "true") return false;
        const image = await readCanvas(page.getByTestId("ffd-canvas"));
        const same = image.url === last;
        last = image.url;
        picture = new Uint8Array(image.rgba);
        return same;
      },
      { timeout: 120_000 },
    )
    .toBe(true);
  return picture;
}

test("a mesh over the threshold deforms on the GPU: the CPU path's picture, and an exported OBJ that is core's deform", async ({
  studio: page,
}) => {
  test.setTimeout(600_000);
  const side = Math.ceil(Math.sqrt(GPU_DEFORM_VERTICES));
  const { buffer, positions: rest } = planePly(side);
  const vertices = side * side;
  await page.getByTestId("lab-ffd").click();
  await openSceneFile(page, "bend.json", BEND_SCENE);
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("81 vertices");
  await page
    .getByTestId("ffd-open-mesh-input")
    .setInputFiles({ name: "plane.ply", mimeType: "application/octet-stream", buffer });
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText(`${vertices} vertices`, {
    timeout: 120_000,
  });
  await setRange(page.getByTestId("ffd-time"), [1]);
  await expect(page.getByTestId("ffd-canvas")).toHaveAttribute("data-deform-path", "gpu", {
    timeout: 60_000,
  });
  await expect(page.getByTestId("ffd-canvas")).toHaveAttribute("data-deform-path-reason", "aboveThreshold");
  await openPerformance(page);
  await expect(page.getByTestId("ffd-deform-path")).toContainText(
    `deformed on the GPU: ${vertices.toLocaleString("en")} vertices, at or over the GPU threshold of ${GPU_DEFORM_VERTICES.toLocaleString("en")}`,
  );
  await expect(page.getByTestId("ffd-step-time")).toContainText("to send the lattice to the GPU");
  const gpuPicture = await settledPicture(page, "gpu", 0);
  // Once the picture is still, the CPU's positions are core's deform of the shown time, bit
  // for bit (what picking, the tooltip and exports read).
  await expect
    .poll(() =>
      page
        .getByTestId("ffd-canvas")
        .evaluate((c) => (c as unknown as { ffdTestHooks: { pending(): boolean } }).ffdTestHooks.pending()),
    )
    .toBe(false);
  const compared = await page.getByTestId("ffd-canvas").evaluate((c) =>
    (
      c as unknown as {
        ffdTestHooks: { compareWithSynchronous(): { mismatches: number; moved: number; vertices: number } };
      }
    ).ffdTestHooks.compareWithSynchronous(),
  );
  expect(compared.vertices).toBe(vertices);
  expect(compared.mismatches).toBe(0);
  expect(compared.moved).toBeGreaterThan(vertices / 2);
  await expect(page.getByTestId("ffd-step-time")).toContainText("once the picture is still");

  // The same scene and time drawn from the CPU's positions (the path forced off).
  const before = (await gpuState(page)).cpu;
  await force(page, "cpu");
  const cpuPicture = await settledPicture(page, "cpu", before);
  await expect(page.getByTestId("ffd-deform-path")).toContainText("deformed on the CPU: forced by a test");
  // Tolerance: the GPU's normals are cof(J) n of the rest normals, the CPU's are recomputed from
  // the deformed triangles, so shading may differ by a few levels; positions agree to float32, so
  // coverage differs at most along a silhouette. Stated: no more than 0.5 % of the pixels differ
  // by more than 16 of 255 in a channel, and the mean difference is under 1 level.
  // Both pictures show the lit mesh (its blue, over thousands of pixels).
  const blue = [countPixels(gpuPicture, meshBlue), countPixels(cpuPicture, meshBlue)];
  expect(Math.min(...blue)).toBeGreaterThan(2000);
  let differing = 0;
  let total = 0;
  for (let i = 0; i < gpuPicture.length; i += 4) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(gpuPicture[i + c]! - cpuPicture[i + c]!);
      total += d;
      worst = Math.max(worst, d);
    }
    if (worst > 16) differing++;
  }
  const pixels = gpuPicture.length / 4;
  console.log(
    `GPU against CPU picture (${blue.join(" and ")} mesh pixels): ${differing} of ${pixels} pixels differ by more than 16/255; mean difference ${(total / (3 * pixels)).toFixed(3)}/255`,
  );
  expect(differing / pixels).toBeLessThan(0.005);
  expect(total / (3 * pixels)).toBeLessThan(1);
  await force(page, "auto");
  await expect(page.getByTestId("ffd-canvas")).toHaveAttribute("data-deform-path", "gpu");

  // Exported OBJ at t = 1 with the GPU path on: core's deform of the rest mesh (float32, 1e-6).
  const scene = parseSceneOfKind(await savedScene(page), "ffd");
  const [obj] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("ffd-export-obj").click(),
  ]);
  const exported = readFileSync((await obj.path())!, "utf8")
    .split("\n")
    .filter((line) => line.startsWith("v "))
    .flatMap((line) => line.slice(2).trim().split(/\s+/).map(Number));
  const animation = new LatticeAnimation(scene, rest);
  animation.setTime(1);
  const expected = animation.ffd.deform(animation.ffd.bind(rest), new Float32Array(rest.length));
  expect(exported).toHaveLength(expected.length);
  let worst = 0;
  for (let i = 0; i < expected.length; i++) worst = Math.max(worst, Math.abs(exported[i]! - expected[i]!));
  expect(worst).toBeLessThan(1e-6);

  // A gizmo drag of the centre control point with the GPU path on: the CPU's positions are
  // settled at the press and drawn while dragging (core's incremental update); after the
  // release the GPU draws the stored move and the CPU's positions catch up, bit for bit.
  const [x, y] = await controlPoint(page, 13);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toContainText("Selected: P");
  const boundsBefore = await page.getByTestId("ffd-bounds").textContent();
  const drawnBefore = await gpuState(page);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let move = 1; move <= 5; move++) await page.mouse.move(x + 2 * move, y - 6 * move);
  await expect
    .poll(async () => (await gpuState(page)).cpu, { timeout: 60_000 })
    .toBeGreaterThan(drawnBefore.cpu);
  await page.mouse.up();
  await expect
    .poll(async () => page.getByTestId("ffd-bounds").textContent(), { timeout: 60_000 })
    .not.toBe(boundsBefore);
  await expect(page.getByTestId("ffd-canvas")).toHaveAttribute("data-deform-path", "gpu");
  await expect
    .poll(async () => (await gpuState(page)).gpu, { timeout: 60_000 })
    .toBeGreaterThan(drawnBefore.gpu);
  await expect
    .poll(
      () =>
        page
          .getByTestId("ffd-canvas")
          .evaluate((c) => (c as unknown as { ffdTestHooks: { pending(): boolean } }).ffdTestHooks.pending()),
      { timeout: 60_000 },
    )
    .toBe(false);
  const dragged = await page.getByTestId("ffd-canvas").evaluate((c) =>
    (
      c as unknown as {
        ffdTestHooks: { compareWithSynchronous(): { mismatches: number; vertices: number } };
      }
    ).ffdTestHooks.compareWithSynchronous(),
  );
  expect(dragged).toMatchObject({ mismatches: 0, vertices });
});

test("a small mesh stays on the CPU; without WebGL2, or when the shader does not compile, the GPU path falls back and says why", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-ffd").click();
  await openSceneFile(page, "bend.json", BEND_SCENE);
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("81 vertices");
  await openPerformance(page);
  const canvas = page.getByTestId("ffd-canvas");
  await expect(canvas).toHaveAttribute("data-deform-path", "cpu");
  await expect(canvas).toHaveAttribute("data-deform-path-reason", "belowThreshold");
  await expect(page.getByTestId("ffd-deform-path")).toHaveText(
    `deformed on the CPU: 81 vertices, under the GPU threshold of ${GPU_DEFORM_VERTICES.toLocaleString("en")}`,
  );
  // Forced onto the GPU, the small mesh is drawn by the shader…
  const before = (await gpuState(page)).gpu;
  await force(page, "gpu");
  await expect(canvas).toHaveAttribute("data-deform-path", "gpu");
  await expect.poll(async () => (await gpuState(page)).gpu).toBeGreaterThan(before);
  await expect(page.getByTestId("ffd-deform-path")).toContainText("deformed on the GPU: forced by a test");
  // …until its context is not WebGL2 …
  await fault(page, "noWebgl2");
  await expect(canvas).toHaveAttribute("data-deform-path-reason", "noWebgl2");
  await expect(page.getByTestId("ffd-deform-path")).toContainText(
    "deformed on the CPU: this browser gives the view no WebGL2",
  );
  // … or the shader fails to compile (a #error in it: three.js's check of the program finds it).
  await fault(page, "none");
  await expect(canvas).toHaveAttribute("data-deform-path", "gpu");
  const cpuBefore = (await gpuState(page)).cpu;
  await fault(page, "shaderError");
  await expect(canvas).toHaveAttribute("data-deform-path-reason", "shaderFailed", { timeout: 30_000 });
  await expect(page.getByTestId("ffd-deform-path")).toContainText(
    "deformed on the CPU: the deforming vertex shader did not compile",
  );
  // The CPU's positions are drawn again.
  await expect.poll(async () => (await gpuState(page)).cpu).toBeGreaterThan(cpuBefore);
  await fault(page, "none");
  await expect(canvas).toHaveAttribute("data-deform-path", "gpu");
  await force(page, "auto");
  await expect(canvas).toHaveAttribute("data-deform-path-reason", "belowThreshold");
});
