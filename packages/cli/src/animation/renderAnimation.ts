import { existsSync } from "node:fs";
import { gifTimingWarning, validateAnimationSettings } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "../exitCodes.js";
import { t } from "../i18n/index.js";
import { rasterizeSvg } from "../rasterize.js";
import { readSceneFile } from "../sceneFile.js";
import { type AnimationOptionText, buildSource, parseAnimationOptions } from "./animationOptions.js";
import { selectAnimation } from "./animations.js";
import type { FrameImage, FrameWriter } from "./frameWriter.js";
import { gifWriter } from "./gifWriter.js";
import type { AnimationOutputKind } from "./outputKind.js";
import { checkFramesDirectory, pngSequenceWriter } from "./pngSequenceWriter.js";
import { type ProgressMode, progressReporter } from "./progress.js";
import { checkVideoSize, videoWriter } from "./videoWriter.js";

export interface RenderAnimationOptions extends AnimationOptionText {
  output: string;
  kind: AnimationOutputKind;
  animate?: string;
  force: boolean;
  progress: ProgressMode;
}

/** What was written, for the closing "wrote …" line. */
export interface RenderedAnimation {
  output: string;
  frameCount: number;
  width: number;
  height: number;
  fps: number;
}

/**
 * `animlab render <scene> -o out.gif|out.mp4|out.webm|out.avi|frames/`: every frame of the scene's
 * animation (core's FrameSource: frame SVG → resvg pixels) into the chosen writer. Every input
 * is checked before the first frame is rendered (exit 2); a failure or an interrupt (Ctrl-C)
 * leaves no partial output (exit 1).
 */
export async function renderAnimationCommand(
  sceneFile: string,
  options: RenderAnimationOptions,
  writeError: (text: string) => void,
): Promise<RenderedAnimation> {
  const { output, kind, force } = options;
  const scene = readSceneFile(sceneFile);
  const animation = selectAnimation(scene, options.animate, output);
  const settings = parseAnimationOptions(options, scene.display, animation.defaults?.(scene));
  const source = buildSource(() => animation.create(scene, settings), options);
  const { timing } = validateAnimationSettings(settings);

  if (kind === "frames") {
    checkFramesDirectory(output, force);
  } else if (existsSync(output) && !force) {
    throw new CliError(t("messages:file.exists", { file: output }), EXIT_BAD_INPUT);
  }
  if (kind === "mp4" || kind === "webm") checkVideoSize(kind, source.width, source.height);
  if (kind === "gif") {
    // Core's warning condition; its sentence in the CLI's language.
    if (gifTimingWarning(source.fps) !== null && options.progress !== "quiet")
      writeError(
        `${t("messages:warning", { message: t("messages:render.gifTiming", { fps: source.fps }) })}\n`,
      );
  }

  const writer = createWriter(kind, output, force, source, timing);
  await renderFrames(
    source.frameCount,
    async (index) => rasterizeSvg(source.frameSvg(index)),
    writer,
    progressReporter(options.progress, writeError, t("messages:render.rendering", { file: output })),
  );
  return {
    output,
    frameCount: source.frameCount,
    width: source.width,
    height: source.height,
    fps: source.fps,
  };
}

/** The writer of an animated output kind (GIF, PNG sequence, MP4, WebM or AVI). */
export function createWriter(
  kind: AnimationOutputKind,
  output: string,
  force: boolean,
  source: { width: number; height: number; fps: number; frameCount: number; loop: boolean },
  timing: { firstFrame: number; totalFrames: number },
): FrameWriter {
  switch (kind) {
    case "gif":
      return gifWriter(output, force, source);
    case "frames":
      return pngSequenceWriter(output, force, timing);
    case "mp4":
    case "webm":
    case "avi":
      return videoWriter(output, kind, force, source);
  }
}

/**
 * Renders and writes every frame, yielding between frames so that Ctrl-C is handled; on any
 * failure or interrupt the writer is aborted (no partial output).
 */
export async function renderFrames(
  frameCount: number,
  renderFrame: (index: number) => Promise<FrameImage>,
  writer: FrameWriter,
  progress: ReturnType<typeof progressReporter>,
): Promise<void> {
  let interrupted: NodeJS.Signals | null = null;
  const onSignal = (signal: NodeJS.Signals) => {
    interrupted = signal;
  };
  process.once("SIGINT", onSignal);
  process.once("SIGTERM", onSignal);
  progress.start(frameCount);
  try {
    for (let index = 0; index < frameCount; index++) {
      await new Promise<void>((resolve) => setImmediate(resolve));
      if (interrupted)
        throw new CliError(t("messages:render.interrupted", { signal: interrupted }), EXIT_RUNTIME);
      const frame = await renderFrame(index);
      await writer.write(frame, index);
      progress.update(index + 1);
    }
    await writer.commit();
  } catch (error) {
    await writer.abort();
    throw error;
  } finally {
    progress.stop();
    process.off("SIGINT", onSignal);
    process.off("SIGTERM", onSignal);
  }
}
