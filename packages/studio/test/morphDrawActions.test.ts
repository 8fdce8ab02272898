import { type MorphScene, parseSceneOfKind, type ViewTransform } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { DrawActions } from "../src/morph/drawActions.js";
import { featureMarksModel } from "../src/morph/featureMarksModel.js";
import { MorphActions } from "../src/morph/morphActions.js";
import { morphSceneModel, SceneMorphCache } from "../src/morph/morphSceneModel.js";
import { InteractionState } from "../src/state/interaction.js";
import { SceneStore } from "../src/state/sceneStore.js";
import type { StatusBar } from "../src/ui/statusBar.js";

// The Morph lab's drawing commands (drawActions.ts) on a real store with the lab's model: each
// finished outline, keyframe command and mark is one undo step, a mark drag too; a new scene is
// made only when its second outline is drawn.

type Point = [number, number];
const view: ViewTransform = { scale: 1, offsetX: 0, offsetY: 0 };
const square: Point[] = [
  [0, 0],
  [10, 0],
  [10, 10],
  [0, 10],
];
const diamond: Point[] = [
  [40, 5],
  [45, 0],
  [50, 5],
  [45, 10],
];

/** The status line's messages, by kind. */
function recordingStatus(): { status: StatusBar; log: string[] } {
  const log: string[] = [];
  const status = {
    info: (text: string) => log.push(`info: ${text}`),
    warning: (text: string) => log.push(`warning: ${text}`),
    error: (text: string) => log.push(`error: ${text}`),
    clear: () => {},
  } as unknown as StatusBar;
  return { status, log };
}

function lab(timeline = 0) {
  const model = featureMarksModel(morphSceneModel(new SceneMorphCache()));
  const initial = parseSceneOfKind(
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
        },
        {
          time: 1,
          shape: {
            points: [
              [5, 0],
              [6, 0],
              [5, 1],
            ],
          },
        },
      ],
    },
    "morph",
  );
  const store = new SceneStore<MorphScene>({ scene: initial, view }, model);
  const { status, log } = recordingStatus();
  const morph = new MorphActions(store, new InteractionState(), status, () => ({
    width: 1,
    height: 1,
    background: "#fff",
    shapes: [],
  }));
  let time = timeline;
  const draw = new DrawActions(morph, () => time);
  return { store, morph, draw, log, initial, seek: (t: number) => (time = t) };
}

/** Places `points` with the pen and closes the outline (Enter, or a click on the first point). */
function pen(draw: DrawActions, points: Point[]): void {
  for (const p of points) draw.placePenPoint(p);
  expect(draw.closePen()).toBe(true);
}

describe("New scene: a blank canvas, two drawn outlines, one undo step", () => {
  it("the first outline is held, the second makes the scene; undo brings back the old one", () => {
    const { store, draw, morph, initial } = lab();
    draw.newScene();
    expect(draw.draft).toEqual({ kind: "scene", shapes: [] });
    expect(draw.tool).toBe("pen");
    pen(draw, square);
    expect(store.scene).toBe(initial);
    expect(draw.draft).toEqual({ kind: "scene", shapes: [square] });
    pen(draw, diamond);
    expect(draw.draft).toBeNull();
    expect(draw.tool).toBe("edit");
    expect(store.scene.keyframes.map((k) => [k.time, k.shape.points])).toEqual([
      [0, square],
      [1, diamond],
    ]);
    expect(store.scene.morph.correspondence.mode).toBe("index");
    expect(morph.activeKey).toBe(1);
    expect(store.undo()).toBe(true);
    expect(store.scene).toBe(initial);
    expect(store.canUndo).toBe(false);
  });

  it("too few pen points are refused with a message; Escape drops the points, then the draft", () => {
    const { draw, log, store, initial } = lab();
    draw.newScene();
    draw.placePenPoint([0, 0]);
    draw.placePenPoint([1, 1]);
    expect(draw.closePen()).toBe(false);
    expect(log.at(-1)).toMatch(/^warning: An outline needs at least 3 points; 2 placed/);
    expect(draw.removeLastPenPoint()).toBe(true);
    expect(draw.pen).toEqual([[0, 0]]);
    expect(draw.cancel()).toBe(true);
    expect(draw.pen).toEqual([]);
    expect(draw.draft).not.toBeNull();
    expect(draw.cancel()).toBe(true);
    expect(draw.draft).toBeNull();
    expect(draw.cancel()).toBe(false);
    expect(store.scene).toBe(initial);
  });
});

