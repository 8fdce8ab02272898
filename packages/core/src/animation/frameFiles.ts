/**
 * The file name of animation frame `frame` in a PNG sequence (the CLI's frames/ directory, the
 * studio's zip): frame-0000.png, with at least 4 digits and as many as the animation's last
 * frame needs, so that the names sort in frame order.
 */
export function frameFileName(frame: number, totalFrames: number): string {
  const digits = Math.max(4, String(Math.max(0, totalFrames - 1)).length);
  return `frame-${String(frame).padStart(digits, "0")}.png`;
}

/** Matches the names {@link frameFileName} gives. */
export const FRAME_FILE_PATTERN = /^frame-\d{4,}\.png$/;
