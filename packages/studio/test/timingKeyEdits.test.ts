import { buildSceneMotion, controlPointLength, type MotionScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import {
  nearestControlPoint,
  roundTime,
  seedTimingKeys,
  timingKeysOf,
  withTimingKeyAdded,
  withTimingKeyAtDistance,
  withTimingKeyAtPoint,
  withTimingKeyChanged,
  withTimingKeyDeleted,
} from "../src/motion/timingKeyEdits.js";

const POINTS = [
  [0, 0],
  [60, 40],
  [90, 120],
  [170, 140],
];

function scene(motion: object = {}): MotionScene {
  return parseSceneOfKind(
    { version: 2, kind: "motion", path: { points: POINTS }, motion: { duration: 4, ...motion } },
    "motion",
  );
}

describe("timing key edits (the Motion lab's Timing keys panel)", () => {
  it("seeds keys with the motion's start and end, and adds a key in time order", () => {
    const base = scene();
    const built = buildSceneMotion(base);
    expect(seedTimingKeys(base, built)).toEqual([
      { time: 0, point: 0, ease: "ease-in-out" },
      { time: 4, point: 3, ease: "ease-in-out" },
    ]);
    const { scene: keyed, index } = withTimingKeyAdded(base, built, 2, 2);
    expect(index).toBe(1);
    expect(timingKeysOf(keyed)!.map((k) => [k.time, k.point])).toEqual([
      [0, 0],
      [2, 2],
      [4, 3],
    ]);
    // The edit is a scene core accepts, and the car is on point 2 at t = 2.
    const parsed = parseSceneOfKind(keyed, "motion");
    const { motion, arc } = buildSceneMotion(parsed);
    expect(motion.kinematicsAt(2).s).toBe(controlPointLength(arc, 2));
    // A key already at that time moves to the new point instead of doubling.
    const moved = withTimingKeyAdded(keyed, built, 2, 1);
    expect(moved.index).toBe(1);
    expect(timingKeysOf(moved.scene)!.map((k) => k.point)).toEqual([0, 1, 3]);
    expect(base.motion.profile.type).toBe("accelerate-cruise-decelerate"); // input untouched
  });

  it("seeds a partial stretch as distances in the scene's unit", () => {
    const base = scene({ distance: { unit: "fraction", from: 0.25, to: 0.75 } });
    const keys = seedTimingKeys(base, buildSceneMotion(base));
    expect(keys[0]!.distance).toBeCloseTo(0.25, 12);
    expect(keys[1]!.distance).toBeCloseTo(0.75, 12);
  });

  it("switches a key between a point and a distance, edits, and deletes (never the last key)", () => {
    const base = scene();
    const keyed = withTimingKeyAdded(base, buildSceneMotion(base), 1, 1).scene;
    const atDistance = withTimingKeyAtDistance(keyed, 1, 0.4);
    expect(timingKeysOf(atDistance)![1]).toEqual({ time: 1, distance: 0.4, ease: "ease-in-out" });
    const atPoint = withTimingKeyAtPoint(atDistance, 1, 2);
    expect(timingKeysOf(atPoint)![1]).toEqual({ time: 1, point: 2, ease: "ease-in-out" });
    const eased = withTimingKeyChanged(atPoint, 1, { ease: "ease-out", time: 1.5 });
    expect(timingKeysOf(eased)![1]).toEqual({ time: 1.5, point: 2, ease: "ease-out" });
    const two = withTimingKeyDeleted(eased, 1);
    expect(timingKeysOf(two)).toHaveLength(2);
    const one = withTimingKeyDeleted(two, 0);
    expect(timingKeysOf(one)).toHaveLength(1);
    expect(withTimingKeyDeleted(one, 0)).toBe(one);
  });

  it("finds the nearest control point and rounds times to milliseconds", () => {
    expect(nearestControlPoint(POINTS, [88, 118])).toBe(2);
    expect(nearestControlPoint(POINTS, [-5, 3])).toBe(0);
    expect(roundTime(2.0000000001)).toBe(2);
    expect(roundTime(1 / 3)).toBe(0.333);
  });
});
