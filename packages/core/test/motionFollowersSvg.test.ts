import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  animatedSceneSvg,
  animatedSvgSettings,
  buildSceneMotion,
  type MotionScene,
  motionSceneDrawing,
  parseScene,
  projectPoints,
  sampleMotionScene,
  toView,
} from "../src/index.js";

// Issue 15, "several objects on one path with time offsets", in the animated SVG: each object
// (the first, then each follower) is a group of its own with its own animateMotion, and a
// follower's position at frame k is core's sample at t_k − offset, held at the ends.

const examples = join(__dirname, "../../../examples");
const scene = parseScene(
  JSON.parse(readFileSync(join(examples, "motion-path-keys.json"), "utf8")),
) as MotionScene;

/** Each moving-object group: its index, offset, animateMotion positions, rotate values and outlines. */
function movingObjects(svg: string) {
  const groups = [
    ...svg.matchAll(
      /<g class="moving-object" data-object="(\d+)" data-offset="([^"]*)">\n<animateMotion values="([^"]*)"[^>]*\/>\n<g>\n<animateTransform [^>]*values="([^"]*)"[^>]*\/>\n((?:<polygon[^\n]*\n)+)<\/g>\n<\/g>/g,
    ),
  ];
  return groups.map((m) => ({
    index: Number(m[1]),
    offset: Number(m[2]),
    positions: m[3]!.split(";").map((p) => p.split(",").map(Number) as [number, number]),
    angles: m[4]!.split(";").map(Number),
    outlines: m[5]!.trim().split("\n").length,
  }));
}

describe("animated SVG of a motion with followers", () => {
  const settings = animatedSvgSettings(scene);
  const { svg, frames } = animatedSceneSvg(scene, settings);
  const objects = movingObjects(svg);

  it("has one group per object, in order, with its own outlines (car: body and windscreen; arrow: one)", () => {
    expect(scene.motion.followers).toHaveLength(2);
    expect(objects.map((o) => [o.index, o.offset, o.outlines])).toEqual([
      [0, 0, 2],
      [1, 0.8, 2],
      [2, 1.6, 1],
    ]);
    for (const object of objects) {
      expect(object.positions).toHaveLength(frames);
      expect(object.angles).toHaveLength(frames);
    }
  });

  it("puts each object at core's sample at t − offset (held at the ends), in the view, to the 3 decimals written", () => {
    const sized: MotionScene = {
      ...scene,
      display: { ...scene.display, width: settings.width, height: settings.height },
    };
    const built = buildSceneMotion(sized);
    const { view } = motionSceneDrawing(sized, { built, time: 0 });
    const toScreen = (p: number[]) => {
      const projected = projectPoints(p, 2, scene.display.view);
      return toView(view, projected[0]!, projected[1]!);
    };
    const sampled = sampleMotionScene(scene);
    expect(frames).toBe(sampled.frameCount);
    for (const object of objects) {
      const frameSamples = object.index === 0 ? sampled.frames : sampled.followers![object.index - 1]!.frames;
      for (let k = 0; k < frames; k++) {
        // sampleMotionScene's frame k is at t_k − offset (its `time` clamped to [0, T]).
        const expected = toScreen(frameSamples[k]!.position);
        const [x, y] = object.positions[k]!;
        expect(Math.abs(x - expected[0]!)).toBeLessThanOrEqual(5e-4 + 1e-9);
        expect(Math.abs(y - expected[1]!)).toBeLessThanOrEqual(5e-4 + 1e-9);
      }
    }
    // Held at the start: the arrow (1.6 s behind) stands at the first point for 48 frames.
    const arrow = objects[2]!;
    for (let k = 0; k <= 48; k++) expect(arrow.positions[k]).toEqual(arrow.positions[0]);
    expect(arrow.positions[49]).not.toEqual(arrow.positions[0]);
  });

  it("moves each object on its own: a follower 0.8 s behind is where the first was 24 frames (0.8 s at 30 fps) earlier", () => {
    const [first, follower] = objects;
    let apart = 0;
    for (let k = 24; k < frames; k++) {
      const a = follower!.positions[k]!;
      const b = first!.positions[k - 24]!;
      expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeLessThan(2e-3);
      const c = first!.positions[k]!;
      apart = Math.max(apart, Math.hypot(a[0] - c[0], a[1] - c[1]));
    }
    expect(apart).toBeGreaterThan(20); // not one group moving together
  });

  it("leaves a scene without followers with one moving object", () => {
    const { followers: _, ...motion } = scene.motion;
    const alone = animatedSceneSvg({ ...scene, motion }, settings).svg;
    expect(movingObjects(alone).map((o) => o.index)).toEqual([0]);
  });
});
