import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import type { Page } from "@playwright/test";
import { decodeImage, type Rgba } from "./canvasPixels.js";
import { openFfdExample } from "./ffdHelpers.js";
import { expect, openSceneFile, test } from "./fixtures.js";

// Issue 14 item 3: the studio's FFD view and `animlab render` draw one three.js picture
// (@animlab/three's FfdPicture: lights, material, lattice, camera placement, field of view), so
// the same scene at the same size and camera gives the same pixels. The studio's side is the
// view's ffdPictureFrame hook (the picture alone, without the studio's grid, gizmo and marker,
// drawn at the CLI's size by a renderer made as the CLI's page makes it); the CLI's is the PNG
// of `animlab render scene.json -o x.png --size WxH`. Both run three.js in Chromium, but in two
// browsers (Playwright's and the one the CLI starts) and from two computations of the vertices
// and normals (the studio's deform step and normals worker; core in Node), so a few pixels on
// antialiased edges may differ by rounding. The comparison counts what is drawn: the pixels that
// are not the background in either picture, and how many of them agree within TOLERANCE.

const root = resolve(import.meta.dirname, "../../..");
const cli = join(root, "packages/cli/dist/bin.js");
const [WIDTH, HEIGHT] = [480, 360];
/** Two pixels agree when no channel differs by more than this (of 255). */
const TOLERANCE = 8;

interface Comparison {
  /** Pixels not of the background colour in either picture. */
  drawn: number;
  /** Of those, the share (0..1) whose channels all agree within TOLERANCE. */
  drawnWithin: number;
  /** Mean absolute difference per channel (RGB, 0..255) over the drawn pixels. */
  drawnMeanDifference: number;
  /** Mean absolute difference per channel over the whole picture. */
  meanDifference: number;
  /** Share of all pixels within TOLERANCE. */
  within: number;
  /** Pixels that differ at all (any channel). */
  differing: number;
}

function compare(a: Rgba, b: Rgba): Comparison {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  const background = [a.rgba[0]!, a.rgba[1]!, a.rgba[2]!];
  let drawn = 0;
  let drawnWithin = 0;
  let drawnSum = 0;
  let sum = 0;
  let within = 0;
  let differing = 0;
  const pixels = a.width * a.height;
  for (let i = 0; i < 4 * pixels; i += 4) {
    let largest = 0;
    let total = 0;
    let isBackground = true;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.rgba[i + c]! - b.rgba[i + c]!);
      largest = Math.max(largest, d);
      total += d;
      if (a.rgba[i + c] !== background[c] || b.rgba[i + c] !== background[c]) isBackground = false;
    }
    sum += total;
    if (largest > 0) differing++;
    if (largest <= TOLERANCE) within++;
    if (isBackground) continue;
    drawn++;
    drawnSum += total;
    if (largest <= TOLERANCE) drawnWithin++;
  }
  return {
    drawn,
    drawnWithin: drawnWithin / drawn,
    drawnMeanDifference: drawnSum / (3 * drawn),
    meanDifference: sum / (3 * pixels),
    within: within / pixels,
    differing,
  };
}

/** The studio's picture of the shown scene at WIDTH × HEIGHT once no deform step or normals computation is out. */
async function studioPicture(page: Page): Promise<Rgba> {
  const canvas = page.getByTestId("ffd-canvas");
  const frame = () =>
    canvas.evaluate(
      (node, [width, height]) =>
        (node as unknown as { ffdPictureFrame(width: number, height: number): string }).ffdPictureFrame(
          width!,
          height!,
        ),
      [WIDTH, HEIGHT],
    );
  // Settled: no split step out, no normals waiting, and two pictures in a row the same.
  let last = "";
  await expect
    .poll(async () => {
      const settled = await canvas.evaluate(
        (node) =>
          !(node as unknown as { ffdTestHooks: { pending(): boolean } }).ffdTestHooks.pending() &&
          (node as HTMLCanvasElement).dataset.normalsPending === "false",
      );
      if (!settled) return false;
      const next = await frame();
      const same = next === last;
      last = next;
      return same;
    })
    .toBe(true);
  return decodeImage(page, last);
}

