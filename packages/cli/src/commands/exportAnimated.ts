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
    throw new CliError(`${option}: expected a number; got ${JSON.stringify(text)}`, EXIT_BAD_INPUT);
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
      `-o ${output}: unsupported export type "${extension || "(none)"}" for a ${scene.kind} scene; use .svg (animated SVG), .glb or .gltf (glTF animation)`,
      EXIT_BAD_INPUT,
    );
  const format = extension.slice(1) as AnimatedExportResult["format"];
  for (const [name, value] of [
    ["--time", options.time],
    ["--frame", options.frame],
  ] as const)
    if (value !== undefined)
      throw new CliError(
        `${name} picks one pose of an FFD mesh; a ${scene.kind} scene exports its whole animation (use render for one frame)`,
        EXIT_BAD_INPUT,
      );
  const interpolation = (options.interpolation ?? "linear").toLowerCase();
  if (interpolation !== "linear" && interpolation !== "cubic")
    throw new CliError(
      `--interpolation: expected linear or cubic; got ${JSON.stringify(options.interpolation)}`,
      EXIT_BAD_INPUT,
    );
  if (interpolation === "cubic" && (scene.kind !== "motion" || format === "svg"))
    throw new CliError(
      "--interpolation cubic applies to the glTF export of a motion scene (its translation channel)",
      EXIT_BAD_INPUT,
    );
  const fps = numberOption("--fps", options.fps);
  const duration = numberOption("--duration", options.duration);
  const settings: AnimationSettings = {
    ...animatedSvgSettings(scene),
    ...(fps !== undefined ? { fps } : {}),
    ...(duration !== undefined ? { duration } : {}),
  };
  if (existsSync(output) && !force)
    throw new CliError(`${output} exists; pass --force to overwrite it`, EXIT_BAD_INPUT);
  try {
    if (format === "svg") {
      const { svg, frames } = animatedSceneSvg(scene, settings);
      writeFileAtomic(output, svg, force);
      return {
        output,
        format,
        frames,
        summary: `animated SVG, ${frames} frames over ${settings.duration} s, looping`,
      };
    }
    const frames = Math.round(settings.duration * settings.fps) + 1;
    const points = scene.kind === "morph" ? scene.keyframes[0]!.shape.points.length : 0;
    const bytes = scene.kind === "morph" ? frames * frames * 4 + frames * points * 12 * 4 : frames * 80;
    if (bytes > MAX_BYTES)
      throw new CliError(
        `${frames} frames make about ${Math.ceil(bytes / 2 ** 20)} MiB (limit ${MAX_BYTES / 2 ** 20} MiB); lower --fps or --duration`,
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
        ? `translation (${interpolation === "cubic" ? "CUBICSPLINE" : "LINEAR"}) and rotation channels`
        : "one morph target per frame, LINEAR weights";
    return {
      output,
      format,
      frames,
      summary: `glTF animation, ${frames} frames over ${settings.duration} s: ${what}`,
    };
  } catch (error) {
    if (error instanceof AnimlabInputError) {
      const option =
        error.field === "fps" ? "--fps" : error.field === "duration" ? "--duration" : error.field;
      throw new CliError(`${option}: ${error.message}`, EXIT_BAD_INPUT);
    }
    throw error;
  }
}

/** Whether `animlab export` hands this scene to exportAnimatedScene. */
export function isAnimatedExportScene(scene: Scene): scene is MorphScene | MotionScene {
  return scene.kind === "morph" || scene.kind === "motion";
}
