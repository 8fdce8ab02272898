import type { FrameSource } from "@animlab/core/animation";

/** The canvas every frame is drawn on before it is encoded (one for the whole export). */
export interface FrameCanvas {
  readonly canvas: HTMLCanvasElement;
  readonly context: CanvasRenderingContext2D;
}

/**
 * Turns the frames drawn on a FrameCanvas into one file. Frames are added in order; `finish`
 * returns the file, and `cancel` stops the encoder and drops everything (no file is produced).
 */
export interface AnimationEncoder {
  /** Encodes the picture now on the canvas as frame `index`. */
  addFrame(index: number): Promise<void>;
  finish(): Promise<Blob>;
  cancel(): Promise<void>;
}

export type EncoderFactory = (frame: FrameCanvas, source: FrameSource) => Promise<AnimationEncoder>;