/** `animlab render <scene> -o x.png --size WIDTHxHEIGHT`, decoded in the page. */
async function cliPicture(page: Page, scene: string): Promise<Rgba> {
  const dir = mkdtempSync(join(tmpdir(), "ffd-same-picture-"));
  try {
    const out = join(dir, "picture.png");
    execFileSync("node", [cli, "render", scene, "-o", out, "--size", `${WIDTH}x${HEIGHT}`, "-q"]);
    return decodeImage(page, `data:image/png;base64,${readFileSync(out).toString("base64")}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * Checks that `studio` and the CLI's picture of `file` agree (see compare), and that the same
 * comparison fails for the scene with its camera turned by 3 degrees.
 */
async function expectSamePicture(page: Page, name: string, file: string, studio: Rgba): Promise<Comparison> {
  const result = compare(studio, await cliPicture(page, file));
  console.log(`${name}: ${JSON.stringify(result)}`);
  // Something is drawn: the mesh (and the lattice) cover thousands of pixels (about 11,600 of
  // the rod's 172,800, 10,100 of the teapot's, 4,300 of the folded cylinder's). Measured here (Debian's Chromium, SwiftShader,
  // both sides): every pixel the same, mean difference 0. Allowed: 0.5 % of the drawn pixels
  // off by more than TOLERANCE (antialiased rims where two computations of the normals may
  // round apart), a mean difference under 0.5 of 255 over the drawn pixels.
  expect(result.drawn).toBeGreaterThan(3000);
  expect(result.drawnWithin).toBeGreaterThan(0.995);
  expect(result.drawnMeanDifference).toBeLessThan(0.5);
  expect(result.meanDifference).toBeLessThan(0.1);

  // The test can tell two pictures apart: the camera turned by 3 degrees fails it (measured:
  // 53 % of the rod's drawn pixels within TOLERANCE, 42 % of the teapot's, 62 % of the folded cylinder's).
  const scene = JSON.parse(readFileSync(file, "utf8"));
  const camera = scene.display?.camera ?? {};
  scene.display = { ...scene.display, camera: { ...camera, azimuth: (camera.azimuth ?? 35) + 3 } };
  const dir = mkdtempSync(join(tmpdir(), "ffd-same-picture-"));
  try {
    const turned = join(dir, "turned.json");
    writeFileSync(turned, JSON.stringify(scene));
    const off = compare(studio, await cliPicture(page, turned));
    console.log(`${name}, camera +3 degrees: ${JSON.stringify(off)}`);
    expect(off.drawnWithin).toBeLessThan(0.9);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return result;
}

/**
 * Opens the FFD lab and waits for its canvas: the first FFD test of a run fetches the lab's
 * three.js chunks cold, which on a loaded machine takes longer than expect's default 5 s.
 */
async function openFfdLab(page: Page): Promise<void> {
  await page.getByTestId("lab-ffd").click();
  await expect(page.getByTestId("ffd-canvas")).toBeVisible({ timeout: 60_000 });
}

for (const id of ["ffd-twisting-rod", "ffd-teapot-squash"]) {
  test(`${id}: the studio's FFD picture and animlab render's PNG are the same picture`, async ({
    studio: page,
  }) => {
    test.setTimeout(120_000);
    await page.setViewportSize({ width: 1440, height: 900 });
    await openFfdLab(page);
    await openFfdExample(page, id);
    await expectSamePicture(page, id, join(root, "examples", `${id}.json`), await studioPicture(page));
  });
}

/** Pixels of the fold-over red (#e00000, lit). */
function foldRed({ rgba }: Rgba): number {
  let count = 0;
  for (let i = 0; i < rgba.length; i += 4)
    if (rgba[i]! > 120 && rgba[i + 1]! < 60 && rgba[i + 2]! < 60) count++;
  return count;
}

test("a folded cylinder in its own colours and camera, no lattice: the same picture, fold-over red included", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 1440, height: 900 });
  // A 2 x 2 x 2 lattice whose two top corners are pulled down through the rod: the top folds
  // (the CLI's fold-over test's scene), seen from below the x-z plane on white.
  const scene = {
    version: 1,
    kind: "ffd",
    title: "Folded rod",
    mesh: { type: "builtin", name: "cylinder", resolution: 24 },
    lattice: { divisions: [1, 1, 1] },
    animation: {
      duration: 1,
      fps: 1,
      keyframes: [
        {
          time: 0,
          moves: [
            { point: [1, 1, 1], offset: [-2.5, -6, -2.5] },
            { point: [1, 1, 0], offset: [-2.5, -6, 0] },
          ],
        },
      ],
    },
    display: {
      showLattice: false,
      showFoldOver: true,
      meshColor: "#c9a227",
      background: "#ffffff",
      camera: { azimuth: 60, elevation: -10, distance: 2.5 },
    },
  };
  const dir = mkdtempSync(join(tmpdir(), "ffd-same-picture-"));
  try {
    const file = join(dir, "folded.json");
    writeFileSync(file, JSON.stringify(scene));
    await openFfdLab(page);
    await openSceneFile(page, "folded.json", scene);
    await expect(page.getByTestId("ffd-mesh-stats")).toContainText(/[1-9]\d* folded/);
    const studio = await studioPicture(page);
    await expectSamePicture(page, "folded cylinder", file, studio);
    // The fold-over red is there in the studio's picture (and so in the CLI's, pixel for pixel).
    expect(foldRed(studio)).toBeGreaterThan(300);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