describe("keyframe commands", () => {
  it("a blank keyframe at the timeline's time is added when its outline is drawn (one step)", () => {
    const { store, draw, morph, seek } = lab();
    seek(0.25);
    draw.newKeyframe();
    expect(draw.draft).toEqual({ kind: "keyframe", time: 0.25 });
    pen(draw, diamond);
    expect(store.scene.keyframes.map((k) => k.time)).toEqual([0, 0.25, 1]);
    expect(store.scene.keyframes[1]!.shape.points).toEqual(diamond);
    // 4 points against 3: automatic correspondence.
    expect(store.scene.morph.correspondence.mode).toBe("auto");
    expect(morph.activeKey).toBe(1);
    store.undo();
    expect(store.scene.keyframes).toHaveLength(2);
  });

  it("freehand: the stroke simplified to the budget becomes the edited keyframe's outline", () => {
    const { store, draw } = lab();
    draw.setTool("freehand");
    expect(draw.setBudget(5)).toBe(true);
    expect(draw.setBudget(1000)).toBe(false);
    expect(draw.budget).toBe(200);
    draw.setBudget(5);
    draw.beginStroke([0, 0]);
    for (let i = 1; i < 100; i++) {
      const a = (2 * Math.PI * i) / 100;
      draw.extendStroke([
        Math.round(20 * Math.sin(a) * 1000) / 1000,
        Math.round(20 * (1 - Math.cos(a)) * 1000) / 1000,
      ]);
    }
    draw.endStroke(0);
    expect(store.scene.keyframes[0]!.shape.points).toHaveLength(5);
    expect(draw.stroke).toBeNull();
  });

  it("duplicate, move, retime by a drag (one undo step), delete down to two", () => {
    const { store, draw, morph, seek, log } = lab();
    seek(0.5);
    draw.duplicateKeyframe();
    expect(store.scene.keyframes.map((k) => k.time)).toEqual([0, 0.5, 1]);
    expect(store.scene.keyframes[1]!.shape.points).toEqual(store.scene.keyframes[0]!.shape.points);
    expect(morph.activeKey).toBe(1);
    draw.moveKeyframe(1);
    expect(morph.activeKey).toBe(2);
    expect(store.scene.keyframes[2]!.shape.points).toEqual([
      [0, 0],
      [1, 0],
      [0, 1],
    ]);
    const beforeDrag = store.scene;
    // A drag that leaves the time where it was is no undo step.
    draw.retimeKeyframe(1, 0.5);
    draw.retimeKeyframe(1, 0.50001);
    draw.endRetime();
    expect(store.scene).toBe(beforeDrag);
    for (const t of [0.45, 0.3, 0.2512]) draw.retimeKeyframe(1, t);
    draw.endRetime();
    expect(store.scene.keyframes[1]!.time).toBe(0.251);
    store.undo();
    expect(store.scene).toBe(beforeDrag);
    store.redo();
    // The last keyframe may go later (the morph gets longer); a middle one stays between its neighbours.
    expect(draw.setKeyframeTime(5)).toBe(true);
    draw.endRetime();
    expect(store.scene.keyframes[2]!.time).toBe(5);
    morph.setActiveKey(1);
    expect(draw.setKeyframeTime(5)).toBe(false);
    expect(log.at(-1)).toMatch(/^warning: Keyframe 2 cannot be at 5 s/);
    expect(draw.setKeyframeTime(0.75)).toBe(true);
    draw.endRetime();
    expect(store.scene.keyframes[1]!.time).toBe(0.75);
    draw.deleteKeyframe();
    expect(store.scene.keyframes).toHaveLength(2);
    draw.deleteKeyframe();
    expect(store.scene.keyframes).toHaveLength(2);
    expect(log.at(-1)).toMatch(/^warning: A morph needs at least two keyframes/);
  });

  it("placing hints ends a drawing: the tool goes back to Edit", () => {
    const { draw, morph } = lab();
    draw.newKeyframe();
    draw.placePenPoint([1, 1]);
    morph.setHintMode(true);
    expect(draw.tool).toBe("edit");
    expect(draw.draft).toBeNull();
    expect(draw.pen).toEqual([]);
    draw.setTool("pen");
    expect(morph.hintMode).toBe(false);
  });

  it("feature points: each click one undo step; feature-spline halfway marked is accepted", () => {
    const { store, draw, morph } = lab();
    store.propose({ ...store.scene, morph: { ...store.scene.morph, method: "feature-spline" } });
    draw.setTool("features");
    for (const i of [0, 1, 2]) draw.toggleFeature(i);
    expect(store.scene.keyframes[0]!.shape.features).toEqual([0, 1, 2]);
    morph.setActiveKey(1);
    draw.toggleFeature(2);
    expect(store.scene.keyframes[1]!.shape.features).toEqual([2]);
    store.undo();
    expect(store.scene.keyframes[1]!.shape.features).toBeUndefined();
    store.undo();
    expect(store.scene.keyframes[0]!.shape.features).toEqual([0, 1]);
  });
});
