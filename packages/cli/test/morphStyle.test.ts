import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { mixColorsOklab, parseHexColor } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { decodeGif } from "../../../scripts/test/media.js";
import { decodePng } from "./decodePng.js";
import { animlab, scratch } from "./runAnimlab.js";

/**
 * Pens and brushes through `animlab render`: a morph whose keyframes set fill, stroke and width
 * is drawn with them in SVG, PNG and GIF, the in-between at t = 0.5 filled with the OKLab blend
 * of the keys' fills (decoded pixels, not just attributes).
 */

/** Two 100 × 100 squares 300 apart, morphed linearly with M = 2: one in-between, at t = 0.5, between them. */
function styledScene(first: Record<string, unknown>, second: Record<string, unknown>) {
  const square = (x: number) => [
    [x, 0],
    [x + 100, 0],
    [x + 100, 100],
    [x, 100],
  ];
  return {
    version: 2,
    kind: "morph",
    title: "Styled squares",
    keyframes: [
      { time: 0, shape: { points: square(0) }, ...first },
      { time: 1, shape: { points: square(300) }, ...second },
    ],
    morph: { method: "linear", steps: 2 },
    display: { width: 500, height: 200 },
  };
}

/** The RGBA pixel at (x, y) of a decoded picture. */
function pixel(rgba: Uint8Array, width: number, x: number, y: number): number[] {
  const at = 4 * (Math.round(y) * width + Math.round(x));
  return [...rgba.subarray(at, at + 4)];
}

const rgbOf = (hex: string) => {
  const c = parseHexColor(hex);
  return [c.r, c.g, c.b].map((v) => Math.round(v * 255));
};

