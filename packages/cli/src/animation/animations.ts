import type { Scene } from "@animlab/core";
import { defaultSceneAnimation, type SceneAnimation, sceneAnimations } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { t } from "../i18n/index.js";

/**
 * The animation `--animate` names, or the scene kind's default (core's registry of scene
 * animations, shared with the studio); exit 2 with what the scene offers when there is none.
 */
export function selectAnimation(scene: Scene, animate: string | undefined, output: string): SceneAnimation {
  const animations = sceneAnimations(scene);
  // The animations' descriptions are core's (English) registry text.
  const offers = animations.map((a) => t("messages:render.offer", { id: a.id, description: a.description }));
  if (animate === undefined) {
    const animation = defaultSceneAnimation(scene);
    if (animation) return animation;
    const facts = { file: output, kind: scene.kind };
    throw new CliError(
      offers.length === 0
        ? t("messages:render.noAnimation", facts)
        : t("messages:render.stillScene", { ...facts, offers: offers.join(t("messages:render.or")) }),
      EXIT_BAD_INPUT,
    );
  }
  const selected = animations.find((a) => a.id === animate);
  if (!selected) {
    const facts = { value: JSON.stringify(animate), kind: scene.kind };
    throw new CliError(
      offers.length === 0
        ? t("messages:render.unknownAnimationNone", facts)
        : t("messages:render.unknownAnimation", {
            ...facts,
            offers: offers.join(t("messages:render.listSeparator")),
          }),
      EXIT_BAD_INPUT,
    );
  }
  return selected;
}
