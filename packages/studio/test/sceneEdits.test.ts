import { type PathScene, parseScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import {
  minimumPointCount,
  withCompareTensions,
  withPointDeleted,
  withPointInserted,
  withPointMoved,
} from "../src/state/sceneEdits.js";

const base = (): PathScene =>
  parseSceneOfKind(
    {
      version: 1,
      kind: "path",
      path: {
        points: [
          [0, 0],
          [10, 10],
          [20, 0],
        ],
        curve: {
          type: "kochanek-bartels",
          tension: 0.2,
          continuity: 0,
          bias: 0,
          keys: [{ tension: 1 }, { tension: 0 }, { tension: -1 }],
        },
      },
    },
    "path",
  );

describe("scene edits", () => {
  it("never mutate their input", () => {
    const scene = base();
    const frozen = JSON.stringify(scene);
    withPointMoved(scene, 1, [5, 5]);
    withPointInserted(scene, 1, [5, 5]);
    withPointDeleted(scene, 0);
    withCompareTensions(scene, [0, 1]);
    expect(JSON.stringify(scene)).toBe(frozen);
  });

  it("keep one Kochanek-Bartels key per point, new keys taking the curve's T, C, B", () => {
    const inserted = parseSceneOfKind(withPointInserted(base(), 1, [5, 5]), "path");
    expect(inserted.path.points).toEqual([
      [0, 0],
      [5, 5],
      [10, 10],
      [20, 0],
    ]);
    const curve = inserted.path.curve;
    expect(curve.type === "kochanek-bartels" && curve.keys?.map((k) => k.tension)).toEqual([1, 0.2, 0, -1]);
    const deleted = parseSceneOfKind(withPointDeleted(base(), 0), "path");
    const keys = deleted.path.curve.type === "kochanek-bartels" ? deleted.path.curve.keys : undefined;
    expect(keys?.map((k) => k.tension)).toEqual([0, -1]);
  });

  it("compare tensions on sets the list; off removes the field", () => {
    const on = withCompareTensions(base(), [0, 0.5]);
    expect(on.display.compareTensions).toEqual([0, 0.5]);
    const off = withCompareTensions(on, null);
    expect("compareTensions" in off.display).toBe(false);
    expect(() => parseScene(off)).not.toThrow();
  });

  it("the minimum point count follows core's rule (2 open, 3 closed)", () => {
    const scene = base();
    expect(minimumPointCount(scene.path)).toBe(2);
    expect(minimumPointCount({ ...scene.path, closed: true })).toBe(3);
    expect(() =>
      parseScene(withPointDeleted({ ...scene, path: { ...scene.path, closed: true } }, 0)),
    ).toThrow(/at least 3 points/);
  });
});
