import { deformerAmountAt, type FfdScene } from "@animlab/core";
import type { ProposeOptions } from "../state/sceneStore.js";
import type { DeformerActions } from "./deformersPanel.js";
import {
  withDeformerAdded,
  withDeformerAxis,
  withDeformerEnd,
  withDeformerKey,
  withDeformerKeyAdded,
  withDeformerKeyDeleted,
  withDeformerMoved,
  withDeformerRemoved,
  withDeformerType,
  withKeyDeleted,
  withKeyDuplicated,
  withKeyEase,
  withKeyRetimed,
  withTiming,
} from "./ffdSceneEdits.js";
import type { KeyframeActions } from "./keyframesPanel.js";
import type { KeyMarkActions } from "./keyMarks.js";

/** What the authoring panels need from the FFD lab. */
export interface AuthoringHost {
  /** One scene edit (editScene: validated by core, one undo step, or merged by `mergeKey`). */
  edit(what: string, make: (scene: FfdScene) => FfdScene, options?: ProposeOptions): boolean;
  scene(): FfdScene;
  /** The playhead (seconds). */
  time(): number;
  seek(time: number): void;
  /** Closes the open undo group (the end of a typed entry or a drag). */
  closeGroup(): void;
  /** The undeformed mesh positions the lattice is fitted to (null until the 3D view is loaded). */
  restPositions(): ArrayLike<number> | null;
  error(message: string): void;
}

/**
 * The Keyframes panel's, the Deformers panel's and the timeline marks' actions: each is one
 * scene edit of ffdSceneEdits / ffdEdits through the lab's `edit` (validated, undoable,
 * autosaved). Typed numbers and mark drags merge into one undo step per entry or gesture.
 */
export function authoringActions(host: AuthoringHost): KeyframeActions & DeformerActions & KeyMarkActions {
  const { edit } = host;
  return {
    addKey() {
      const positions = host.restPositions();
      if (!positions) {
        host.error("Add key: the 3D view is still loading");
        return;
      }
      const time = host.time();
      void import("./ffdEdits.js").then(({ withKeyAdded }) =>
        edit(`Add key at ${time.toFixed(2)} s`, (scene) => withKeyAdded(scene, positions, time)),
      );
    },
    deleteKey(index) {
      edit(`Delete key ${index + 1}`, (scene) => withKeyDeleted(scene, index));
    },
    duplicateKey(index) {
      edit(`Duplicate key ${index + 1}`, (scene) => withKeyDuplicated(scene, index, host.time()));
    },
    setKeyEase(index, ease) {
      edit(`Ease of key ${index + 1}`, (scene) => withKeyEase(scene, index, ease));
    },
    setKeyTime(index, time) {
      return edit(`Retime key ${index + 1}`, (scene) => withKeyRetimed(scene, index, time), {
        mergeKey: `ffd-key-time-${index}`,
      });
    },
    endKeyTime() {
      host.closeGroup();
    },
    setTiming(timing) {
      edit("Timing between keys", (scene) => withTiming(scene, timing));
    },
    retimeMark(mark, time) {
      if (mark.deformer === null) {
        edit(`Retime key ${mark.key + 1}`, (scene) => withKeyRetimed(scene, mark.key, time), {
          mergeKey: `ffd-key-mark-${mark.key}`,
        });
      } else {
        const d = mark.deformer;
        edit(
          `Retime key ${mark.key + 1} of deformer ${d + 1}`,
          (scene) => withDeformerKey(scene, d, mark.key, { time }),
          { mergeKey: `ffd-deformer-key-mark-${d}-${mark.key}` },
        );
      }
    },
    endRetime() {
      host.closeGroup();
    },
    seek(time) {
      host.seek(time);
    },
    addDeformer(type) {
      edit(`Add ${type}`, (scene) => withDeformerAdded(scene, type));
    },
    removeDeformer(index) {
      edit(`Remove deformer ${index + 1}`, (scene) => withDeformerRemoved(scene, index));
    },
    moveDeformer(index, step) {
      edit(`Reorder deformer ${index + 1}`, (scene) => withDeformerMoved(scene, index, step));
    },
    setDeformerType(index, type) {
      edit(`Deformer ${index + 1} type`, (scene) => withDeformerType(scene, index, type));
    },
    setDeformerAxis(index, axis) {
      edit(`Deformer ${index + 1} axis`, (scene) => withDeformerAxis(scene, index, axis));
    },
    setDeformerEnd(index, end, amount) {
      return edit(`Deformer ${index + 1} ${end}`, (scene) => withDeformerEnd(scene, index, end, amount), {
        mergeKey: `ffd-deformer-${end}-${index}`,
      });
    },
    addDeformerKey(index) {
      const time = host.time();
      const scene = host.scene();
      const deformer = scene.animation.deformers[index];
      if (!deformer) return;
      const amount = deformerAmountAt(deformer, scene.animation.duration, time);
      edit(`Key deformer ${index + 1} at ${time.toFixed(2)} s`, (s) =>
        withDeformerKeyAdded(s, index, time, Math.round(amount * 1e9) / 1e9),
      );
    },
    setDeformerKey(index, key, change) {
      const field = Object.keys(change)[0] ?? "key";
      return edit(
        `Deformer ${index + 1} key ${key + 1} ${field}`,
        (scene) => withDeformerKey(scene, index, key, change),
        { mergeKey: `ffd-deformer-key-${index}-${key}-${field}` },
      );
    },
    deleteDeformerKey(index, key) {
      edit(`Delete key ${key + 1} of deformer ${index + 1}`, (scene) =>
        withDeformerKeyDeleted(scene, index, key),
      );
    },
    endDeformerEdit() {
      host.closeGroup();
    },
  };
}

/** The timeline's marks of `scene`: its lattice keys, then every deformer's amount keys. */
export function keyMarksOf(scene: FfdScene) {
  const { keyframes, deformers } = scene.animation;
  return [
    ...keyframes.map((k, key) => ({ deformer: null, key, time: k.time })),
    ...deformers.flatMap((d, deformer) => (d.keys ?? []).map((k, key) => ({ deformer, key, time: k.time }))),
  ];
}
