import { buildSceneMorph, type MorphScene, parseSceneOfKind } from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  KEYFRAME_TIME_STEP,
  newKeyframeTime,
  newMorphScene,
  retimeRange,
  roundKeyTime,
  withKeyframeDeleted,
  withKeyframeDuplicated,
  withKeyframeInserted,
  withKeyframeMoved,
  withKeyframeRetimed,
  withKeyShapeDrawn,
} from "../src/morph/morphKeyframeEdits.js";

// The Morph lab's keyframe edits (morphKeyframeEdits.ts): each candidate is parsed by core's
// schema here as the lab's store does, so "accepted" means what the studio would accept.

type Point = [number, number];
const square: Point[] = [
  [0, 0],
  [10, 0],
  [10, 10],
  [0, 10],
];
const triangle: Point[] = [
  [0, 0],
  [12, 0],
  [6, 9],
];
const shifted = (points: Point[], dx: number): Point[] => points.map(([x, y]) => [x + dx, y]);

function scene(times: number[], extra: Record<string, unknown> = {}): MorphScene {
  return parseSceneOfKind(
    {
      version: 2,
      kind: "morph",
      keyframes: times.map((time, k) => ({
        time,
        shape: { points: shifted(square, 20 * k), features: [0, 2] },
      })),
      ...extra,
    },
    "morph",
  );
}

const accept = (candidate: MorphScene) => parseSceneOfKind(candidate, "morph");

describe("newKeyframeTime: where a new keyframe goes", () => {
  it("at the timeline's time strictly between keyframes, rounded to the time step", () => {
    expect(newKeyframeTime(scene([0, 1]), 0.4)).toBe(0.4);
    expect(newKeyframeTime(scene([0, 1]), 0.123456)).toBe(0.123);
  });

  it("one interval after the last keyframe when the timeline is on a keyframe or at an end", () => {
    expect(newKeyframeTime(scene([0, 1]), 0)).toBe(2);
    expect(newKeyframeTime(scene([0, 1]), 1)).toBe(2);
    expect(newKeyframeTime(scene([0, 0.5, 2]), 0.5)).toBe(3.5);
    expect(newKeyframeTime(scene([0, 1]), 0.0004)).toBe(2);
  });

  it("never on an existing keyframe, always accepted by core once inserted (property)", () => {
    fc.assert(
      fc.property(
        fc.uniqueArray(fc.integer({ min: 0, max: 5000 }), { minLength: 2, maxLength: 6 }),
        fc.double({ min: 0, max: 5, noNaN: true }),
        (steps, time) => {
          const times = [...steps].sort((a, b) => a - b).map((s) => s * KEYFRAME_TIME_STEP);
          const base = scene(times.map(roundKeyTime));
          const at = newKeyframeTime(base, time);
          expect(base.keyframes.some((k) => k.time === at)).toBe(false);
          const { scene: added, key } = withKeyframeInserted(base, at, { points: triangle });
          const parsed = accept(added);
          expect(parsed.keyframes[key]!.time).toBe(at);
          expect(parsed.keyframes).toHaveLength(base.keyframes.length + 1);
        },
      ),
    );
  });
});

