import { existsSync } from "node:fs";
import { extname } from "node:path";
import {
  AnimlabInputError,
  animatedSceneSvg,
  animatedSvgSettings,
  type MorphScene,
  type MotionScene,
  type Scene,
} from "@animlab/core";
import type { AnimationSettings } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { gltfToGlb, gltfToJson } from "../ffd/gltfExport.js";
import { morphGltfDocument } from "../gltf/morphGltf.js";
import { motionGltfDocument, type TranslationInterpolation } from "../gltf/motionGltf.js";
import { optionErrorText } from "../i18n/coreErrors.js";
import { t } from "../i18n/index.js";
import { writeFileAtomic } from "../output.js";

/** The options `animlab export` takes for a morph or motion scene. */
export interface AnimatedExportOptions {
  output: string;
  force: boolean;
  time?: string;
  frame?: string;
  fps?: string;
  duration?: string;
  /** glTF translation channel of a motion: "linear" (default) or "cubic" (CUBICSPLINE with the motion's velocities). */
  interpolation?: string;
}

export interface AnimatedExportResult {
  output: string;
  format: "svg" | "glb" | "gltf";
  frames: number;
  /** The closing line's details, e.g. "animated SVG, 181 frames over 6 s". */
  summary: string;
}

/** Largest file written (as for FFD exports): 1 GiB. */
const MAX_BYTES = 2 ** 30;

function numberOption(option: string, text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  const value = text.trim() === "" ? Number.NaN : Number(text);
  if (!Number.isFinite(value))
    throw new CliError(
      t("messages:options.expected", {
        option,
        expected: t("messages:options.aNumber"),
        value: JSON.stringify(text),
      }),
      EXIT_BAD_INPUT,
    );
  return value;
}

/**
 * `animlab export <morph|motion scene> -o out.svg|out.glb|out.gltf`: the scene's whole animation
 * as a self-contained animated SVG (core's animatedSceneSvg: SMIL, no script; it loops) or as a
 * glTF animation (motion: the object's translation and rotation channels; morph: one morph target
 * per frame with a LINEAR weights channel). `--fps` and `--duration` default to the scene's own;
 * `--interpolation cubic` writes a motion's translation as CUBICSPLINE. --time and --frame pick
 * one FFD pose and do not apply. Options are checked before anything is computed (exit 2).
 */
export async function exportAnimatedScene(
  scene: MorphScene | MotionScene,
  options: AnimatedExportOptions,
): Promise<AnimatedExportResult> {
  const { output, force } = options;
  const extension = extname(output).toLowerCase();
  if (extension !== ".svg" && extension !== ".glb" && extension !== ".gltf")
    throw new CliError(
      t("messages:export.animatedUnsupported", {
        file: output,
        extension: extension || t("messages:file.noExtension"),
        kind: scene.kind,
      }),
      EXIT_BAD_INPUT,
    );
  const format = extension.slice(1) as AnimatedExportResult["format"];
  for (const [name, value] of [
    ["--time", options.time],
    ["--frame", options.frame],
  ] as const)
    if (value !== undefined)
      throw new CliError(t("messages:export.posePicks", { option: name, kind: scene.kind }), EXIT_BAD_INPUT);
  const interpolation = (options.interpolation ?? "linear").toLowerCase();
  if (interpolation !== "linear" && interpolation !== "cubic")
    throw new CliError(
      t("messages:export.interpolation", { value: JSON.stringify(options.interpolation) }),
      EXIT_BAD_INPUT,
    );
  if (interpolation === "cubic" && (scene.kind !== "motion" || format === "svg"))
    throw new CliError(t("messages:export.cubicMotionOnly"), EXIT_BAD_INPUT);
  const fps = numberOption("--fps", options.fps);
  const duration = numberOption("--duration", options.duration);
  const settings: AnimationSettings = {
    ...animatedSvgSettings(scene),
    ...(fps !== undefined ? { fps } : {}),
    ...(duration !== undefined ? { duration } : {}),
  };
  if (existsSync(output) && !force)
    throw new CliError(t("messages:file.exists", { file: output }), EXIT_BAD_INPUT);
  try {
    if (format === "svg") {
      const { svg, frames } = animatedSceneSvg(scene, settings);
      writeFileAtomic(output, svg, force);
      return {
        output,
        format,
        frames,
        summary: t("messages:export.animatedSvg", { frames, duration: settings.duration }),
      };
    }
    const frames = Math.round(settings.duration * settings.fps) + 1;
    const points = scene.kind === "morph" ? scene.keyframes[0]!.shape.points.length : 0;
    const bytes = scene.kind === "morph" ? frames * frames * 4 + frames * points * 12 * 4 : frames * 80;
    if (bytes > MAX_BYTES)
      throw new CliError(
        t("messages:export.animatedTooLarge", {
          frames,
          size: Math.ceil(bytes / 2 ** 20),
          limit: MAX_BYTES / 2 ** 20,
        }),
        EXIT_BAD_INPUT,
      );
    const document =
      scene.kind === "motion"
        ? motionGltfDocument(
            scene,
            settings,
            (interpolation === "cubic" ? "CUBICSPLINE" : "LINEAR") as TranslationInterpolation,
          )
        : morphGltfDocument(scene, settings);
    writeFileAtomic(output, format === "glb" ? await gltfToGlb(document) : await gltfToJson(document), force);
    const what =
      scene.kind === "motion"
        ? t("messages:export.gltfMotion", {
            interpolation: interpolation === "cubic" ? "CUBICSPLINE" : "LINEAR",
          })
        : t("messages:export.gltfMorph");
    return {
      output,
      format,
      frames,
      summary: t("messages:export.gltfAnimation", { frames, duration: settings.duration, what }),
    };
  } catch (error) {
    if (error instanceof AnimlabInputError) {
      const option =
        error.field === "fps" ? "--fps" : error.field === "duration" ? "--duration" : error.field;
      throw new CliError(optionErrorText(option, error), EXIT_BAD_INPUT);
    }
    throw error;
  }
}

/** Whether `animlab export` hands this scene to exportAnimatedScene. */
export function isAnimatedExportScene(scene: Scene): scene is MorphScene | MotionScene {
  return scene.kind === "morph" || scene.kind === "motion";
}
