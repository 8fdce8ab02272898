import { estimateSecondsLeft } from "@animlab/core/animation";
import { t } from "../i18n/index.js";
import { drawSvg } from "../io/rasterize.js";
import { translatedSvg } from "../render/coreTexts.js";
import type { AnimationEncoder, EncoderFactory, ExportFrameSource, FrameCanvas } from "./animationEncoder.js";

export interface ExportProgress {
  done: number;
  total: number;
  /** Estimated seconds left; null before the first frame. */
  secondsLeft: number | null;
}

export interface ExportOptions {
  /** Aborting stops the export promptly: the promise rejects with an AbortError, no file. */
  signal: AbortSignal;
  onProgress(progress: ExportProgress): void;
}

/**
 * Exports every frame of `source`: each frame's SVG (core's one picture pipeline) is drawn on
 * one canvas by the browser's SVG renderer, or a lab draws the frame there itself (a
 * CanvasFrameSource: the FFD lab's WebGL view), and handed to the encoder. Between frames the signal
 * is checked, so Cancel takes effect within a frame; the encoder is then cancelled and nothing
 * is returned.
 */
export async function exportAnimation(
  source: ExportFrameSource,
  createEncoder: EncoderFactory,
  { signal, onProgress }: ExportOptions,
): Promise<Blob> {
  try {
    return await exportFrames(source, createEncoder, { signal, onProgress });
  } finally {
    if ("drawFrame" in source) source.dispose?.();
  }
}

async function exportFrames(
  source: ExportFrameSource,
  createEncoder: EncoderFactory,
  { signal, onProgress }: ExportOptions,
): Promise<Blob> {
  const frame = frameCanvas(source.width, source.height);
  const total = source.frameCount;
  const started = performance.now();
  signal.throwIfAborted();
  const encoder = await createEncoder(frame, source);
  try {
    onProgress({ done: 0, total, secondsLeft: null });
    for (let index = 0; index < total; index++) {
      // A task boundary per frame: clicks (Cancel), repaints of the progress bar and other
      // tasks run between frames instead of waiting for the whole export.
      await nextTask();
      signal.throwIfAborted();
      if ("drawFrame" in source) await source.drawFrame(frame.context, index);
      else await drawSvg(frame.context, translatedSvg(source.frameSvg(index)), source.width, source.height);
      signal.throwIfAborted();
      await encoder.addFrame(index);
      const done = index + 1;
      onProgress({
        done,
        total,
        secondsLeft: estimateSecondsLeft(done, total, (performance.now() - started) / 1000),
      });
    }
    signal.throwIfAborted();
    const file = await encoder.finish();
    signal.throwIfAborted();
    return file;
  } catch (error) {
    await cancelQuietly(encoder);
    throw error;
  }
}

/** True for the rejection of an aborted export. */
export function isAbort(error: unknown): boolean {
  return error instanceof DOMException && error.name === "AbortError";
}

/** Resolves in a new task (a message to this window), after pending input and rendering. */
function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}

function frameCanvas(width: number, height: number): FrameCanvas {
  const canvas = document.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  // Read back every frame (GIF): keep the pixels on the CPU.
  const context = canvas.getContext("2d", { willReadFrequently: true });
  if (!context) throw new Error(t("export:errors.noCanvas"));
  return { canvas, context };
}

async function cancelQuietly(encoder: AnimationEncoder): Promise<void> {
  try {
    await encoder.cancel();
  } catch {
    // The export already failed or was cancelled; that is what is reported.
  }
}
