import { cylinderMesh, type FfdScene, LatticeAnimation, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { withControlPointMoved, withDivisions, withLatticeReset } from "../src/ffd/ffdEdits.js";

const mesh = cylinderMesh(0.5, 4, 8, 8);
const scene = (animation: object = {}): FfdScene =>
  parseSceneOfKind(
    {
      version: 1,
      kind: "ffd",
      mesh: { type: "builtin", name: "cylinder", resolution: 8 },
      lattice: { divisions: [2, 2, 2] },
      animation,
    },
    "ffd",
  );

describe("withControlPointMoved (where a drag is stored)", () => {
  it("gives a scene without keyframes one keyframe at t = 0 holding the offset", () => {
    const next = withControlPointMoved(scene(), mesh.positions, 2.5, [1, 2, 1], [0.5, 0, 0]);
    expect(next.animation.keyframes).toEqual([
      { time: 0, moves: [{ point: [1, 2, 1], offset: [0.5, 0, 0] }] },
    ]);
    const again = withControlPointMoved(next, mesh.positions, 1, [1, 2, 1], [0.25, 1, 0]);
    expect(again.animation.keyframes[0]!.moves).toEqual([{ point: [1, 2, 1], offset: [0.75, 1, 0] }]);
    expect(() => parseSceneOfKind(again, "ffd")).not.toThrow();
  });

  it("adds to the keyframe at the current time", () => {
    const start = scene({
      keyframes: [{ time: 0 }, { time: 2, moves: [{ point: [0, 0, 0], offset: [1, 0, 0] }] }],
    });
    const next = withControlPointMoved(start, mesh.positions, 2, [0, 0, 0], [1, 2, 3]);
    expect(next.animation.keyframes[1]!.moves).toEqual([{ point: [0, 0, 0], offset: [2, 2, 3] }]);
  });

  it("between keyframes inserts one holding the interpolated state plus the move", () => {
    const start = scene({
      timing: "linear",
      keyframes: [{ time: 0 }, { time: 2, moves: [{ point: [0, 0, 0], offset: [1, 0, 0] }] }],
    });
    const next = withControlPointMoved(start, mesh.positions, 1, [2, 2, 2], [0, 1, 0]);
    expect(next.animation.keyframes.map((k) => k.time)).toEqual([0, 1, 2]);
    expect(next.animation.keyframes[1]!.moves).toEqual([
      { point: [0, 0, 0], offset: [0.5, 0, 0] },
      { point: [2, 2, 2], offset: [0, 1, 0] },
    ]);
    // The rest of the animation is kept: at t = 2 the lattice is as before.
    const before = new LatticeAnimation(start, mesh.positions).setTime(2).slice();
    const after = new LatticeAnimation(parseSceneOfKind(next, "ffd"), mesh.positions).setTime(2);
    expect(Array.from(after)).toEqual(Array.from(before));
  });
});

describe("lattice edits", () => {
  it("new divisions drop the moves of points that no longer exist; reset clears the animation", () => {
    const start = scene({ keyframes: [{ time: 0, moves: [{ point: [2, 2, 2], offset: [1, 0, 0] }] }] });
    const smaller = withDivisions(start, [1, 2, 2]);
    expect(smaller.animation.keyframes[0]!.moves).toEqual([]);
    expect(() => parseSceneOfKind(smaller, "ffd")).not.toThrow();
    const reset = withLatticeReset(scene({ deformers: [{ type: "twist", to: 1 }] }));
    expect(reset.animation.deformers).toEqual([]);
    expect(reset.animation.keyframes).toEqual([]);
  });
});
