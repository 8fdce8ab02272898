import { accessSync, constants, statSync } from "node:fs";
import { createRequire } from "node:module";
import { delimiter, join } from "node:path";
import { CliError, EXIT_RUNTIME } from "../exitCodes.js";
import { t } from "../i18n/index.js";

const require = createRequire(import.meta.url);

/**
 * The ffmpeg that encodes MP4, WebM and AVI: $ANIMLAB_FFMPEG when set, else the binary shipped by
 * the @ffmpeg-installer/ffmpeg package (ffmpeg 4.1 with libx264 and libvpx, no download), else
 * `ffmpeg` on PATH. Exit 1 with what was tried when there is none.
 */
export function findFfmpeg(): string {
  const override = process.env.ANIMLAB_FFMPEG;
  if (override !== undefined && override !== "") {
    if (isExecutable(override)) return override;
    throw new CliError(t("messages:render.ffmpegOverride", { value: override }), EXIT_RUNTIME);
  }
  const shipped = installerBinary();
  if (shipped && isExecutable(shipped)) return shipped;
  for (const directory of (process.env.PATH ?? "").split(delimiter)) {
    if (directory === "") continue;
    const candidate = join(directory, process.platform === "win32" ? "ffmpeg.exe" : "ffmpeg");
    if (isExecutable(candidate)) return candidate;
  }
  throw new CliError(
    t("messages:render.noFfmpeg", { platform: `${process.platform}-${process.arch}` }),
    EXIT_RUNTIME,
  );
}

function installerBinary(): string | null {
  try {
    const installed: unknown = require("@ffmpeg-installer/ffmpeg");
    if (typeof installed === "object" && installed !== null && "path" in installed) {
      return typeof installed.path === "string" ? installed.path : null;
    }
  } catch {
    // The package throws on a platform it has no binary for; PATH is tried next.
  }
  return null;
}

function isExecutable(file: string): boolean {
  try {
    accessSync(file, constants.X_OK);
    return statSync(file).isFile();
  } catch {
    return false;
  }
}
