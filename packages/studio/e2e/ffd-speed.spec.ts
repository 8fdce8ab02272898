import type { Page } from "@playwright/test";
import { readCanvas } from "./canvasPixels.js";
import { controlPoint, forceCpuDeformation } from "./ffdHelpers.js";
import { expect, openSceneFile, setRange, test } from "./fixtures.js";

// The browser's deformation step on a 200k-vertex mesh (issue 5's goal: under 10 ms with a
// 3 x 3 x 3 lattice), split into its parts as the FFD lab reports them (ffd-step-time): on
// the main thread core's evaluation (its WebAssembly SIMD kernel, which also grows the bounds
// in the same pass), the copy of the positions for the normals worker, the fold-over test
// (deferred for a mesh this large), colours and bounds; apart, the worker's normals. (With a
// JavaScript kernel the step is split with a worker: ffd-split.spec.ts; the split columns are
// then filled.) The numbers are logged and attached, not asserted: this machine's two cores
// are shared.

/** A 448 x 448 plane (200,704 vertices) in a 3 x 3 x 3 lattice, bent over two seconds. */
const PLANE_SCENE = {
  version: 1,
  kind: "ffd",
  title: "200k plane",
  mesh: { type: "builtin", name: "plane", resolution: 447 },
  lattice: { divisions: [2, 2, 2] },
  animation: {
    duration: 2,
    deformers: [{ type: "bend", axis: "s", from: 0, to: 1.2 }],
  },
};

interface Step {
  total: number;
  /** Normals computed in a worker (off the main thread), ms. */
  worker: number;
  evaluate: number;
  normals: number;
  foldOver: number;
  colors: number;
  bounds: number;
  /** The deformation worker's half of the evaluation, ms (0 if the step was not split). */
  splitWorker: number;
  /** From the step's start until its positions are complete, ms (0 if not split). */
  complete: number;
  /** Of it: until the worker started; from the worker's end until the main thread took the reply. */
  toWorker: number;
  back: number;
}