describe("adding, duplicating, deleting, moving keyframes", () => {
  it("a drawn keyframe with another point count switches index correspondence to auto", () => {
    const { scene: added, key, notes } = withKeyframeInserted(scene([0, 1]), 0.5, { points: triangle });
    expect(key).toBe(1);
    expect(added.keyframes.map((k) => k.time)).toEqual([0, 0.5, 1]);
    expect(added.keyframes[1]!.shape.points).toEqual(triangle);
    expect(added.morph.correspondence.mode).toBe("auto");
    expect(notes).toEqual(["correspondence-auto"]);
    expect(() => buildSceneMorph(accept(added))).not.toThrow();
  });

  it("a duplicate copies the outline, its feature points and keeps index correspondence", () => {
    const base = scene([0, 1]);
    const { scene: added, key, notes } = withKeyframeDuplicated(base, 1, 2);
    expect(key).toBe(2);
    expect(notes).toEqual([]);
    expect(added.keyframes[2]).toEqual({ time: 2, shape: base.keyframes[1]!.shape });
    expect(added.keyframes[2]!.shape.points).not.toBe(base.keyframes[1]!.shape.points);
    const morph = buildSceneMorph(accept(added));
    // The copy holds still: the in-between between keyframe 1 and its copy is the outline itself.
    const frame = morph.frameAt(1.5).points;
    shifted(square, 20)
      .flat()
      .forEach((v, i) => {
        expect(Math.abs(frame[i]! - v)).toBeLessThan(1e-12);
      });
  });

  it("delete keeps the others; hints naming points the rest lack are dropped", () => {
    const base = withKeyframeInserted(scene([0, 2]), 1, { points: [...square, [5, 12]] }).scene;
    const hinted = {
      ...base,
      morph: {
        ...base.morph,
        correspondence: { ...base.morph.correspondence, hints: [[4, 4] as [number, number]] },
      },
    };
    // Point 4 exists only in the middle keyframe, so the hint cannot hold (core refuses it)...
    expect(() => buildSceneMorph(accept(hinted))).toThrow();
    const { scene: left, key, notes } = withKeyframeDeleted(hinted, 0);
    expect(key).toBe(0);
    expect(left.keyframes.map((k) => k.time)).toEqual([1, 2]);
    // ...and is still invalid for keyframe 2 (4 points): dropped.
    expect(notes).toEqual(["hints-dropped"]);
    expect(left.morph.correspondence.hints).toEqual([]);
    expect(() => buildSceneMorph(accept(left))).not.toThrow();
  });

  it("moving a keyframe swaps the outlines and keeps the times; at an end it changes nothing", () => {
    const base = scene([0, 1, 3]);
    const { scene: moved, key } = withKeyframeMoved(base, 0, 1);
    expect(key).toBe(1);
    expect(moved.keyframes.map((k) => k.time)).toEqual([0, 1, 3]);
    expect(moved.keyframes[0]!.shape).toBe(base.keyframes[1]!.shape);
    expect(moved.keyframes[1]!.shape).toBe(base.keyframes[0]!.shape);
    expect(moved.keyframes[2]).toBe(base.keyframes[2]);
    expect(withKeyframeMoved(base, 0, -1).scene).toBe(base);
    expect(withKeyframeMoved(base, 2, 1).scene).toBe(base);
    // Moving back restores every outline.
    expect(withKeyframeMoved(moved, 1, -1).scene.keyframes).toEqual(base.keyframes);
  });

  it("the pen and brush go with the outline: a duplicate copies them, a move takes them along", () => {
    const base = scene([0, 1, 3]);
    const styled: MorphScene = {
      ...base,
      keyframes: base.keyframes.map((k, i) =>
        i === 1 ? { ...k, stroke: "#ff0000", strokeWidth: 6, fill: "#00ff00" } : k,
      ),
    };
    const { scene: added } = withKeyframeDuplicated(styled, 1, 2);
    expect(added.keyframes[2]).toMatchObject({ time: 2, stroke: "#ff0000", strokeWidth: 6, fill: "#00ff00" });
    accept(added);
    const { scene: moved } = withKeyframeMoved(styled, 1, 1);
    expect(moved.keyframes.map((k) => k.time)).toEqual([0, 1, 3]);
    expect(moved.keyframes[2]).toMatchObject({ time: 3, stroke: "#ff0000", strokeWidth: 6, fill: "#00ff00" });
    expect(moved.keyframes[1]!.fill).toBeUndefined();
    expect(moved.keyframes[1]!.shape).toBe(styled.keyframes[2]!.shape);
    expect(withKeyframeMoved(moved, 2, -1).scene.keyframes).toEqual(styled.keyframes);
  });

  it("a drawn outline replaces the keyframe's points and drops its feature points and name", () => {
    const base = scene([0, 1]);
    const { scene: drawn, notes } = withKeyShapeDrawn(base, 0, triangle);
    expect(drawn.keyframes[0]!.shape).toEqual({ points: triangle });
    expect(drawn.keyframes[1]).toBe(base.keyframes[1]);
    expect(notes).toEqual(["correspondence-auto"]);
    expect(() => buildSceneMorph(accept(drawn))).not.toThrow();
  });
});

