import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Browser, Page } from "@playwright/test";
import { expect, exportAnimation, openAnimationDialog, setAnimationSettings, test } from "./fixtures.js";
import { openMotionLab } from "./motionHelpers.js";

// "Animated SVG (SMIL)" in Export animation…: the exported file is opened on its own in
// Chromium (file://, no studio, no script of ours on the page), its SMIL clock paused and set
// with svg.pauseAnimations() / setCurrentTime(), and the shape checked at two times against the
// frame values the file holds for those times (the unit tests check those values against core).

/** The list in an animation element's `values`, split at ";". */
function values(svg: string, tag: string): string[] {
  const element = new RegExp(`<${tag}\\b[^>]*>`).exec(svg)![0];
  return /values="([^"]*)"/.exec(element)![1]!.split(";");
}

async function openAlone(browser: Browser, path: string): Promise<Page> {
  const page = await browser.newPage();
  await page.goto(`file://${path}`);
  // Nothing of animlab's runs here: the document is the SVG alone, without scripts.
  expect(await page.evaluate(() => [document.documentElement.localName, document.scripts.length])).toEqual([
    "svg",
    0,
  ]);
  return page;
}

/** Pauses the document's animations at `seconds`. */
async function seek(page: Page, seconds: number): Promise<void> {
  await page.evaluate((t) => {
    const svg = document.documentElement as unknown as SVGSVGElement;
    svg.pauseAnimations();
    svg.setCurrentTime(t);
  }, seconds);
}

function boxOf(d: string): { x: number; y: number; width: number; height: number } {
  const numbers = d.match(/-?[\d.]+(?:e-?\d+)?/g)!.map(Number);
  const xs = numbers.filter((_, i) => i % 2 === 0);
  const ys = numbers.filter((_, i) => i % 2 === 1);
  const [x, y] = [Math.min(...xs), Math.min(...ys)];
  return { x, y, width: Math.max(...xs) - x, height: Math.max(...ys) - y };
}

/**
 * Opens the morph's animated SVG alone and checks, at each (seconds, frame), that the outline
 * the browser plays has the bounding box of the file's frame `frame` (to 0.01 px).
 */
async function expectOutlineAt(
  browser: Browser,
  path: string,
  frames: string[],
  times: readonly (readonly [seconds: number, frame: number])[],
): Promise<void> {
  const alone = await openAlone(browser, path);
  for (const [seconds, frame] of times) {
    await seek(alone, seconds);
    const box = await alone.evaluate(() => {
      const b = (document.querySelector("path.morph-shape") as SVGPathElement).getBBox();
      return { x: b.x, y: b.y, width: b.width, height: b.height };
    });
    const expected = boxOf(frames[frame]!);
    for (const key of ["x", "y", "width", "height"] as const)
      expect(Math.abs(box[key] - expected[key])).toBeLessThan(0.01);
  }
  await alone.close();
}

test("Morph lab: the animated SVG plays on its own; its outline at 0 s and 1 s is the file's frame 0 and frame 10", async ({
  studio: page,
  browser,
}) => {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("lab-morph")).toHaveAttribute("aria-selected", "true");
  await openAnimationDialog(page, "morph");
  await setAnimationSettings(page, {
    format: "svg",
    fps: 10,
    duration: 2,
    width: 400,
    height: 300,
    loop: false,
  });
  const { name, path } = await exportAnimation(page);
  expect(name.endsWith(".svg")).toBe(true);
  const svg = readFileSync(path, "utf8");
  expect(svg).not.toMatch(/<script|\son[a-z]+=/i);
  const frames = values(svg, "animate");
  expect(frames).toHaveLength(21);
  expect(boxOf(frames[0]!)).not.toEqual(boxOf(frames[10]!));

  await expectOutlineAt(browser, path, frames, [
    [0, 0],
    [1, 10],
  ]);
});

test("Motion lab: the animated SVG moves and turns the car along the file's arc-length-timed positions", async ({
  studio: page,
  browser,
}) => {
  await openMotionLab(page);
  await openAnimationDialog(page, "motion");
  await setAnimationSettings(page, {
    format: "svg",
    fps: 10,
    duration: 3,
    width: 480,
    height: 360,
    loop: true,
  });
  const { path } = await exportAnimation(page);
  const svg = readFileSync(path, "utf8");
  const positions = values(svg, "animateMotion").map((p) => p.split(",").map(Number));
  const angles = values(svg, "animateTransform").map(Number);
  expect(positions).toHaveLength(31);

  const alone = await openAlone(browser, path);
  const seen: number[][] = [];
  for (const [seconds, frame] of [
    [0.5, 5],
    [2, 20],
  ] as const) {
    await seek(alone, seconds);
    // The body's transform to the picture: animateMotion's translation, then the rotation.
    const m = await alone.evaluate(() => {
      const body = document.querySelector("g.moving-object polygon") as SVGPolygonElement;
      const root = document.documentElement as unknown as SVGSVGElement;
      const ctm = root.getScreenCTM()!.inverse().multiply(body.getScreenCTM()!);
      return [ctm.a, ctm.b, ctm.e, ctm.f];
    });
    const [x, y] = positions[frame]!;
    const angle = (angles[frame]! * Math.PI) / 180;
    expect(Math.abs(m[2]! - x!)).toBeLessThan(0.01);
    expect(Math.abs(m[3]! - y!)).toBeLessThan(0.01);
    expect(Math.abs(m[0]! - Math.cos(angle))).toBeLessThan(1e-3);
    expect(Math.abs(m[1]! - Math.sin(angle))).toBeLessThan(1e-3);
    seen.push([m[2]!, m[3]!]);
  }
  expect(Math.hypot(seen[1]![0]! - seen[0]![0]!, seen[1]![1]! - seen[0]![1]!)).toBeGreaterThan(20);
  await alone.close();
});

test("the CLI's animated SVG (animlab export morph.json -o x.svg) plays on its own too: the outline at 0 s and 0.5 s", async ({
  browser,
}) => {
  const root = join(import.meta.dirname, "../../..");
  const path = join(mkdtempSync(join(tmpdir(), "animlab-cli-svg-")), "house-star.svg");
  execFileSync(process.execPath, [
    join(root, "packages/cli/dist/bin.js"),
    "export",
    join(root, "examples/morph-house-star.json"),
    "-o",
    path,
    "--fps",
    "10",
  ]);
  const svg = readFileSync(path, "utf8");
  expect(svg).not.toMatch(/<script|\son[a-z]+=/i);
  const frames = values(svg, "animate");
  // The example's 1 s at 10 frames per second: frames at 0, 0.1, …, 1 s.
  expect(frames).toHaveLength(11);
  expect(boxOf(frames[0]!)).not.toEqual(boxOf(frames[5]!));
  await expectOutlineAt(browser, path, frames, [
    [0, 0],
    [0.5, 5],
  ]);
});
