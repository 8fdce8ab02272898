import type { MorphScene } from "@animlab/core";

/**
 * The Morph lab's pen and brush edits (morphStylePanel.ts): a pure function from a scene to a
 * candidate scene for core to validate, like the shape edits of morphEdits.ts.
 */

type Keyframe = MorphScene["keyframes"][number];

/** The pen and brush fields of a keyframe in the scene file. */
export type KeyStylePatch = {
  stroke?: string | undefined;
  strokeWidth?: number | undefined;
  fill?: string | undefined;
};

/**
 * Keyframe `key` with its pen and brush fields changed: a field given as `undefined` is removed
 * from the file (the keyframe falls back to the default: its role colour, 2.5 px, no fill);
 * the other keyframes are left as they are.
 */
export function withKeyStyle(scene: MorphScene, key: number, patch: KeyStylePatch): MorphScene {
  return {
    ...scene,
    keyframes: scene.keyframes.map((k, i) => {
      if (i !== key) return k;
      const next: Record<string, unknown> = { ...k };
      for (const [field, value] of Object.entries(patch)) {
        if (value === undefined) delete next[field];
        else next[field] = value;
      }
      return next as Keyframe;
    }),
  };
}
