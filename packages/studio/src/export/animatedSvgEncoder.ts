import { animatedSceneSvg, type Scene } from "@animlab/core";
import type { AnimationSettings } from "@animlab/core/animation";
import { t } from "../i18n/index.js";
import { translatedSvg } from "../render/coreTexts.js";
import type { EncoderFactory } from "./animationEncoder.js";

/**
 * "Animated SVG (SMIL)" in Export animation…: the file is core's animatedSceneSvg of the scene at
 * the dialog's settings (one self-contained SVG that plays in a browser with no script), written
 * when the export finishes; the frames the pipeline draws meanwhile are not needed and dropped.
 * Morph and motion scenes only: another kind is refused with the reason.
 */
export function animatedSvgEncoderFactory(scene: Scene, settings: AnimationSettings): EncoderFactory {
  return async () => {
    if (scene.kind !== "morph" && scene.kind !== "motion")
      throw new Error(t("export:errors.animatedSvgKind", { kind: scene.kind }));
    const { svg } = animatedSceneSvg(scene, settings);
    return {
      addFrame: async () => {},
      finish: async () => new Blob([translatedSvg(svg)], { type: "image/svg+xml" }),
      cancel: async () => {},
    };
  };
}
