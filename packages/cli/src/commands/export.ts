import { existsSync } from "node:fs";
import { extname } from "node:path";
import { AnimlabInputError, type FfdScene } from "@animlab/core";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { type DeformedFrame, DeformedMesh, ffdTiming } from "../ffd/deformedFrames.js";
import { ffdGltfDocument, gltfToGlb, gltfToJson } from "../ffd/gltfExport.js";
import { meshToObj } from "../ffd/objExport.js";
import { optionErrorText } from "../i18n/coreErrors.js";
import { t } from "../i18n/index.js";
import { loadFfdMeshAsync } from "../meshes.js";
import { writeFileAtomic } from "../output.js";
import { readSceneFile } from "../sceneFile.js";
import { type AnimatedExportResult, exportAnimatedScene, isAnimatedExportScene } from "./exportAnimated.js";

export type ExportFormat = "obj" | "glb" | "gltf";

export interface ExportOptions {
  output: string;
  force: boolean;
  /** Seconds: the deformed mesh at this time (default 0). */
  time?: string;
  /** Frame number at the scene's (or --fps) frame rate. */
  frame?: string;
  /** Every frame as a glTF animation (morph targets). */
  animation: boolean;
  fps?: string;
  duration?: string;
  /** Morph/motion glTF: the translation channel's interpolation (exportAnimated.ts). */
  interpolation?: string;
}

export interface ExportResult {
  output: string;
  format: ExportFormat;
  frames: number;
  vertices: number;
  triangles: number;
}

/** Largest export written: 1 GiB (positions and normals of every frame, and the weights). */
export const MAX_EXPORT_BYTES = 2 ** 30;

function exportFormat(output: string): ExportFormat {
  const extension = extname(output).toLowerCase();
  if (extension === ".obj" || extension === ".glb" || extension === ".gltf")
    return extension.slice(1) as ExportFormat;
  throw new CliError(
    t("messages:export.unsupported", {
      file: output,
      extension: extension || t("messages:file.noExtension"),
    }),
    EXIT_BAD_INPUT,
  );
}

/**
 * `animlab export <ffd scene> -o mesh.obj|mesh.glb|mesh.gltf [--time t | --frame N]` writes the
 * deformed mesh at one time (default 0); with `--animation` and .glb/.gltf, every frame of the
 * animation as morph targets driven by a STEP `weights` animation (see ffdGltfDocument). `--time`
 * must lie in [0, the scene's animation.duration] (an error naming the range otherwise). Every
 * option is checked before anything is computed (exit 2); the file is written atomically.
 */
export async function exportCommand(
  sceneFile: string,
  options: ExportOptions,
): Promise<ExportResult | AnimatedExportResult> {
  // Morph and motion scenes export their whole animation (animated SVG, glTF): exportAnimated.ts.
  const read = readSceneFile(sceneFile);
  if (isAnimatedExportScene(read)) return exportAnimatedScene(read, options);
  const { output, force } = options;
  const format = exportFormat(output);
  if (options.time !== undefined && options.frame !== undefined)
    throw new CliError(t("messages:export.timeAndFrame"), EXIT_BAD_INPUT);
  if (options.animation) {
    if (format === "obj")
      throw new CliError(t("messages:export.objNoAnimation", { file: output }), EXIT_BAD_INPUT);
    if (options.time !== undefined || options.frame !== undefined)
      throw new CliError(t("messages:export.animationAllFrames"), EXIT_BAD_INPUT);
  } else if (options.frame === undefined) {
    for (const [name, value] of [
      ["--fps", options.fps],
      ["--duration", options.duration],
    ] as const)
      if (value !== undefined)
        throw new CliError(t("messages:export.animationOrFrame", { option: name }), EXIT_BAD_INPUT);
  }
  const fps = optionalNumber("--fps", options.fps);
  const duration = optionalNumber("--duration", options.duration);
  const scene = read;
  if (scene.kind !== "ffd")
    throw new CliError(t("messages:export.noMesh", { file: sceneFile, kind: scene.kind }), EXIT_BAD_INPUT);
  const times = exportTimes(scene, options, fps, duration);
  if (existsSync(output) && !force)
    throw new CliError(t("messages:file.exists", { file: output }), EXIT_BAD_INPUT);

  const mesh = await loadFfdMeshAsync(scene.mesh, sceneFile);
  const deformed = new DeformedMesh(scene, mesh);
  // float32 positions and normals per frame, and frames x frames weights for the animation.
  const bytes = times.length * deformed.vertexCount * 24 + (times.length > 1 ? times.length ** 2 * 4 : 0);
  if (bytes > MAX_EXPORT_BYTES)
    throw new CliError(
      t("messages:export.tooLarge", {
        frames: times.length,
        vertices: deformed.vertexCount,
        size: Math.ceil(bytes / 2 ** 20),
        limit: MAX_EXPORT_BYTES / 2 ** 20,
      }),
      EXIT_BAD_INPUT,
    );
  const frames: DeformedFrame[] = Array.from(times, (time) => deformed.at(time));
  const name = scene.title;
  if (format === "obj") {
    const frame = frames[0]!;
    writeFileAtomic(output, meshToObj(frame.positions, frame.normals, mesh.indices, name), force);
  } else {
    const document = ffdGltfDocument({
      name,
      indices: mesh.indices,
      frames,
      color: scene.display.meshColor,
    });
    writeFileAtomic(output, format === "glb" ? await gltfToGlb(document) : await gltfToJson(document), force);
  }
  return {
    output,
    format,
    frames: frames.length,
    vertices: deformed.vertexCount,
    triangles: mesh.indices.length / 3,
  };
}

function exportTimes(
  scene: FfdScene,
  options: ExportOptions,
  fps: number | undefined,
  duration: number | undefined,
): Float64Array {
  try {
    const timing = ffdTiming(scene, {
      ...(fps !== undefined ? { fps } : {}),
      ...(duration !== undefined ? { duration } : {}),
    });
    if (options.animation)
      return Float64Array.from({ length: timing.frameCount }, (_, i) => timing.frameTime(i));
    if (options.frame !== undefined) {
      const frame = Number(options.frame);
      if (!Number.isInteger(frame) || frame < 0 || frame >= timing.frameCount)
        throw new CliError(
          t("messages:export.frameRange", {
            last: timing.frameCount - 1,
            count: timing.frameCount,
            fps: timing.fps,
            value: JSON.stringify(options.frame),
          }),
          EXIT_BAD_INPUT,
        );
      return Float64Array.of(timing.frameTime(frame));
    }
    if (options.time === undefined) return Float64Array.of(0);
    // The animation is defined from 0 to its duration (the end inclusive); a time past it is an
    // error naming the range, not a silent clamp to the last pose.
    const end = scene.animation.duration;
    const time = options.time.trim() === "" ? Number.NaN : Number(options.time);
    if (!Number.isFinite(time) || time < 0 || time > end)
      throw new CliError(
        t(Number.isFinite(time) && time > end ? "messages:export.timePastEnd" : "messages:export.timeRange", {
          time: options.time,
          end,
          value: JSON.stringify(options.time),
        }),
        EXIT_BAD_INPUT,
      );
    return Float64Array.of(time);
  } catch (error) {
    if (error instanceof AnimlabInputError)
      throw new CliError(
        optionErrorText(error.field === "fps" ? "--fps" : "--duration", error),
        EXIT_BAD_INPUT,
      );
    throw error;
  }
}

function optionalNumber(option: string, text: string | undefined): number | undefined {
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
