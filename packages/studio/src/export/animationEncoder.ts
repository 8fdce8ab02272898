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

/**
 * Frames a lab draws itself on the export canvas instead of core's SVG frames: the FFD lab's
 * WebGL view renders each frame of its lattice animation. Same timing fields as FrameSource.
 */
export interface CanvasFrameSource extends Omit<FrameSource, "frameSvg"> {
  /** Draws frame `index` on `context` (width × height pixels). */
  drawFrame(context: CanvasRenderingContext2D, index: number): Promise<void>;
  /** Releases what drawing needed; called once when the export ends (done, failed or cancelled). */
  dispose?(): void;
}

/** What the export pipeline takes: core's SVG frames or frames drawn by a lab. */
export type ExportFrameSource = FrameSource | CanvasFrameSource;

export type EncoderFactory = (frame: FrameCanvas, source: ExportFrameSource) => Promise<AnimationEncoder>;
