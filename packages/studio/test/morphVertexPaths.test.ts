import { readFileSync } from "node:fs";
import { type MorphScene, parseSceneOfKind, perimeter } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { morphWithMethod, vertexPaths } from "../src/explain/morphVertexPaths.js";

function example(id: string): MorphScene {
  const json = JSON.parse(readFileSync(new URL(`../../../examples/${id}.json`, import.meta.url), "utf8"));
  return parseSceneOfKind(json, "morph");
}

/** Largest distance of a path's points from the line through its ends. */
function bulge(path: Float64Array): number {
  const [x0, y0] = [path[0]!, path[1]!];
  const [x1, y1] = [path[path.length - 2]!, path[path.length - 1]!];
  const length = Math.hypot(x1 - x0, y1 - y0);
  let worst = 0;
  for (let i = 0; i < path.length; i += 2) {
    if (length === 0) {
      worst = Math.max(worst, Math.hypot(path[i]! - x0, path[i + 1]! - y0));
      continue;
    }
    const d = Math.abs((x1 - x0) * (path[i + 1]! - y0) - (y1 - y0) * (path[i]! - x0)) / length;
    worst = Math.max(worst, d);
  }
  return worst;
}

describe("vertexPaths", () => {
  const arm = example("morph-arm");

  it("are straight chords for linear, bulging arcs for vector (the arm's wrist)", () => {
    const linear = vertexPaths(morphWithMethod(arm, "linear"), 0, 24);
    const vector = vertexPaths(morphWithMethod(arm, "vector"), 0, 24);
    expect(linear.paths).toHaveLength(arm.keyframes[0]!.shape.points.length);
    for (const path of linear.paths) expect(bulge(path)).toBeLessThan(1e-9);
    // The wrist (point 2) turns 100° about the elbow (point 1, fixed): an arc of radius |forearm|.
    const wrist = vector.paths[2]!;
    const elbow = arm.keyframes[0]!.shape.points[1]!;
    const radius = Math.hypot(wrist[0]! - elbow[0]!, wrist[1]! - elbow[1]!);
    for (let i = 0; i < wrist.length; i += 2) {
      expect(Math.abs(Math.hypot(wrist[i]! - elbow[0]!, wrist[i + 1]! - elbow[1]!) - radius)).toBeLessThan(
        1e-9 * radius,
      );
    }
    expect(bulge(wrist)).toBeGreaterThan(0.1 * radius);
  });

  it("start and end on the keyframes, exactly", () => {
    const linear = vertexPaths(morphWithMethod(arm, "linear"), 0, 10);
    arm.keyframes[0]!.shape.points.forEach((p, i) => {
      expect([linear.paths[i]![0], linear.paths[i]![1]]).toEqual(p);
      expect([linear.paths[i]![20], linear.paths[i]![21]]).toEqual(arm.keyframes[1]!.shape.points[i]);
    });
  });
});

describe("the vector chain's end the closure-gap figure draws (core's MorphFrame.chainEnd)", () => {
  for (const id of [
    "morph-pencil-flipped",
    "morph-apple-jar",
    "morph-car",
    "morph-rectangles",
    "morph-horse",
  ]) {
    it(`|P_n − P_0| = the closure gap core reports (${id})`, () => {
      const scene = example(id);
      if (!scene.closed) return;
      const vector = morphWithMethod(scene, "vector");
      const t0 = vector.times[0]!;
      const t1 = vector.times[1]!;
      for (const x of [0, 0.1, 0.37, 0.5, 0.9, 1]) {
        const { points, chainEnd: end, chainGap: gap } = vector.frameAt(t0 + x * (t1 - t0));
        expect(Math.abs(Math.hypot(end[0] - points[0]!, end[1] - points[1]!) - gap)).toBeLessThanOrEqual(
          1e-9 * Math.max(1, gap),
        );
      }
    });
  }

  it("measures a real gap where the edges turn unevenly, none on a rigid rotation", () => {
    const jar = example("morph-apple-jar");
    const vector = morphWithMethod(jar, "vector");
    const time = (jar.keyframes[0]!.time + jar.keyframes[1]!.time) / 2;
    const mid = vector.frameAt(time);
    // 5.9 % of the perimeter, as core's qualityAt says.
    const fraction = vector.qualityAt(time).closureGap;
    expect(fraction).toBeGreaterThan(0.05);
    expect(
      Math.abs(
        Math.hypot(mid.chainEnd[0] - mid.points[0]!, mid.chainEnd[1] - mid.points[1]!) /
          perimeter(mid.points, true) -
          fraction,
      ),
    ).toBeLessThan(1e-12);
    const rectangles = example("morph-rectangles");
    const rigid = morphWithMethod(rectangles, "vector");
    const still = rigid.frameAt(0.5 * (rectangles.keyframes[0]!.time + rectangles.keyframes[1]!.time));
    expect(still.chainGap).toBeLessThan(1e-9);
  });
});