describe("retiming", () => {
  it("clamps between the neighbours, a time step away, on whole time steps", () => {
    const base = scene([0, 1, 2]);
    expect(retimeRange(base, 1)).toEqual({ min: 0 + KEYFRAME_TIME_STEP, max: 2 - KEYFRAME_TIME_STEP });
    expect(withKeyframeRetimed(base, 1, 0.25).keyframes[1]!.time).toBe(0.25);
    expect(withKeyframeRetimed(base, 1, -5).keyframes[1]!.time).toBe(0.001);
    expect(withKeyframeRetimed(base, 1, 7).keyframes[1]!.time).toBe(1.999);
    expect(withKeyframeRetimed(base, 1, 1.23449).keyframes[1]!.time).toBe(1.234);
    expect(withKeyframeRetimed(base, 2, 9).keyframes[2]!.time).toBe(9);
    expect(withKeyframeRetimed(base, 1, 1)).toBe(base);
  });

  it("neighbours not on the time grid: the nearest whole step inside the range", () => {
    const base = scene([0, 0.3333, 0.3358]);
    const retimed = withKeyframeRetimed(base, 2, 0.2);
    expect(retimed.keyframes[2]!.time).toBe(0.335);
    expect(() => accept(retimed)).not.toThrow();
    // Between 0.3333 and 0.3356 the range is (0.3343, 0.3346): no whole step, the keyframe stays.
    const tight = scene([0, 0.3333, 0.3345, 0.3356]);
    expect(withKeyframeRetimed(tight, 2, 0.2)).toBe(tight);
  });

  it("any retime of any keyframe is accepted by core and keeps the order (property)", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3 }),
        fc.double({ min: -10, max: 10, noNaN: true }),
        (key, time) => {
          const base = scene([0, 0.5, 1.25, 3]);
          const retimed = accept(withKeyframeRetimed(base, key, time));
          const times = retimed.keyframes.map((k) => k.time);
          for (let k = 1; k < times.length; k++)
            expect(times[k]! - times[k - 1]!).toBeGreaterThanOrEqual(KEYFRAME_TIME_STEP - 1e-12);
          expect(
            Math.abs(times[key]! / KEYFRAME_TIME_STEP - Math.round(times[key]! / KEYFRAME_TIME_STEP)),
          ).toBeLessThan(1e-9);
          times.forEach((t, k) => {
            if (k !== key) expect(t).toBe(base.keyframes[k]!.time);
          });
        },
      ),
    );
  });
});

describe("newMorphScene: the New action's scene", () => {
  it("two drawn outlines at t = 0 and 1, core's defaults, the base's display size", () => {
    const base = scene([0, 1], { display: { width: 640, height: 480 } });
    const made = accept(newMorphScene([square, shifted(square, 30)], "Untitled morph", base));
    expect(made.keyframes).toEqual([
      { time: 0, shape: { points: square } },
      { time: 1, shape: { points: shifted(square, 30) } },
    ]);
    expect(made.closed).toBe(true);
    expect(made.morph.method).toBe("vector");
    expect(made.morph.steps).toBe(9);
    expect(made.morph.correspondence).toEqual({ mode: "index", hints: [] });
    expect([made.display.width, made.display.height]).toEqual([640, 480]);
    // The in-between at t = 0.5 of a square translated by 30: the square translated by 15.
    const frame = buildSceneMorph(made).frameAt(0.5).points;
    shifted(square, 15)
      .flat()
      .forEach((v, i) => {
        expect(Math.abs(frame[i]! - v)).toBeLessThan(1e-12);
      });
  });

  it("outlines of different point counts: automatic correspondence", () => {
    const made = accept(newMorphScene([square, triangle], "t", scene([0, 1])));
    expect(made.morph.correspondence.mode).toBe("auto");
    expect(() => buildSceneMorph(made)).not.toThrow();
  });
});
