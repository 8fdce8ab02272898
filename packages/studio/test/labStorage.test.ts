import { type MotionScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { PATH_SCENE_MODEL } from "../src/labs/pathSceneModel.js";
import { motionSceneModel } from "../src/motion/motionSceneModel.js";
import { SceneMotionCache } from "../src/motion/sceneMotionCache.js";
import { restoreAutosave, sceneStorageKey, viewStorageKey } from "../src/state/autosave.js";
import { OPEN_LAB_STORAGE_KEY, readOpenLab, writeOpenLab } from "../src/state/openLabMemory.js";

/** An in-memory Storage. */
function memoryStorage(): Storage {
  const items = new Map<string, string>();
  return {
    get length() {
      return items.size;
    },
    clear: () => items.clear(),
    getItem: (key) => items.get(key) ?? null,
    key: (index) => [...items.keys()][index] ?? null,
    removeItem: (key) => void items.delete(key),
    setItem: (key, value) => void items.set(key, String(value)),
  };
}

const motion = (keys: { t: number; s: number }[]): unknown => ({
  version: 1,
  kind: "motion",
  path: {
    points: [
      [0, 0],
      [100, 0],
      [200, 50],
    ],
  },
  motion: { profile: { type: "velocity-curve", keys, tension: 0.5 } },
});

describe("per-lab storage", () => {
  it("keys: the Path lab keeps the original key, other labs add their kind", () => {
    expect(sceneStorageKey("path")).toBe("animlab.scene.v1");
    expect(sceneStorageKey("motion")).toBe("animlab.scene.v1.motion");
    expect(viewStorageKey("motion")).toBe("animlab.studio.view.v1.motion");
  });

  it("restores each lab's own scene and view; a scene of another kind is invalid", () => {
    const storage = memoryStorage();
    const model = motionSceneModel(new SceneMotionCache());
    expect(restoreAutosave(storage, model)).toEqual({ kind: "none" });
    const good = motion([
      { t: 0, s: 0 },
      { t: 0.5, s: 0.5 },
      { t: 1, s: 1 },
    ]);
    storage.setItem(sceneStorageKey("motion"), JSON.stringify(good));
    storage.setItem(viewStorageKey("motion"), JSON.stringify({ scale: 2, offsetX: 1, offsetY: 3 }));
    const restored = restoreAutosave(storage, model);
    expect(restored.kind).toBe("restored");
    if (restored.kind === "restored") {
      expect((restored.scene as MotionScene).motion.profile.type).toBe("velocity-curve");
      expect(restored.view).toEqual({ scale: 2, offsetX: 1, offsetY: 3 });
    }
    storage.setItem(sceneStorageKey("path"), JSON.stringify(good));
    const wrongKind = restoreAutosave(storage, PATH_SCENE_MODEL);
    expect(wrongKind.kind).toBe("invalid");
    if (wrongKind.kind === "invalid")
      expect(wrongKind.error.message).toMatch(/kind: expected a "path" scene/);
  });

  it("the Motion lab refuses what the schema and core's build refuse, with the JSON path", () => {
    const model = motionSceneModel(new SceneMotionCache());
    // Keys whose spline runs back in time: the schema refuses them.
    const back = motion([
      { t: 0, s: 0 },
      { t: 0.45, s: 0.5 },
      { t: 0.5, s: 0.55 },
      { t: 1, s: 1 },
    ]);
    expect(() => parseSceneOfKind(back, "motion")).toThrow(
      /motion\.profile\.keys\[1\]: between keys 1 and 2/,
    );
    expect(() => model.parse(back, "bad.json")).toThrow(
      /^bad\.json: invalid scene: motion\.profile\.keys\[1\]/,
    );
    // An absolute distance beyond the path's length: the schema lets it through, the build refuses it.
    const far = {
      ...(motion([
        { t: 0, s: 0 },
        { t: 1, s: 1 },
      ]) as object),
      motion: { distance: { unit: "absolute", to: 1e9 } },
    };
    expect(() => parseSceneOfKind(far, "motion")).not.toThrow();
    expect(() => model.parse(far, "far.json")).toThrow(/^far\.json: invalid scene: motion\.distance\.to/);
  });

  it("remembers the open lab, ignoring unknown values", () => {
    const storage = memoryStorage();
    expect(readOpenLab(storage, ["path", "motion"])).toBeNull();
    expect(writeOpenLab(storage, "motion")).toBe(true);
    expect(readOpenLab(storage, ["path", "motion"])).toBe("motion");
    storage.setItem(OPEN_LAB_STORAGE_KEY, "teapot");
    expect(readOpenLab(storage, ["path", "motion"])).toBeNull();
  });
});