describe("animlab render of a styled morph", () => {
  const dir = scratch("morph-style");
  const file = join(dir, "styled.json");
  writeFileSync(
    file,
    JSON.stringify(
      styledScene(
        { fill: "#ff0000", stroke: "#000000", strokeWidth: 4 },
        { fill: "#0000ff", stroke: "#2ca02c", strokeWidth: 8 },
      ),
    ),
  );
  const blend = mixColorsOklab("#ff0000", "#0000ff", 0.5);

  it("writes the keys' and the in-between's fills, pens and widths as SVG attributes", () => {
    const out = join(dir, "styled.svg");
    const run = animlab(["render", file, "-o", out, "-q"]);
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    const svg = readFileSync(out, "utf8");
    expect(blend).toBe("#8c53a2");
    expect(svg).toMatch(/data-tag="fill t = 0.5" points="[^"]+" fill="#8c53a2" stroke="none"/);
    expect(svg).toMatch(/data-tag="fill keyframe 0" points="[^"]+" fill="#ff0000"/);
    expect(svg).toMatch(/data-tag="fill keyframe 1" points="[^"]+" fill="#0000ff"/);
    expect(svg).toMatch(/data-tag="keyframe 0" points="[^"]+" fill="none" stroke="#000000" stroke-width="4"/);
    expect(svg).toMatch(/data-tag="keyframe 1" points="[^"]+" fill="none" stroke="#2ca02c" stroke-width="8"/);
    expect(svg).toMatch(
      new RegExp(
        `data-tag="t = 0.5" points="[^"]+" fill="none" stroke="${mixColorsOklab("#000000", "#2ca02c", 0.5)}" stroke-width="6"`,
      ),
    );
  });

  it("fills the in-between's inside in the PNG with the OKLab blend, each key with its own fill", () => {
    const out = join(dir, "styled.png");
    expect(animlab(["render", file, "-o", out, "-q"]).code).toBe(0);
    const png = decodePng(readFileSync(out));
    expect([png.width, png.height]).toEqual([500, 200]);
    // The view fits the 400 × 100 drawing into 500 × 200 with 40 px padding: scale 1.05,
    // centred, so scene x maps to 40 + 1.05 x and the squares' middle row is y = 100.
    const at = (sceneX: number) => pixel(png.rgba, png.width, 40 + 1.05 * sceneX, 100);
    expect(at(200)).toEqual([...rgbOf(blend), 255]); // the in-between, centre at x = 200
    expect(at(50)).toEqual([255, 0, 0, 255]);
    expect(at(350)).toEqual([0, 0, 255, 255]);
    expect(at(125)).toEqual([255, 255, 255, 255]); // between the squares: the background
  });

  it("animates the fill in the GIF: the middle frame is the blend (within the palette's rounding)", () => {
    const out = join(dir, "styled.gif");
    expect(animlab(["render", file, "-o", out, "-q", "--fps", "4", "--duration", "1"]).code).toBe(0);
    const gif = decodeGif(readFileSync(out));
    expect(gif.frames.length).toBe(5);
    // Frame 2 of 5 is t = 0.5: one square at x = 150 … 250 (its centre x = 200).
    const [r, g, b] = pixel(gif.frames[2]!, gif.width, 40 + 1.05 * 200, 100);
    const expected = rgbOf(blend);
    const pairs: [number, number][] = [
      [r!, expected[0]!],
      [g!, expected[1]!],
      [b!, expected[2]!],
    ];
    for (const [got, want] of pairs) expect(Math.abs(got - want)).toBeLessThanOrEqual(8);
    expect(pixel(gif.frames[0]!, gif.width, 40 + 1.05 * 50, 100).slice(0, 3)).toEqual([255, 0, 0]);
  });

  it("fades a fill in from a keyframe with none: half alpha over the white background at t = 0.5", () => {
    const fading = join(dir, "fading.json");
    writeFileSync(fading, JSON.stringify(styledScene({ fill: "none" }, { fill: "#1f77b4" })));
    const out = join(dir, "fading.png");
    expect(animlab(["render", fading, "-o", out, "-q"]).code).toBe(0);
    const png = decodePng(readFileSync(out));
    const [r, g, b] = pixel(png.rgba, png.width, 40 + 1.05 * 200, 100);
    // #1f77b4 at alpha 128/255 over #ffffff.
    const alpha = 128 / 255;
    const over = rgbOf("#1f77b4").map((c) => c * alpha + 255 * (1 - alpha));
    expect(Math.abs(r! - over[0]!)).toBeLessThanOrEqual(1);
    expect(Math.abs(g! - over[1]!)).toBeLessThanOrEqual(1);
    expect(Math.abs(b! - over[2]!)).toBeLessThanOrEqual(1);
    expect(pixel(png.rgba, png.width, 40 + 1.05 * 50, 100)).toEqual([255, 255, 255, 255]);
  });

  it("reports every frame's pen and brush in animlab sample", () => {
    const run = animlab(["sample", file]);
    expect(run.code).toBe(0);
    const frames = (JSON.parse(run.stdout) as { frames: { time: number; style: unknown }[] }).frames;
    expect(frames.map((f) => [f.time, f.style])).toEqual([
      [0, { stroke: "#000000", strokeWidth: 4, fill: "#ff0000" }],
      [0.5, { stroke: mixColorsOklab("#000000", "#2ca02c", 0.5), strokeWidth: 6, fill: blend }],
      [1, { stroke: "#2ca02c", strokeWidth: 8, fill: "#0000ff" }],
    ]);
  });

  it("validates the styled file and refuses a bad pen with its JSON path", () => {
    expect(animlab(["validate", file]).code).toBe(0);
    const bad = join(dir, "bad.json");
    writeFileSync(bad, JSON.stringify(styledScene({ fill: "pink" }, { strokeWidth: -2 })));
    const run = animlab(["validate", bad]);
    expect(run.code).not.toBe(0);
    expect(run.stdout + run.stderr).toContain("keyframes[0].fill");
    expect(run.stdout + run.stderr).toContain("keyframes[1].strokeWidth");
  });
});
