import { existsSync } from "node:fs";
import { extname } from "node:path";
import { AnimlabInputError, type FfdScene, latticeEdges } from "@animlab/core";
import { gifTimingWarning, validateAnimationSettings } from "@animlab/core/animation";
import { controlPointRadius, ffdCameraPlacement } from "@animlab/three";
import type { Command } from "commander";
import {
  type AnimationOptionText,
  animationOptionError,
  parseAnimationOptions,
} from "../animation/animationOptions.js";
import { type AnimationOutputKind, animationOutputKind } from "../animation/outputKind.js";
import { checkFramesDirectory } from "../animation/pngSequenceWriter.js";
import { type ProgressMode, progressMode, progressReporter } from "../animation/progress.js";
import { createWriter, renderFrames } from "../animation/renderAnimation.js";
import { checkVideoSize } from "../animation/videoWriter.js";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { DeformedMesh } from "../ffd/deformedFrames.js";
import { t } from "../i18n/index.js";
import { loadFfdMeshAsync } from "../meshes.js";
import { writeFileAtomic } from "../output.js";
import { readSceneFile } from "../sceneFile.js";
import { findChromium } from "./chromium.js";
import { FfdBrowserRenderer } from "./ffdBrowser.js";

export interface RenderFfdOptions extends AnimationOptionText {
  output: string;
  force: boolean;
  progress: ProgressMode;
  animate?: string;
  /** Whether an option was given on the command line (not a default). */
  given: (option: "scale" | "fps" | "duration" | "frames" | "loop" | "animate") => boolean;
}

export interface RenderedFfd {
  output: string;
  /** Null for a still picture. */
  kind: AnimationOutputKind | null;
  frameCount: number;
  width: number;
  height: number;
  fps: number;
}

/**
 * `animlab render <ffd scene> -o out.png|out.gif|out.mp4|out.webm|frames/`: the deformed mesh
 * and its lattice drawn by three.js in headless Chromium (FfdBrowserRenderer), every frame's
 * vertices computed by core in Node; a .png is the scene at time 0 (or at frame N with
 * --frames N), an animation every frame of
 * the lattice animation at the scene's fps and duration (or --fps, --duration, --frames, --size,
 * --loop), through the same writers as the 2D scenes. Inputs are checked first (exit 2); no
 * Chromium or a renderer failure is exit 1 and leaves no partial output.
 */
export async function renderFfdCommand(
  sceneFile: string,
  scene: FfdScene,
  options: RenderFfdOptions,
  writeError: (text: string) => void,
): Promise<RenderedFfd> {
  const { output, force } = options;
  const kind = animationOutputKind(output);
  if (kind === null && extname(output).toLowerCase() !== ".png") {
    throw new CliError(t("messages:render.ffdOutputs", { file: output }), EXIT_BAD_INPUT);
  }
  if (options.given("animate")) throw new CliError(t("messages:render.ffdAnimate"), EXIT_BAD_INPUT);
  if (options.given("scale")) throw new CliError(t("messages:render.ffdScale"), EXIT_BAD_INPUT);
  if (kind === null) {
    // A picture is frame 0, or the one frame `--frames N` names (at the scene's or --fps rate).
    const single = options.frames !== undefined && /^\s*\d+\s*$/.test(options.frames);
    if (options.frames !== undefined && !single)
      throw new CliError(t("messages:render.pngOneFrame", { frames: options.frames }), EXIT_BAD_INPUT);
    const given = (["fps", "duration", "loop"] as const).find((name) => options.given(name));
    if (given && (!single || given === "loop"))
      throw new CliError(t("messages:render.pngTiming", { option: given }), EXIT_BAD_INPUT);
  }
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
  if (kind === "frames") checkFramesDirectory(output, force);
  else if (existsSync(output) && !force)
    throw new CliError(t("messages:file.exists", { file: output }), EXIT_BAD_INPUT);
  if (kind === "mp4" || kind === "webm") checkVideoSize(kind, width, height);
  if (kind === "gif") {
    // Core's warning condition; its sentence in the CLI's language.
    if (gifTimingWarning(timing.fps) !== null && options.progress !== "quiet")
      writeError(
        `${t("messages:warning", { message: t("messages:render.gifTiming", { fps: timing.fps }) })}\n`,
      );
  }
  const mesh = await loadFfdMeshAsync(scene.mesh, sceneFile);
  const deformed = new DeformedMesh(scene, mesh);
  // Every input is good (exit 2 otherwise); now the renderer (exit 1 without Chromium).
  findChromium();
  const { lattice, ffd } = deformed.animation;
  // The picture's lattice and camera, computed here as the studio computes them (@animlab/three, core).
  const renderer = await FfdBrowserRenderer.open({
    width,
    height,
    background: scene.display.background,
    meshColor: scene.display.meshColor,
    latticeColor: scene.display.latticeColor,
    showLattice: scene.display.showLattice,
    indices: mesh.indices,
    vertexCount: deformed.vertexCount,
    controlPointCount: ffd.controlPointCount,
    edges: latticeEdges(lattice.l, lattice.m, lattice.n),
    pointRadius: controlPointRadius(lattice),
    camera: ffdCameraPlacement(lattice, scene.display.camera),
  });
  const foldOver = scene.display.showFoldOver;
  try {
    if (kind === null) {
      const picture = await renderer.draw(deformed.at(timing.frameTime(0), foldOver), true);
      writeFileAtomic(output, picture.asPng(), force);
      return { output, kind, frameCount: 1, width, height, fps: timing.fps };
    }
    const source = { width, height, fps: timing.fps, frameCount: timing.frameCount, loop: timing.loop };
    const writer = createWriter(kind, output, force, source, timing);
    await renderFrames(
      timing.frameCount,
      (index) => renderer.draw(deformed.at(timing.frameTime(index), foldOver), kind === "frames"),
      writer,
      progressReporter(options.progress, writeError, t("messages:render.rendering", { file: output })),
    );
    return { output, kind, frameCount: timing.frameCount, width, height, fps: timing.fps };
  } finally {
    await renderer.close();
  }
}

/**
 * `animlab render` on an FFD scene: renders it (renderFfdCommand) and prints the closing line;
 * returns false for every other kind of scene, which the 2D renderer draws.
 */
export async function renderIfFfd(
  sceneFile: string,
  options: AnimationOptionText & { output: string; force: boolean; quiet: boolean; animate?: string },
  command: Command,
  writeError: (text: string) => void,
): Promise<boolean> {
  const scene = readSceneFile(sceneFile);
  if (scene.kind !== "ffd") return false;
  const done = await renderFfdCommand(
    sceneFile,
    scene,
    {
      ...options,
      progress: progressMode(options.quiet, process.stderr.isTTY === true),
      given: (option) => command.getOptionValueSource(option) === "cli",
    },
    writeError,
  );
  if (!options.quiet) {
    const { output: file, frameCount: count, width, height, fps } = done;
    writeError(
      `${
        done.kind === null
          ? t("messages:render.wrotePicture", { file, width, height })
          : t("messages:render.wroteAnimation", { file, count, width, height, fps })
      }\n`,
    );
  }
  return true;
}
