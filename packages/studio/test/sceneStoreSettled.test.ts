import { type PathScene, parseScene, type ViewTransform } from "@animlab/core";
import { describe, expect, it } from "vitest";
import type { SceneModel } from "../src/state/sceneModel.js";
import { SceneStore } from "../src/state/sceneStore.js";

// SceneStore.settled (issue 18, point 3): autosave writes at once when an edit is complete and
// debounces only the changes inside a gesture, so a crash loses at most the edit being saved.
// This pins down which changes are complete edits.

const view: ViewTransform = { scale: 1, offsetX: 0, offsetY: 0 };
const model: SceneModel<PathScene> = {
  kind: "path",
  parse: (candidate) => parseScene(candidate) as PathScene,
  fittedView: () => view,
};

function pathScene(tension: number): unknown {
  return {
    version: 2,
    kind: "path",
    path: {
      points: [
        [0, 0],
        [1, 1],
        [2, 0],
        [3, 1],
      ],
      curve: { type: "cardinal", tension },
    },
  };
}

function storeWithLog(): { store: SceneStore<PathScene>; log: string[] } {
  const store = new SceneStore<PathScene>({ scene: model.parse(pathScene(0.5)), view }, model);
  const log: string[] = [];
  const tension = (scene: PathScene) =>
    "tension" in scene.path.curve ? scene.path.curve.tension : Number.NaN;
  store.changed.on((s) => log.push(`changed ${tension(s.scene)}`));
  store.settled.on((s) => log.push(`settled ${tension(s.scene)}`));
  return { store, log };
}

describe("SceneStore.settled: when an edit is complete", () => {
  it("a change without a merge key is complete at once", () => {
    const { store, log } = storeWithLog();
    expect(store.propose(pathScene(0.25)).ok).toBe(true);
    expect(log).toEqual(["changed 0.25", "settled 0.25"]);
  });

  it("a gesture's merged changes are complete when its group closes, once", () => {
    const { store, log } = storeWithLog();
    for (const tension of [0.1, 0.2, 0.3]) store.propose(pathScene(tension), { mergeKey: "tau" });
    expect(log).toEqual(["changed 0.1", "changed 0.2", "changed 0.3"]);
    store.closeGroup();
    store.closeGroup(); // nothing open: no second notice
    expect(log).toEqual(["changed 0.1", "changed 0.2", "changed 0.3", "settled 0.3"]);
  });

  it("undo and redo are complete edits; a refused candidate and a view change are not edits", () => {
    const { store, log } = storeWithLog();
    store.propose(pathScene(0.75));
    log.length = 0;
    store.undo();
    store.redo();
    expect(log).toEqual(["changed 0.5", "settled 0.5", "changed 0.75", "settled 0.75"]);
    log.length = 0;
    expect(store.propose(pathScene(Number.NaN)).ok).toBe(false);
    store.setView(view);
    expect(log).toEqual(["changed 0.75"]);
  });
});
