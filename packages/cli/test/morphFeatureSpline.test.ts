import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { animlab, scratch } from "./runAnimlab.js";

// A morph scene that asks for the course's feature-point + spline method must mark its feature
// points (core's rule, build/morphFeatureSpline.ts): `animlab render` and `sample` refuse one
// with none marked, or too few, naming the keyframe's shape.features (exit code 2), instead of
// interpolating every point in silence, and `validate` reports it too; a scene marked as the rule asks renders.

type Point = [number, number];
const hexagon: Point[] = Array.from({ length: 6 }, (_, i) => [
  Math.round(100 * Math.cos((Math.PI * i) / 3)) / 10,
  Math.round(100 * Math.sin((Math.PI * i) / 3)) / 10,
]);
const moved = hexagon.map(([x, y]): Point => [x + 40, 2 * y]);

function sceneFile(
  dir: string,
  name: string,
  features: [number[] | undefined, number[] | undefined],
): string {
  const file = join(dir, name);
  const shape = (points: Point[], marked: number[] | undefined) => ({
    points,
    ...(marked ? { features: marked } : {}),
  });
  writeFileSync(
    file,
    JSON.stringify({
      version: 2,
      kind: "morph",
      keyframes: [
        { time: 0, shape: shape(hexagon, features[0]) },
        { time: 1, shape: shape(moved, features[1]) },
      ],
      morph: { method: "feature-spline" },
    }),
  );
  return file;
}

const NONE =
  'keyframes[0].shape.features must be at least 3 feature points on every keyframe (a closed outline; morph.method "feature-spline" interpolates only the feature points: mark them, or choose another method); got an array of length 0';

describe("feature-spline scenes without their feature points", () => {
  const dir = scratch("feature-spline");
  const none = sceneFile(dir, "none.json", [undefined, undefined]);

  it("render and sample refuse a scene with none marked, naming the field (exit code 2)", () => {
    const rendered = animlab(["render", none, "-o", join(dir, "none.svg")]);
    expect(rendered.code).toBe(2);
    expect(rendered.stderr.trim()).toBe(`animlab: ${NONE}`);
    const sampled = animlab(["sample", none]);
    expect(sampled.code).toBe(2);
    expect(sampled.stdout).toBe("");
    expect(sampled.stderr.trim()).toBe(`animlab: ${NONE}`);
  });

  it("validate reports the same refusal, so a file it calls ok is one render accepts", () => {
    const checked = animlab(["validate", none]);
    expect(checked.code).toBe(2);
    expect(checked.stdout).toBe("");
    expect(checked.stderr.split("\n")[0]).toBe(`${none}: ${NONE}`);
    const marked = sceneFile(dir, "validated.json", [
      [0, 2, 4],
      [1, 3, 5],
    ]);
    const ok = animlab(["validate", marked]);
    expect(ok.code, ok.stderr).toBe(0);
    expect(ok.stdout).toMatch(/^ok /);
  });

  it("names keyframe 1 when it alone has too few, in the CLI's language too", () => {
    const few = sceneFile(dir, "few.json", [[0, 2, 4], [1]]);
    const en = animlab(["sample", few]);
    expect(en.code).toBe(2);
    expect(en.stderr).toMatch(/^animlab: keyframes\[1\]\.shape\.features must be at least 3 feature points/);
    const zh = animlab(["render", few, "-o", join(dir, "few.svg")], { LANG: "zh_CN.UTF-8" });
    expect(zh.code).toBe(2);
    expect(zh.stderr).toMatch(/keyframes\[1\]\.shape\.features 必须是 at least 3 feature points/);
    expect(zh.stderr).toMatch(/实际为 an array of length 1/);
  });

  it("renders and samples a scene marked as the method asks: the in-betweens are splines through 3 points", () => {
    const marked = sceneFile(dir, "marked.json", [
      [0, 2, 4],
      [1, 3, 5],
    ]);
    const rendered = animlab(["render", marked, "-o", join(dir, "marked.svg")]);
    expect(rendered.code, rendered.stderr).toBe(0);
    const sampled = animlab(["sample", marked]);
    expect(sampled.code, sampled.stderr).toBe(0);
    const frames = (JSON.parse(sampled.stdout) as { frames: { points: unknown[] }[] }).frames;
    // A closed Cardinal spline through the 3 interpolated feature points, grain 12: 36 samples.
    expect(frames.length).toBeGreaterThan(2);
    for (const frame of frames) expect(frame.points.length).toBe(36);
  });
});
