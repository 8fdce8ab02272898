import type { Scene } from "@animlab/core";
import { type AnimationSettings, type FrameSource, pathTensionAnimation } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";

type Animate = (scene: Scene, settings: AnimationSettings) => FrameSource;

interface SceneAnimations {
  /** The animations `--animate NAME` selects, with a description for messages. */
  animations: Record<string, { describe: string; animate: Animate }>;
  /** The animation of a scene kind that is animated by default (no --animate needed). */
  byDefault?: string;
}

/**
 * The animations of each scene kind. A path is a still picture that can be animated on request
 * (`--animate tension`); later labs' animated kinds name their animation in `byDefault`.
 */
const ANIMATIONS: Record<Scene["kind"], SceneAnimations> = {
  path: {
    animations: {
      tension: {
        describe: "the Cardinal τ swept from 0 to 1",
        animate: (scene, settings) => {
          if (scene.kind !== "path") throw new Error("the tension sweep animates path scenes");
          return pathTensionAnimation(scene, settings);
        },
      },
    },
  },
  motion: { animations: {} },
};

/** The animation `--animate` (or the scene kind's default) selects; exit 2 when there is none. */
export function selectAnimation(scene: Scene, animate: string | undefined, output: string): Animate {
  const { animations, byDefault } = ANIMATIONS[scene.kind];
  const offers = Object.entries(animations).map(([name, { describe }]) => `--animate ${name} (${describe})`);
  const name = animate ?? byDefault;
  if (name === undefined) {
    const how =
      offers.length === 0
        ? "has no animation yet; write .svg or .png"
        : `is a still picture; animate it with ${offers.join(" or ")}, or write .svg or .png`;
    throw new CliError(`-o ${output}: a ${scene.kind} scene ${how}`, EXIT_BAD_INPUT);
  }
  const selected = animations[name];
  if (!selected) {
    const offer = offers.length === 0 ? "has no animation yet" : `offers ${offers.join(", ")}`;
    throw new CliError(
      `--animate: unknown animation ${JSON.stringify(name)}; a ${scene.kind} scene ${offer}`,
      EXIT_BAD_INPUT,
    );
  }
  return selected.animate;
}
