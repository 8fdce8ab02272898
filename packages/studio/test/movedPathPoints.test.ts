import { type PathScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { onlyPathPointsMoved } from "../src/state/movedPathPoints.js";
import { withPath, withPointInserted, withPointMoved } from "../src/state/sceneEdits.js";

const scene = parseSceneOfKind(
  {
    version: 1,
    kind: "path",
    path: {
      points: [
        [0, 0],
        [100, 50],
        [200, 0],
      ],
    },
  },
  "path",
) as PathScene;

/** Whether core's full parse accepts the candidate (the fast path must never say yes when it does not). */
function coreAccepts(candidate: unknown): boolean {
  try {
    parseSceneOfKind(candidate, "path");
    return true;
  } catch {
    return false;
  }
}

describe("onlyPathPointsMoved", () => {
  it("says yes for a moved point (the lab's edit), which core accepts too", () => {
    const moved = withPointMoved(scene, 1, [120.5, -3]);
    expect(onlyPathPointsMoved(scene, moved)).toBe(true);
    expect(coreAccepts(moved)).toBe(true);
  });

  it("says no, and core refuses, for bad coordinates or a wrong coordinate count", () => {
    for (const point of [[Number.NaN, 0], [1e13, 0], [1, 2, 3], [1], ["1", 2]]) {
      const candidate = withPointMoved(scene, 1, point as number[]);
      expect(onlyPathPointsMoved(scene, candidate)).toBe(false);
      expect(coreAccepts(candidate)).toBe(false);
    }
  });

  it("says no for any other change (a new point, another field), leaving it to core", () => {
    expect(onlyPathPointsMoved(scene, withPointInserted(scene, 1, [50, 50]))).toBe(false);
    expect(onlyPathPointsMoved(scene, withPath(scene, { grain: 3 }))).toBe(false);
    expect(onlyPathPointsMoved(scene, { ...scene, title: "other" })).toBe(false);
    expect(onlyPathPointsMoved(scene, null)).toBe(false);
  });
});
