import { AnimlabInputError } from "../errors.js";
import type { Scene } from "../scene/schema.js";
import type { FrameSource } from "./frameSource.js";
import { morphAnimation, morphAnimationSettings } from "./morphAnimation.js";
import { motionAnimation, motionAnimationSettings } from "./motionAnimation.js";
import { pathTensionAnimation } from "./pathTensionAnimation.js";
import type { AnimationSettings } from "./settings.js";

/**
 * An animation of a scene, as both front ends offer it: `animlab render --animate <id>` and the
 * studio's "Export animation…" dialog (which lists `label`).
 */
export interface SceneAnimation {
  /** The CLI's --animate value, e.g. "tension". */
  readonly id: string;
  /** The studio's menu entry, e.g. "τ sweep (0 → 1)". */
  readonly label: string;
  /** Half a sentence for messages: "the Cardinal τ swept from 0 to 1". */
  readonly description: string;
  /** The frames of the animation of `scene` (throws AnimlabInputError on bad settings). */
  create(scene: Scene, settings: AnimationSettings): FrameSource;
  /** The scene's own timing (a motion's duration and fps), used where the user names none. */
  defaults?(scene: Scene): Pick<AnimationSettings, "fps" | "duration" | "loop">;
}

interface KindAnimations {
  readonly animations: readonly SceneAnimation[];
  /** The id of the animation a kind is rendered with when none is named (animated kinds). */
  readonly byDefault?: string;
}

/**
 * A path scene's animation "tension": the Cardinal τ swept from 0 to 1 over the animation, one
 * curve per frame (pathTensionAnimation).
 */
export const TENSION_SWEEP: SceneAnimation = {
  id: "tension",
  label: "τ sweep (0 → 1)",
  description: "the Cardinal τ swept from 0 to 1",
  create(scene, settings) {
    if (scene.kind !== "path") throw new AnimlabInputError("scene.kind", scene.kind, '"path"');
    return pathTensionAnimation(scene, settings);
  },
};

export const MOTION_PLAY: SceneAnimation = {
  id: "motion",
  label: "The motion (the object along the path)",
  description: "the object moving along the path at the scene's speed profile",
  create(scene, settings) {
    if (scene.kind !== "motion") throw new AnimlabInputError("scene.kind", scene.kind, '"motion"');
    return motionAnimation(scene, settings);
  },
  defaults(scene) {
    if (scene.kind !== "motion") throw new AnimlabInputError("scene.kind", scene.kind, '"motion"');
    const { fps, duration, loop } = motionAnimationSettings(scene);
    return { fps, duration, loop };
  },
};

export const MORPH_PLAY: SceneAnimation = {
  id: "morph",
  label: "The morph (keyframe to keyframe)",
  description: "the in-betweens from the first keyframe to the last",
  create(scene, settings) {
    if (scene.kind !== "morph") throw new AnimlabInputError("scene.kind", scene.kind, '"morph"');
    return morphAnimation(scene, settings);
  },
  defaults(scene) {
    if (scene.kind !== "morph") throw new AnimlabInputError("scene.kind", scene.kind, '"morph"');
    const { fps, duration, loop } = morphAnimationSettings(scene);
    return { fps, duration, loop };
  },
};

/**
 * The animations of each scene kind: the one registry every output reads. A lab adds its kind
 * here (with `byDefault` when its scenes are animated, so `animlab render scene.json -o x.gif`
 * needs no --animate). A kind not listed has no animation.
 */
const ANIMATIONS: Partial<Record<Scene["kind"], KindAnimations>> = {
  path: { animations: [TENSION_SWEEP] },
  motion: { animations: [MOTION_PLAY], byDefault: "motion" },
  morph: { animations: [MORPH_PLAY], byDefault: "morph" },
};

/** The animations `scene` offers (possibly none). */
export function sceneAnimations(scene: Scene): readonly SceneAnimation[] {
  return ANIMATIONS[scene.kind]?.animations ?? [];
}

/** The animation `scene` is rendered with when none is named, if its kind is animated. */
export function defaultSceneAnimation(scene: Scene): SceneAnimation | undefined {
  const entry = ANIMATIONS[scene.kind];
  return entry?.byDefault === undefined ? undefined : entry.animations.find((a) => a.id === entry.byDefault);
}

/** The animation of `scene` called `id`; AnimlabInputError("animation", id, …) when there is none. */
export function findSceneAnimation(scene: Scene, id: string): SceneAnimation {
  const animations = sceneAnimations(scene);
  const found = animations.find((animation) => animation.id === id);
  if (found) return found;
  const allowed =
    animations.length === 0
      ? `an animation of a ${scene.kind} scene, which has none yet`
      : `one of ${animations.map((a) => JSON.stringify(a.id)).join(", ")} for a ${scene.kind} scene`;
  throw new AnimlabInputError("animation", id, allowed);
}
