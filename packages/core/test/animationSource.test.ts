import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  type AnimationSettings,
  defaultSceneAnimation,
  drawingFrameSource,
  findSceneAnimation,
  pathTensionAnimation,
  sceneAnimations,
  sweepTension,
  tensionCaption,
} from "../src/animation/index.js";
import { AnimlabInputError } from "../src/errors.js";
import type { Drawing } from "../src/render/drawing.js";
import { pathSceneDrawing } from "../src/render/pathDrawing.js";
import { drawingToSvg } from "../src/render/svg.js";
import { parseScene } from "../src/scene/parseScene.js";
import type { PathScene } from "../src/scene/schema.js";

const root = join(__dirname, "../../..");
function example(name: string): PathScene {
  const scene = parseScene(JSON.parse(readFileSync(join(root, "examples", `${name}.json`), "utf8")));
  if (scene.kind !== "path") throw new Error(`${name} is not a path scene`);
  return scene;
}

const settings: AnimationSettings = { width: 320, height: 240, fps: 11, duration: 1, loop: false };

/** The flat numbers of the `points` attribute of the first element with class `role`. */
function polylinePoints(svg: string, role: string): number[] {
  const match = new RegExp(`<polyline class="${role}"[^>]* points="([^"]*)"`).exec(svg);
  if (!match) throw new Error(`no ${role} polyline`);
  return match[1]!.split(/[ ,]/).map(Number);
}

function circles(svg: string, role: string): number[][] {
  return [...svg.matchAll(new RegExp(`<circle class="${role}"[^>]* cx="([^"]*)" cy="([^"]*)"`, "g"))].map(
    (m) => [Number(m[1]), Number(m[2])],
  );
}

function captionOf(svg: string): string | undefined {
  return /<text class="legend"[^>]*>([^<]*)<\/text>/.exec(svg)?.[1];
}

describe("pathTensionAnimation", () => {
  const scene = example("path-reference");
  const source = pathTensionAnimation(scene, settings);

  it("has the settings' frames, size and rate", () => {
    expect(source).toMatchObject({ frameCount: 12, width: 320, height: 240, fps: 11, loop: false });
    const svg = source.frameSvg(0);
    expect(svg).toMatch(/^<svg [^>]*width="320" height="240" viewBox="0 0 320 240"/);
    expect(svg).toContain(`<title id="animlab-title">${scene.title}</title>`);
  });

  it("sweeps τ from 0 to 1 and says so in a caption", () => {
    const captions = Array.from({ length: source.frameCount }, (_, i) => captionOf(source.frameSvg(i)));
    expect(captions[0]).toBe("τ = 0.00");
    expect(captions[1]).toBe("τ = 0.09"); // 1/11
    expect(captions[11]).toBe("τ = 1.00");
    expect(new Set(captions).size).toBe(12);
    expect(sweepTension(source.frameTime(11), 1)).toBe(1);
    expect(tensionCaption(0.37)).toBe("τ = 0.37");
  });

  it("draws straight segments at τ = 0 and a rounder curve at τ = 1", () => {
    const first = source.frameSvg(0);
    const points = circles(first, "control-point");
    expect(points.length).toBe(8);
    // τ = 0: every curve point lies on the chord between two control points.
    const curve = polylinePoints(first, "curve");
    for (let i = 0; i < curve.length; i += 2) {
      const p = [curve[i]!, curve[i + 1]!];
      const onChord = points.slice(1).some((b, k) => {
        const a = points[k]!;
        const cross = (b[0]! - a[0]!) * (p[1]! - a[1]!) - (b[1]! - a[1]!) * (p[0]! - a[0]!);
        return Math.abs(cross) / Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!) < 0.01;
      });
      expect(onChord).toBe(true);
    }
    expect(polylinePoints(source.frameSvg(11), "curve")).not.toEqual(curve);
  });

  it("holds the view still: the control points are in the same place in every frame", () => {
    const first = circles(source.frameSvg(0), "control-point");
    for (let i = 1; i < source.frameCount; i++)
      expect(circles(source.frameSvg(i), "control-point")).toEqual(first);
  });

  it("keeps every frame's curve inside the picture", () => {
    for (let i = 0; i < source.frameCount; i++) {
      const curve = polylinePoints(source.frameSvg(i), "curve");
      for (let k = 0; k < curve.length; k += 2) {
        expect(curve[k]!).toBeGreaterThanOrEqual(0);
        expect(curve[k]!).toBeLessThanOrEqual(320);
        expect(curve[k + 1]!).toBeGreaterThanOrEqual(24); // below the caption band
        expect(curve[k + 1]!).toBeLessThanOrEqual(240);
      }
    }
  });

  it("draws the still renderer's curve at the frame's τ, in its own fixed view", () => {
    // The reference scene is a τ = 0.5 Cardinal; frame 1 of a 2-frame-per-second sweep is τ = 0.5.
    const atHalf = pathTensionAnimation(scene, { ...settings, fps: 2, duration: 1 }).frameSvg(1);
    expect(captionOf(atHalf)).toBe("τ = 0.50");
    const still = drawingToSvg(
      pathSceneDrawing({ ...scene, display: { ...scene.display, width: 320, height: 240 } }),
    );
    // Same shape up to the view (a uniform scale and a shift): compare in units of the chord P0 P7.
    const normalised = (svg: string) => {
      const [p0, , , , , , , p7] = circles(svg, "control-point") as [number, number][];
      const unit = Math.hypot(p7![0] - p0![0], p7![1] - p0![1]);
      return polylinePoints(svg, "curve").map((v, k) => (v - p0![k % 2]!) / unit);
    };
    const a = normalised(atHalf);
    const b = normalised(still);
    expect(a.length).toBe(b.length);
    for (let k = 0; k < a.length; k++) expect(Math.abs(a[k]! - b[k]!)).toBeLessThan(1e-3);
  });

  it("is deterministic", () => {
    const again = pathTensionAnimation(scene, settings);
    for (let i = 0; i < source.frameCount; i++) expect(again.frameSvg(i)).toBe(source.frameSvg(i));
  });

  it("sweeps a Catmull–Rom scene as a Cardinal one, without compared tensions", () => {
    const uneven = pathTensionAnimation(example("path-uneven-centripetal"), settings);
    expect(captionOf(uneven.frameSvg(5))).toBe("τ = 0.45");
    const compared = pathTensionAnimation(example("path-tension-sweep"), settings).frameSvg(3);
    expect(compared).not.toContain('class="compare-curve"');
    expect(compared.match(/<polyline class="curve"/g)?.length).toBe(1);
  });

  it("animates a 3D path through its orthographic view", () => {
    const loop = pathTensionAnimation(example("path-closed-3d"), { ...settings, loop: true });
    expect(loop.frameCount).toBe(11);
    expect(captionOf(loop.frameSvg(10))).toBe("τ = 0.91");
    expect(circles(loop.frameSvg(0), "control-point").length).toBe(8);
  });

  it("outputs a frame range with the whole animation's times", () => {
    const range = pathTensionAnimation(scene, { ...settings, firstFrame: 10, lastFrame: 11 });
    expect(range.frameCount).toBe(2);
    expect(range.frameSvg(0)).toBe(source.frameSvg(10));
    expect(range.frameSvg(1)).toBe(source.frameSvg(11));
  });

  it("rejects bad settings and frame indices with the field and value", () => {
    expect(() => pathTensionAnimation(scene, { ...settings, fps: 0 })).toThrow(
      new AnimlabInputError("fps", 0, "a finite number in (0, 240]"),
    );
    expect(() => pathTensionAnimation(scene, { ...settings, width: 4 })).toThrow(/^width must be/);
    expect(() => source.frameSvg(12)).toThrow("frame must be an integer in [0, 11]; got 12");
    const notPath = { ...scene, kind: "motion" } as unknown as PathScene;
    expect(() => pathTensionAnimation(notPath, settings)).toThrow(/^scene\.kind must be "path"/);
  });
});

