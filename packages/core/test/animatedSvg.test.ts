import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  animatedSceneSvg,
  animatedSvgSettings,
  buildSceneMorph,
  buildSceneMotion,
  type MorphScene,
  type MotionScene,
  morphSceneDrawing,
  parseScene,
  svgNumber,
  toViewFlat,
} from "../src/index.js";

const examples = join(__dirname, "../../../examples");
const scene = (file: string) => parseScene(JSON.parse(readFileSync(join(examples, file), "utf8")));

/** The `values` list of the first element named `tag` with attribute `name`, split at ";". */
function animationValues(svg: string, tag: string, name: string): string[] {
  const element = new RegExp(`<${tag}\\b[^>]*>`).exec(svg)?.[0] ?? "";
  return (new RegExp(`${name}="([^"]*)"`).exec(element)?.[1] ?? "").split(";");
}

describe("animatedSceneSvg: a self-contained SMIL animation", () => {
  it("morph: one d value per frame, the Morph's in-between at that frame's time in the view, same commands throughout", () => {
    const morph = scene("morph-house-star.json") as MorphScene;
    const settings = { ...animatedSvgSettings(morph), fps: 10 };
    const { svg, frames, duration } = animatedSceneSvg(morph, settings);
    expect(svg).not.toMatch(/<script|on[a-z]+=/i);
    const values = animationValues(svg, "animate", "values");
    const keyTimes = animationValues(svg, "animate", "keyTimes").map(Number);
    expect(values).toHaveLength(frames);
    expect(frames).toBe(Math.round(duration * 10) + 1);
    expect(keyTimes[0]).toBe(0);
    expect(keyTimes.at(-1)).toBe(1);
    const built = buildSceneMorph(morph);
    const { view } = morphSceneDrawing(morph, { built });
    const t0 = morph.keyframes[0]!.time;
    const span = morph.keyframes.at(-1)!.time - t0;
    keyTimes.forEach((k, i) => {
      const points = toViewFlat(view, built.frameAt(t0 + span * k).points);
      const expected = `${points.map((v, j) => `${j % 2 === 0 ? (j === 0 ? "M" : "L") : " "}${svgNumber(v)}`).join("")}Z`;
      expect(values[i]).toBe(expected);
    });
    const commands = new Set(values.map((d) => d.replace(/[^MLZ]/g, "")));
    expect(commands.size).toBe(1);
    expect(svg).toContain('repeatCount="indefinite"');
    expect(animatedSceneSvg(morph, { ...settings, loop: false }).svg).toContain(
      'repeatCount="1" fill="freeze"',
    );
  });

  it("morph with pens and brushes: stroke, width and fill animate with the outline (OKLab colours, linear width)", () => {
    const plain = scene("morph-house-star.json") as MorphScene;
    const styled = parseScene({
      ...JSON.parse(readFileSync(join(examples, "morph-house-star.json"), "utf8")),
      keyframes: plain.keyframes.map((key, k) => ({
        time: key.time,
        shape: key.shape,
        ...(k === 0 ? { stroke: "#ff0000", strokeWidth: 2, fill: "#ff0000" } : {}),
        ...(k === 1 ? { stroke: "#0000ff", strokeWidth: 6, fill: "#0000ff" } : {}),
      })),
    }) as MorphScene;
    // 11 frames over the 1 s: frame 5 is t = 0.5, the middle of the linear timing.
    const { svg, frames } = animatedSceneSvg(styled, { ...animatedSvgSettings(styled), fps: 10 });
    expect(frames).toBe(11);
    const animated = (attribute: string) =>
      (new RegExp(`<animate attributeName="${attribute}" values="([^"]*)"`).exec(svg)?.[1] ?? "").split(";");
    const stroke = animated("stroke");
    const width = animated("stroke-width").map(Number);
    const fill = animated("fill");
    for (const values of [stroke, width, fill]) expect(values).toHaveLength(frames);
    expect([stroke[0], stroke[10], fill[0], fill[10]]).toEqual(["#ff0000", "#0000ff", "#ff0000", "#0000ff"]);
    // The OKLab midpoint of red and blue (computed independently: #8c53a2), not sRGB's #800080.
    expect([stroke[5], fill[5]]).toEqual(["#8c53a2", "#8c53a2"]);
    for (const [i, w] of width.entries()) expect(w).toBeCloseTo(2 + 0.4 * i, 12);
    // A scene without pens and brushes animates the outline only, as before.
    expect(animatedSceneSvg(plain, { ...animatedSvgSettings(plain), fps: 10 }).svg).not.toContain(
      'attributeName="fill"',
    );
  });

  it("motion: animateMotion positions are the arc-length-timed positions, headings unwrapped", () => {
    const motion = scene("motion-car-road.json") as MotionScene;
    const settings = animatedSvgSettings(motion);
    const { svg, frames } = animatedSceneSvg(motion, settings);
    const positions = animationValues(svg, "animateMotion", "values");
    const angles = animationValues(svg, "animateTransform", "values").map(Number);
    expect(positions).toHaveLength(frames);
    expect(angles).toHaveLength(frames);
    expect(frames).toBe(Math.round(settings.duration * settings.fps) + 1);
    const { motion: m } = buildSceneMotion(motion);
    // The distance covered between frames follows the speed profile: compare the view distance
    // between consecutive positions with the arc length covered, scaled by the view (to the
    // 3-decimal rounding and the chord of one frame).
    const xy = positions.map((p) => p.split(",").map(Number));
    const s = Array.from(
      { length: frames },
      (_, i) => m.sampleAt((i / (frames - 1)) * motion.motion.duration).s,
    );
    const chords = xy.slice(1).map((p, i) => Math.hypot(p[0]! - xy[i]![0]!, p[1]! - xy[i]![1]!));
    const arcs = s.slice(1).map((v, i) => v - s[i]!);
    const scale = chords.reduce((a, b) => a + b, 0) / arcs.reduce((a, b) => a + b, 0);
    chords.forEach((c, i) => {
      expect(Math.abs(c - scale * arcs[i]!)).toBeLessThan(0.02 * scale * arcs[i]! + 2e-3);
    });
    for (let i = 1; i < frames; i++) expect(Math.abs(angles[i]! - angles[i - 1]!)).toBeLessThanOrEqual(180);
    expect(svg).toContain('class="moving-object"');
    expect(svg).not.toMatch(/<script/);
  });

  it("refuses a path scene and bad settings, naming the field", () => {
    const path = scene("path-reference.json");
    expect(() => animatedSceneSvg(path as unknown as MotionScene)).toThrow(
      /^scene\.kind must be "morph" or "motion"/,
    );
    const motion = scene("motion-car-road.json") as MotionScene;
    expect(() => animatedSceneSvg(motion, { ...animatedSvgSettings(motion), fps: 0 })).toThrow(/fps/);
  });
});
