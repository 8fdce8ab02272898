import { type MorphScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { withDisplay, withKeyPointInserted, withKeyPointMoved, withMorph } from "../src/morph/morphEdits.js";
import { onlyPointsMoved } from "../src/morph/movedPoints.js";

const scene = parseSceneOfKind(
  {
    version: 1,
    kind: "morph",
    keyframes: [
      {
        time: 0,
        shape: {
          points: [
            [0, 0],
            [100, 0],
            [50, 80],
          ],
          features: [0],
        },
      },
      {
        time: 1,
        shape: {
          points: [
            [200, 0],
            [300, 0],
            [250, -80],
          ],
        },
      },
    ],
  },
  "morph",
) as MorphScene;

/** Whether core's full parse accepts the candidate (the fast path must never say yes when it does not). */
function coreAccepts(candidate: unknown): boolean {
  try {
    parseSceneOfKind(candidate, "morph");
    return true;
  } catch {
    return false;
  }
}

describe("onlyPointsMoved", () => {
  it("accepts a keyframe point moved by the lab's edit (and core agrees)", () => {
    const moved = withKeyPointMoved(scene, 1, 2, [260.5, -75]);
    expect(onlyPointsMoved(scene, moved)).toBe(true);
    expect(coreAccepts(moved)).toBe(true);
    // A chain of moves, each against the last accepted scene.
    const again = withKeyPointMoved(moved, 0, 0, [-3, 4]);
    expect(onlyPointsMoved(moved, again)).toBe(true);
    expect(onlyPointsMoved(scene, scene)).toBe(true);
  });

  it("refuses a point core would refuse: NaN, infinite, beyond 1e12, three coordinates, a string", () => {
    for (const bad of [[Number.NaN, 0], [Number.POSITIVE_INFINITY, 0], [2e12, 0], [0, 0, 0], ["1", 0], [1]]) {
      const candidate = withKeyPointMoved(scene, 0, 1, bad as [number, number]);
      expect(onlyPointsMoved(scene, candidate), JSON.stringify(bad)).toBe(false);
      expect(coreAccepts(candidate), JSON.stringify(bad)).toBe(false);
    }
    // The bound itself is a valid coordinate.
    expect(onlyPointsMoved(scene, withKeyPointMoved(scene, 0, 1, [1e12, -1e12]))).toBe(true);
  });

  it("sends every other edit to core's parse: point counts, settings, display, keyframe times, new fields", () => {
    expect(onlyPointsMoved(scene, withKeyPointInserted(scene, 0, 1, [10, 10]))).toBe(false);
    expect(onlyPointsMoved(scene, withMorph(scene, { steps: 3 }))).toBe(false);
    expect(onlyPointsMoved(scene, withDisplay(scene, { showPoints: false }))).toBe(false);
    const retimed = { ...scene, keyframes: scene.keyframes.map((k, i) => (i === 1 ? { ...k, time: 0 } : k)) };
    expect(onlyPointsMoved(scene, retimed)).toBe(false);
    expect(coreAccepts(retimed)).toBe(false);
    const renamed = {
      ...scene,
      keyframes: scene.keyframes.map((k) => ({ ...k, shape: { ...k.shape, name: "x".repeat(500) } })),
    };
    expect(onlyPointsMoved(scene, renamed)).toBe(false);
    expect(onlyPointsMoved(scene, { ...scene, extra: 1 })).toBe(false);
    const withFeature = {
      ...scene,
      keyframes: scene.keyframes.map((k, i) =>
        i === 0 ? { ...k, shape: { ...k.shape, features: [9] } } : k,
      ),
    };
    expect(onlyPointsMoved(scene, withFeature)).toBe(false);
    expect(onlyPointsMoved(scene, null)).toBe(false);
    expect(onlyPointsMoved(scene, { ...scene, keyframes: scene.keyframes.slice(0, 1) })).toBe(false);
  });
});