describe("drawingFrameSource", () => {
  const blank = (width: number, height: number): Drawing => ({
    width,
    height,
    background: "#ffffff",
    shapes: [],
  });

  it("passes each frame's time and animation index to the drawing function", () => {
    const calls: [number, number][] = [];
    const source = drawingFrameSource({
      settings: { width: 20, height: 20, fps: 4, duration: 1, loop: true, firstFrame: 1 },
      draw: (time, index) => {
        calls.push([time, index]);
        return blank(20, 20);
      },
    });
    expect(source.frameCount).toBe(3);
    for (let i = 0; i < 3; i++) source.frameSvg(i);
    expect(calls).toEqual([
      [0.25, 1],
      [0.5, 2],
      [0.75, 3],
    ]);
  });

  it("refuses a drawing of the wrong size", () => {
    const source = drawingFrameSource({
      settings: { width: 20, height: 20, fps: 4, duration: 1, loop: false },
      draw: () => blank(21, 20),
    });
    expect(() => source.frameSvg(0)).toThrow("frame 0 was drawn at 21 × 20 px, not the animation's 20 × 20");
  });
});

describe("scene animations (the registry the CLI and the studio read)", () => {
  const scene = example("path-reference");

  it("offers the tension sweep for a path scene, on request only", () => {
    expect(sceneAnimations(scene).map((a) => [a.id, a.label])).toEqual([["tension", "τ sweep (0 → 1)"]]);
    expect(defaultSceneAnimation(scene)).toBeUndefined();
    const source = findSceneAnimation(scene, "tension").create(scene, settings);
    expect(source.frameSvg(3)).toBe(pathTensionAnimation(scene, settings).frameSvg(3));
  });

  it("names the animations there are when asked for another", () => {
    expect(() => findSceneAnimation(scene, "wobble")).toThrow(
      new AnimlabInputError("animation", "wobble", 'one of "tension" for a path scene'),
    );
  });
});
