import { deformerAmountAt, type FfdScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import type { ProposeOptions } from "../state/sceneStore.js";
import { formatFixed } from "../ui/format.js";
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
        host.error(t("ffd:edits.addKeyLoading"));
        return;
      }
      const time = host.time();
      void import("./ffdEdits.js").then(({ withKeyAdded }) =>
        edit(t("ffd:edits.addKey", { time: formatFixed(time, 2) }), (scene) =>
          withKeyAdded(scene, positions, time),
        ),
      );
    },
    deleteKey(index) {
      edit(t("ffd:edits.deleteKey", { key: index + 1 }), (scene) => withKeyDeleted(scene, index));
    },
    duplicateKey(index) {
      edit(t("ffd:edits.duplicateKey", { key: index + 1 }), (scene) =>
        withKeyDuplicated(scene, index, host.time()),
      );
    },
    setKeyEase(index, ease) {
      edit(t("ffd:edits.keyEase", { key: index + 1 }), (scene) => withKeyEase(scene, index, ease));
    },
    setKeyTime(index, time) {
      return edit(
        t("ffd:edits.retimeKey", { key: index + 1 }),
        (scene) => withKeyRetimed(scene, index, time),
        {
          mergeKey: `ffd-key-time-${index}`,
        },
      );
    },
    endKeyTime() {
      host.closeGroup();
    },
    setTiming(timing) {
      edit(t("ffd:edits.timing"), (scene) => withTiming(scene, timing));
    },
    retimeMark(mark, time) {
      if (mark.deformer === null) {
        edit(
          t("ffd:edits.retimeKey", { key: mark.key + 1 }),
          (scene) => withKeyRetimed(scene, mark.key, time),
          {
            mergeKey: `ffd-key-mark-${mark.key}`,
          },
        );
      } else {
        const d = mark.deformer;
        edit(
          t("ffd:edits.retimeDeformerKey", { key: mark.key + 1, deformer: d + 1 }),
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
      edit(t("ffd:edits.addDeformer", { type: t(`ffd:deformers.typeNames.${type}`) }), (scene) =>
        withDeformerAdded(scene, type),
      );
    },
    removeDeformer(index) {
      edit(t("ffd:edits.removeDeformer", { deformer: index + 1 }), (scene) =>
        withDeformerRemoved(scene, index),
      );
    },
    moveDeformer(index, step) {
      edit(t("ffd:edits.reorderDeformer", { deformer: index + 1 }), (scene) =>
        withDeformerMoved(scene, index, step),
      );
    },
    setDeformerType(index, type) {
      edit(t("ffd:edits.deformerType", { deformer: index + 1 }), (scene) =>
        withDeformerType(scene, index, type),
      );
    },
    setDeformerAxis(index, axis) {
      edit(t("ffd:edits.deformerAxis", { deformer: index + 1 }), (scene) =>
        withDeformerAxis(scene, index, axis),
      );
    },
    setDeformerEnd(index, end, amount) {
      const what = t(end === "from" ? "ffd:edits.deformerFrom" : "ffd:edits.deformerTo", {
        deformer: index + 1,
      });
      return edit(what, (scene) => withDeformerEnd(scene, index, end, amount), {
        mergeKey: `ffd-deformer-${end}-${index}`,
      });
    },
    addDeformerKey(index) {
      const time = host.time();
      const scene = host.scene();
      const deformer = scene.animation.deformers[index];
      if (!deformer) return;
      const amount = deformerAmountAt(deformer, scene.animation.duration, time);
      edit(t("ffd:edits.keyDeformer", { deformer: index + 1, time: formatFixed(time, 2) }), (s) =>
        withDeformerKeyAdded(s, index, time, Math.round(amount * 1e9) / 1e9),
      );
    },
    setDeformerKey(index, key, change) {
      const field = change.time !== undefined ? "time" : change.amount !== undefined ? "amount" : "ease";
      const what = {
        time: "ffd:edits.deformerKeyTime",
        amount: "ffd:edits.deformerKeyAmount",
        ease: "ffd:edits.deformerKeyEase",
      } as const;
      return edit(
        t(what[field], { deformer: index + 1, key: key + 1 }),
        (scene) => withDeformerKey(scene, index, key, change),
        { mergeKey: `ffd-deformer-key-${index}-${key}-${field}` },
      );
    },
    deleteDeformerKey(index, key) {
      edit(t("ffd:edits.deleteDeformerKey", { key: key + 1, deformer: index + 1 }), (scene) =>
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