async function lastStep(page: Page): Promise<Step> {
  // The panel writes a true minus sign (ui/format.ts); the numbers are read with an ASCII one.
  const text = ((await page.getByTestId("ffd-step-time").textContent()) ?? "").replaceAll("\u2212", "-");
  const match =
    /last step: ([\d.]+) ms = evaluate ([\d.]+) \+ normals ([\d.]+) \+ fold-over ([\d.]+) \+ colours ([\d.]+) \+ bounds ([\d.]+)/.exec(
      text,
    );
  if (!match) throw new Error(`no step timings in "${text}"`);
  const [total, evaluate, normals, foldOver, colors, bounds] = match.slice(1).map(Number) as number[];
  const worker = /normals in a worker: ([\d.]+) ms/.exec(text);
  const split =
    /in a worker \(([\d.]+) ms there\), complete after ([\d.]+) ms \(worker started after ([\d.-]+) ms, its reply waited ([\d.-]+) ms\)/.exec(
      text,
    );
  return {
    total: total!,
    worker: worker ? Number(worker[1]) : 0,
    evaluate: evaluate!,
    normals: normals!,
    foldOver: foldOver!,
    colors: colors!,
    bounds: bounds!,
    splitWorker: split ? Number(split[1]) : 0,
    complete: split ? Number(split[2]) : 0,
    toWorker: split ? Number(split[3]) : 0,
    back: split ? Number(split[4]) : 0,
  };
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;
/** Every value, sorted, and how many are under 10 ms. */
const spread = (values: number[]) =>
  `${[...values]
    .sort((a, b) => a - b)
    .map((v) => v.toFixed(1))
    .join(" ")} (${values.filter((v) => v < 10).length} of ${values.length} under 10 ms)`;

test("the deformation step of a 200k-vertex mesh in a 3 x 3 x 3 lattice, part by part", async ({
  studio: page,
}, testInfo) => {
  test.setTimeout(300_000);
  await page.getByTestId("lab-ffd").click();
  // The CPU step is what this spec measures: a 200,704-vertex mesh would deform in the vertex
  // shader (ffd/gpuDeformPath.ts, from 100,000 vertices on a small Bernstein lattice).
  await forceCpuDeformation(page);
  await openSceneFile(page, "plane.json", PLANE_SCENE);
  await expect(page.getByTestId("ffd-mesh-stats")).toContainText("200704 vertices", { timeout: 60_000 });
  // Core's WebAssembly SIMD kernel runs in the built page (its policy allows 'wasm-unsafe-eval').
  await expect(page.getByTestId("ffd-deform-time")).toContainText("(WebAssembly SIMD)");
  const lines: string[] = [];
  for (const [showFoldOver, frames] of [
    [true, 9],
    [false, 31],
  ] as const) {
    await page.getByTestId("ffd-show-foldover").setChecked(showFoldOver);
    const steps: Step[] = [];
    for (let frame = 1; frame <= frames; frame++) {
      const before = await page.getByTestId("ffd-bounds").textContent();
      await setRange(page.getByTestId("ffd-time"), [(frame * 1.8) / frames]);
      await expect
        .poll(async () => page.getByTestId("ffd-bounds").textContent(), { timeout: 30_000 })
        .not.toBe(before);
      // A mesh this large gets its normals from a worker, shortly after the step.
      await expect(page.getByTestId("ffd-canvas")).toHaveAttribute("data-normals-pending", "false", {
        timeout: 30_000,
      });
      await expect(page.getByTestId("ffd-step-time")).toContainText("normals in a worker");
      const step = await lastStep(page);
      // The parts add up to the total (to the panel's rounding).
      const sum = step.evaluate + step.normals + step.foldOver + step.colors + step.bounds;
      expect(Math.abs(sum - step.total)).toBeLessThan(0.35);
      steps.push(step);
    }
    const parts = (
      [
        "total",
        "evaluate",
        "normals",
        "foldOver",
        "colors",
        "bounds",
        "splitWorker",
        "complete",
        "toWorker",
        "back",
        "worker",
      ] as const
    )
      .map((key) => `${key} ${median(steps.map((s) => s[key])).toFixed(1)}`)
      .join(" · ");
    lines.push(`fold-over ${showFoldOver ? "on" : "off"}, median of ${frames} frames (ms): ${parts}`);
    lines.push(`  totals, sorted: ${spread(steps.map((s) => s.total))}`);
  }
  // Dragging a control point with the gizmo: each pointer move is one step (core's incremental
  // update X += B_ijk dP of every vertex, then normals, colours and a bounds pass).
  const drags: Step[] = [];
  const [x, y] = await controlPoint(page, 13);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toContainText("Selected: P");
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let move = 1; move <= 15; move++) {
    const before = await page.getByTestId("ffd-step-time").textContent();
    await page.mouse.move(x + move, y - 3 * move);
    await expect.poll(async () => page.getByTestId("ffd-step-time").textContent()).not.toBe(before);
    drags.push(await lastStep(page));
  }
  await page.mouse.up();
  await expect(page.getByTestId("ffd-deform-time")).toContainText("last drag update");
  lines.push(
    `gizmo drag, median of ${drags.length} moves (ms): total ${median(drags.map((s) => s.total)).toFixed(1)} · update ${median(drags.map((s) => s.evaluate)).toFixed(1)} · bounds ${median(drags.map((s) => s.bounds)).toFixed(1)}`,
    `  totals, sorted: ${spread(drags.map((s) => s.total))}`,
  );
  // The worker's normals light the mesh: the bent plane shows in shades of its blue.
  const { rgba } = await readCanvas(page.getByTestId("ffd-canvas"));
  const blues = new Set<number>();
  for (let i = 0; i < rgba.length; i += 4)
    if (rgba[i + 2]! > rgba[i]! + 25 && rgba[i + 2]! > 120) blues.add(rgba[i + 2]!);
  const shades = blues.size;
  expect(shades).toBeGreaterThan(20);
  await page.getByTestId("ffd-canvas").screenshot({ path: testInfo.outputPath("plane.png") });
  const load = await import("node:os").then((os) =>
    os
      .loadavg()
      .map((v) => v.toFixed(2))
      .join(" "),
  );
  lines.push(`load average (1, 5, 15 min): ${load}`);
  const result = lines.join("\n");
  console.log(result);
  await testInfo.attach("ffd-step-timings", { body: result, contentType: "text/plain" });
});
