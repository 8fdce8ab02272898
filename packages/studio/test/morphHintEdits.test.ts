import { type MorphScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import {
  hintLetter,
  withHintAdded,
  withHintRemoved,
  withKeyPointDeleted,
  withKeyPointInserted,
  withKeyShapeImported,
} from "../src/morph/morphEdits.js";

const square: [number, number][] = [
  [0, 0],
  [10, 0],
  [10, 10],
  [0, 10],
];
const scene = (hints: [number, number][] = []): MorphScene =>
  parseSceneOfKind(
    {
      version: 1,
      kind: "morph",
      keyframes: [
        { time: 0, shape: { points: square, features: [0, 2] } },
        { time: 1, shape: { points: square.map(([x, y]) => [x + 20, y]) } },
      ],
      morph: { correspondence: { mode: "index", hints } },
    },
    "morph",
  );

describe("hint edits", () => {
  it("append and remove hints, leaving the rest of the scene", () => {
    const one = withHintAdded(scene(), [0, 2]);
    const two = withHintAdded(one, [1, 3]);
    expect(two.morph.correspondence.hints).toEqual([
      [0, 2],
      [1, 3],
    ]);
    expect(withHintRemoved(two, 0).morph.correspondence.hints).toEqual([[1, 3]]);
    expect(two.keyframes).toEqual(scene().keyframes);
    // core accepts the result.
    expect(() => parseSceneOfKind(two, "morph")).not.toThrow();
  });

  it("letters hints a, b, ..., z, a2, ...", () => {
    expect([0, 1, 25, 26, 27, 52].map(hintLetter)).toEqual(["a", "b", "z", "a2", "b2", "a3"]);
  });
});

describe("withKeyShapeImported", () => {
  it("replaces one keyframe's points and features, switches index correspondence to auto and drops hints", () => {
    const points: [number, number][] = [
      [0, 0],
      [5, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    const { scene: next, notes } = withKeyShapeImported(
      scene([[0, 1]]),
      0,
      points,
      [0, 2, 3, 4],
      "drop.svg <path>",
    );
    expect(next.keyframes[0]!.shape).toEqual({ name: "drop.svg <path>", points, features: [0, 2, 3, 4] });
    expect(next.keyframes[1]).toEqual(scene().keyframes[1]);
    expect(next.morph.correspondence).toEqual({ mode: "auto", hints: [] });
    expect(notes).toHaveLength(2);
    expect(() => parseSceneOfKind(next, "morph")).not.toThrow();
    // Same count, no hints: nothing else changes.
    const same = withKeyShapeImported(scene(), 1, square as [number, number][], [], "s.svg");
    expect(same.notes).toEqual([]);
    expect(same.scene.morph.correspondence.mode).toBe("index");
    expect(same.scene.keyframes[1]!.shape.features).toBeUndefined();
  });
});

describe("hints follow their points through inserts and deletes", () => {
  const hinted = (mode: "index" | "auto") =>
    parseSceneOfKind(
      {
        ...scene([
          [1, 2],
          [3, 0],
        ]),
        morph: {
          ...scene().morph,
          correspondence: {
            mode,
            hints: [
              [1, 2],
              [3, 0],
            ],
          },
        },
      },
      "morph",
    );

  it("with index correspondence, both sides of every hint are renumbered; a deleted point's hints go", () => {
    expect(withKeyPointInserted(hinted("index"), 0, 2, [5, 5]).morph.correspondence.hints).toEqual([
      [1, 3],
      [4, 0],
    ]);
    expect(withKeyPointDeleted(hinted("index"), 1, 0).morph.correspondence.hints).toEqual([[0, 1]]);
  });

  it("with automatic correspondence and two keyframes, only the edited keyframe's side moves", () => {
    expect(withKeyPointInserted(hinted("auto"), 0, 0, [5, 5]).morph.correspondence.hints).toEqual([
      [2, 2],
      [4, 0],
    ]);
    expect(withKeyPointInserted(hinted("auto"), 1, 1, [5, 5]).morph.correspondence.hints).toEqual([
      [1, 3],
      [3, 0],
    ]);
    const deleted = withKeyPointDeleted(hinted("auto"), 0, 1);
    expect(deleted.morph.correspondence.hints).toEqual([[2, 0]]);
    expect(() => parseSceneOfKind(deleted, "morph")).not.toThrow();
  });
});
