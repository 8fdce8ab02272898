import { existsSync, statSync } from "node:fs";
import { extname, sep } from "node:path";

/** The animated outputs of `animlab render`. */
export type AnimationOutputKind = "gif" | "mp4" | "webm" | "frames";

export const ANIMATION_OUTPUTS = ".gif, .mp4, .webm or a directory/ of PNG frames";

/**
 * The animated output `-o` names, or null for a still picture: a .gif, .mp4 or .webm file, or
 * a PNG sequence when the path ends with a slash or is an existing directory.
 */
export function animationOutputKind(output: string): AnimationOutputKind | null {
  if (output.endsWith("/") || output.endsWith(sep) || isDirectory(output)) return "frames";
  switch (extname(output).toLowerCase()) {
    case ".gif":
      return "gif";
    case ".mp4":
      return "mp4";
    case ".webm":
      return "webm";
    default:
      return null;
  }
}

function isDirectory(path: string): boolean {
  return existsSync(path) && statSync(path).isDirectory();
}
