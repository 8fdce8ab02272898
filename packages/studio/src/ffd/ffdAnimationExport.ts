import { AnimlabInputError, type Scene } from "@animlab/core";
import { validateAnimationSettings } from "@animlab/core/animation";
import type { CanvasFrameSource } from "../export/animationEncoder.js";
import type { StudioAnimation } from "../export/studioAnimations.js";
import { t } from "../i18n/index.js";
import type { FfdView } from "./ffdView.js";

/**
 * "Export animation…" of an FFD scene: its lattice animation (keyframes and deformers), each
 * frame rendered by the lab's WebGL view at the frame's time (FfdView.frameRenderer).
 * `view` is the lab's 3D view once loaded; `shown` is called when an export ends (the view
 * shows the lab's own time again).
 */
export function ffdLatticeAnimation(view: () => FfdView | null, shown: () => void): StudioAnimation {
  return {
    id: "ffd",
    label: t("ffd:lab.animationLabel"),
    description: t("ffd:lab.animationDescription"),
    defaults(scene) {
      if (scene.kind !== "ffd") throw new AnimlabInputError("scene.kind", scene.kind, '"ffd"');
      return { fps: scene.animation.fps, duration: scene.animation.duration, loop: false };
    },
    create(scene: Scene, settings): CanvasFrameSource {
      if (scene.kind !== "ffd") throw new AnimlabInputError("scene.kind", scene.kind, '"ffd"');
      const { width, height, timing } = validateAnimationSettings(settings);
      let frames: ReturnType<FfdView["frameRenderer"]> | null = null;
      return {
        frameCount: timing.frameCount,
        width,
        height,
        fps: timing.fps,
        loop: timing.loop,
        frameTime: (index) => timing.frameTime(index),
        async drawFrame(context, index) {
          const target = view();
          if (!target) throw new Error(t("ffd:lab.viewNotLoaded"));
          frames ??= target.frameRenderer(width, height);
          frames.draw(context, scene, timing.frameTime(index));
        },
        dispose() {
          frames?.dispose();
          frames = null;
          shown();
        },
      };
    },
  };
}
