import { extname } from "node:path";
import { AnimlabInputError, drawingToSvg, type FfdScene, sceneDrawing } from "@animlab/core";
import { validateAnimationSettings } from "@animlab/core/animation";
import type { Command } from "commander";
import {
  type AnimationOptionText,
  animationOptionError,
  parseAnimationOptions,
} from "../animation/animationOptions.js";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { ffdLineModel, ffdLinePicture } from "../figures/ffdLineDrawing.js";
import { t } from "../i18n/index.js";
import { loadFfdMeshAsync } from "../meshes.js";
import { outputFormat, writeFileAtomic } from "../output.js";
import { svgToPng } from "../rasterize.js";
import { readSceneFile } from "../sceneFile.js";

export interface RenderOptions {
  output: string;
  force: boolean;
  scale: number;
}

/** `animlab render <scene> -o out.svg|out.png`: the scene's picture, as the studio shows it. */
export function renderCommand(sceneFile: string, options: RenderOptions): string {
  const format = outputFormat(options.output);
  const scene = readSceneFile(sceneFile);
  const svg = drawingToSvg(sceneDrawing(scene), scene.title);
  writeFileAtomic(options.output, format === "svg" ? svg : svgToPng(svg, options.scale), options.force);
  return options.output;
}

/**
 * `animlab render` of an FFD scene to an .svg: the line drawing (renderFfdSvgCommand), with its
 * closing line; false (nothing done) for any other scene or output.
 */
export async function renderFfdSvgIfAsked(
  sceneFile: string,
  options: AnimationOptionText & { output: string; force: boolean; quiet: boolean },
  command: Command,
  writeError: (text: string) => void,
): Promise<boolean> {
  if (extname(options.output).toLowerCase() !== ".svg") return false;
  const scene = readSceneFile(sceneFile);
  if (scene.kind !== "ffd") return false;
  const done = await renderFfdSvgCommand(
    sceneFile,
    scene,
    options,
    (option) => command.getOptionValueSource(option) === "cli",
  );
  if (!options.quiet) {
    const { output: file, time, width, height } = done;
    writeError(`${t("messages:render.wroteLineDrawing", { file, time, width, height })}\n`);
  }
  return true;
}

/** What `animlab render ffd.json -o x.svg` wrote. */
export interface RenderedFfdSvg {
  output: string;
  width: number;
  height: number;
  /** Seconds into the animation of the frame drawn. */
  time: number;
}

/**
 * `animlab render <ffd scene> -o out.svg [--frames N] [--size WxH]`: the FFD scene as a line
 * drawing, the same as `animlab figures` draws Lab 3 (figures/ffdLineDrawing.ts: the mesh's wire
 * edges, the lattice lines and control points, orthographic from the scene's camera), at time 0 or
 * at frame N of the animation (at the scene's fps, or --fps / --duration), at the scene's display
 * size or --size. The 3D picture of the mesh, lit, is `-o x.png` (three.js in headless Chromium).
 */
export async function renderFfdSvgCommand(
  sceneFile: string,
  scene: FfdScene,
  options: AnimationOptionText & { output: string; force: boolean },
  given: (option: "scale" | "animate" | "loop" | "fps" | "duration") => boolean,
): Promise<RenderedFfdSvg> {
  if (given("animate")) throw new CliError(t("messages:render.ffdAnimate"), EXIT_BAD_INPUT);
  if (given("scale")) throw new CliError(t("messages:render.scaleNoPixels"), EXIT_BAD_INPUT);
  const single = options.frames !== undefined && /^\s*\d+\s*$/.test(options.frames);
  if (options.frames !== undefined && !single)
    throw new CliError(t("messages:render.svgOneFrame", { frames: options.frames }), EXIT_BAD_INPUT);
  const timingOption = (["fps", "duration", "loop"] as const).find((name) => given(name));
  if (timingOption && (!single || timingOption === "loop"))
    throw new CliError(t("messages:render.svgTiming", { option: timingOption }), EXIT_BAD_INPUT);
  const settings = parseAnimationOptions(options, scene.display, {
    fps: scene.animation.fps,
    duration: scene.animation.duration,
  });
  let resolved: ReturnType<typeof validateAnimationSettings>;
  try {
    resolved = validateAnimationSettings(settings);
  } catch (error) {
    if (error instanceof AnimlabInputError) throw animationOptionError(error, options);
    throw error;
  }
  const { width, height, timing } = resolved;
  const time = timing.frameTime(0);
  const model = ffdLineModel(scene, await loadFfdMeshAsync(scene.mesh, sceneFile));
  const drawing = ffdLinePicture(model, model.stateAt(time), { width, height });
  writeFileAtomic(options.output, drawingToSvg(drawing, scene.title), options.force);
  return { output: options.output, width, height, time };
}
