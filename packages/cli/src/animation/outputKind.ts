import { existsSync, statSync } from "node:fs";
import { extname, sep } from "node:path";

/** The animated outputs of `animlab render`. */
export type AnimationOutputKind = "gif" | "mp4" | "webm" | "avi" | "frames";

/**
 * The animated output `-o` names, or null for a still picture: a .gif, .mp4, .webm or .avi file, or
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
    case ".avi":
      return "avi";
    default:
      return null;
  }
}

function isDirectory(path: string): boolean {
  return existsSync(path) && statSync(path).isDirectory();
}
