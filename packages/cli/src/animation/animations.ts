import type { Scene } from "@animlab/core";
import { defaultSceneAnimation, type SceneAnimation, sceneAnimations } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";

/**
 * The animation `--animate` names, or the scene kind's default (core's registry of scene
 * animations, shared with the studio); exit 2 with what the scene offers when there is none.
 */
export function selectAnimation(scene: Scene, animate: string | undefined, output: string): SceneAnimation {
  const animations = sceneAnimations(scene);
  const offers = animations.map((a) => `--animate ${a.id} (${a.description})`);
  if (animate === undefined) {
    const animation = defaultSceneAnimation(scene);
    if (animation) return animation;
    const how =
      offers.length === 0
        ? "has no animation yet; write .svg or .png"
        : `is a still picture; animate it with ${offers.join(" or ")}, or write .svg or .png`;
    throw new CliError(`-o ${output}: a ${scene.kind} scene ${how}`, EXIT_BAD_INPUT);
  }
  const selected = animations.find((a) => a.id === animate);
  if (!selected) {
    const offer = offers.length === 0 ? "has no animation yet" : `offers ${offers.join(", ")}`;
    throw new CliError(
      `--animate: unknown animation ${JSON.stringify(animate)}; a ${scene.kind} scene ${offer}`,
      EXIT_BAD_INPUT,
    );
  }
  return selected;
}
