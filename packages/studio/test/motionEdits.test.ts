import { type MotionScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import {
  isEndKey,
  keyInsertionIndex,
  velocityCurveOf,
  withKeyDeleted,
  withKeyInserted,
  withKeyMoved,
  withMotionDisplay,
  withObject,
  withOrientation,
} from "../src/motion/motionEdits.js";

const scene = (): MotionScene =>
  parseSceneOfKind(
    {
      version: 1,
      kind: "motion",
      path: {
        points: [
          [0, 0],
          [100, 0],
          [200, 50],
        ],
      },
      motion: {
        profile: {
          type: "velocity-curve",
          keys: [
            { t: 0, s: 0 },
            { t: 0.5, s: 0.4 },
            { t: 1, s: 1 },
          ],
        },
      },
    },
    "motion",
  );

describe("motion edits", () => {
  it("move, insert and delete velocity-curve keys without touching the input", () => {
    const base = scene();
    const frozen = JSON.stringify(base);
    const moved = withKeyMoved(base, 1, { t: 0.6, s: 0.5 });
    expect(velocityCurveOf(moved)?.keys[1]).toEqual({ t: 0.6, s: 0.5 });
    const inserted = withKeyInserted(base, { t: 0.25, s: 0.1 });
    expect(velocityCurveOf(inserted)?.keys.map((k) => k.t)).toEqual([0, 0.25, 0.5, 1]);
    const deleted = withKeyDeleted(inserted, 2);
    expect(velocityCurveOf(deleted)?.keys.map((k) => k.t)).toEqual([0, 0.25, 1]);
    expect(JSON.stringify(base)).toBe(frozen);
    // Every edit is a valid candidate for core.
    for (const candidate of [moved, inserted, deleted])
      expect(() => parseSceneOfKind(candidate, "motion")).not.toThrow();
  });

  it("a key moved past its neighbour is left for core to refuse, naming the key", () => {
    const back = withKeyMoved(scene(), 1, { t: 0, s: 0.4 });
    expect(() => parseSceneOfKind(back, "motion")).toThrow(
      /motion\.profile\.keys\[1\]\.t: times must increase/,
    );
  });

  it("keys are inserted at their place in time; the end keys are marked", () => {
    const keys = [
      { t: 0, s: 0 },
      { t: 0.5, s: 0.5 },
      { t: 1, s: 1 },
    ];
    expect(keyInsertionIndex(keys, 0.2)).toBe(1);
    expect(keyInsertionIndex(keys, 0.7)).toBe(2);
    expect(keyInsertionIndex(keys, 1.5)).toBe(3);
    expect([0, 1, 2].map((i) => isEndKey(keys, i))).toEqual([true, false, true]);
  });

  it("key edits leave other profiles alone", () => {
    const constant: MotionScene = {
      ...scene(),
      motion: { ...scene().motion, profile: { type: "constant" } },
    };
    expect(withKeyMoved(constant, 1, { t: 0.5, s: 0.5 })).toBe(constant);
    expect(withKeyInserted(constant, { t: 0.5, s: 0.5 })).toBe(constant);
    expect(velocityCurveOf(constant)).toBeUndefined();
  });

  it("orientation, object and display edits merge into their objects", () => {
    const base = scene();
    expect(withOrientation(base, { banking: 0.5 }).motion.orientation).toEqual({
      ...base.motion.orientation,
      banking: 0.5,
    });
    expect(withObject(base, { model: "arrow" }).motion.object).toEqual({ model: "arrow", size: 0 });
    expect(withMotionDisplay(base, { markerCount: 7 }).display.markerCount).toBe(7);
  });
});
