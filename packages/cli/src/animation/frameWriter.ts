import { basename, dirname, join } from "node:path";

/** A rendered frame: RGBA rows from the top, and its PNG encoding (resvg's RenderedImage is one). */
export interface FrameImage {
  readonly width: number;
  readonly height: number;
  readonly pixels: Uint8Array;
  asPng(): Uint8Array;
}

/**
 * Where the rendered frames of an animation go. Nothing appears at the output path until
 * `commit`: writers build their output in a temporary file or directory beside it and rename
 * it into place, and `abort` removes whatever was written, so a failed or interrupted render
 * leaves no partial output behind (and leaves a previous output intact).
 */
export interface FrameWriter {
  /** Takes frame `index` (0-based in the output), rendered at the animation's size. */
  write(frame: FrameImage, index: number): Promise<void>;
  /** Completes the output and moves it to its path. */
  commit(): Promise<void>;
  /** Discards everything written so far. Safe to call after a failure and more than once. */
  abort(): Promise<void>;
}

/** A hidden temporary path beside `target`, unique to this process. */
export function temporaryBeside(target: string, suffix: string): string {
  return join(dirname(target), `.${basename(target)}.${process.pid}.${Date.now()}.${suffix}`);
}
