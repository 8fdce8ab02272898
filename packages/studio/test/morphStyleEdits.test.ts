import { type MorphScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { withKeyStyle } from "../src/morph/morphStyleEdits.js";

/** The pen and brush edit of the Morph lab's panel (morph/morphStyleEdits.ts). */

const scene = parseSceneOfKind(
  {
    version: 2,
    kind: "morph",
    keyframes: [
      {
        time: 0,
        shape: {
          points: [
            [0, 0],
            [1, 0],
            [0, 1],
          ],
        },
        stroke: "#112233",
      },
      {
        time: 1,
        shape: {
          points: [
            [0, 0],
            [2, 0],
            [0, 2],
          ],
        },
      },
    ],
  },
  "morph",
) as MorphScene;

describe("withKeyStyle", () => {
  it("sets the given fields of one keyframe and leaves the others as they are", () => {
    const next = withKeyStyle(scene, 1, { fill: "#ff0000", strokeWidth: 6 });
    expect(next.keyframes[1]).toEqual({ ...scene.keyframes[1], fill: "#ff0000", strokeWidth: 6 });
    expect(next.keyframes[0]).toBe(scene.keyframes[0]);
    expect(scene.keyframes[1]).not.toHaveProperty("fill"); // the input is not mutated
  });

  it("removes a field given as undefined (the keyframe falls back to its default), and core accepts the result", () => {
    const next = withKeyStyle(scene, 0, { stroke: undefined, fill: "none" });
    expect(next.keyframes[0]).not.toHaveProperty("stroke");
    expect(next.keyframes[0]!.fill).toBe("none");
    expect(parseSceneOfKind(next, "morph")).toEqual(next);
  });
});
