import { existsSync, mkdirSync, renameSync, rmSync, writeFileSync } from "node:fs";
import { basename, dirname, extname, join } from "node:path";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "./exitCodes.js";
import { t } from "./i18n/index.js";

export type OutputFormat = "svg" | "png";

/** The output format named by a file's extension. */
export function outputFormat(file: string): OutputFormat {
  const extension = extname(file).toLowerCase();
  if (extension === ".svg") return "svg";
  if (extension === ".png") return "png";
  throw new CliError(
    t("messages:file.unsupportedPicture", { file, extension: extension || t("messages:file.noExtension") }),
    EXIT_BAD_INPUT,
  );
}

/**
 * Writes a file atomically: the data goes to a temporary file beside the target, which is then
 * renamed over it, so a reader never sees a half-written file and a failed write leaves any
 * previous file intact. An existing target is only replaced with `force`.
 */
export function writeFileAtomic(file: string, data: string | Uint8Array, force: boolean): void {
  if (existsSync(file) && !force) {
    throw new CliError(t("messages:file.exists", { file }), EXIT_BAD_INPUT);
  }
  const directory = dirname(file);
  const temporary = join(directory, `.${basename(file)}.${process.pid}.${Date.now()}.tmp`);
  try {
    mkdirSync(directory, { recursive: true });
    writeFileSync(temporary, data);
    renameSync(temporary, file);
  } catch (error) {
    rmSync(temporary, { force: true });
    throw new CliError(
      t("messages:file.cannotWrite", { file, reason: (error as Error).message }),
      EXIT_RUNTIME,
    );
  }
}
