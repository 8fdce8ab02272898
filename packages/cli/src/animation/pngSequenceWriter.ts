import { existsSync, mkdirSync, readdirSync, renameSync, rmSync, statSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { FRAME_FILE_PATTERN, frameFileName } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "../exitCodes.js";
import { t } from "../i18n/index.js";
import { type FrameWriter, temporaryBeside } from "./frameWriter.js";

/**
 * Checks that `directory` may receive a PNG sequence: it is new or empty, or (with `force`)
 * holds only frame-NNNN.png files of an earlier render, which are then replaced. A directory
 * with anything else in it is never replaced, even with --force. Exit 2 otherwise.
 */
export function checkFramesDirectory(directory: string, force: boolean): void {
  if (!existsSync(directory)) return;
  if (!statSync(directory).isDirectory()) {
    throw new CliError(t("messages:render.framesNotDirectory", { directory }), EXIT_BAD_INPUT);
  }
  const entries = readdirSync(directory);
  if (entries.length === 0) return;
  if (!force) {
    throw new CliError(t("messages:render.framesNotEmpty", { directory }), EXIT_BAD_INPUT);
  }
  const other = entries.find((entry) => !FRAME_FILE_PATTERN.test(entry));
  if (other !== undefined) {
    throw new CliError(
      t("messages:render.framesForeign", { directory, name: JSON.stringify(other) }),
      EXIT_BAD_INPUT,
    );
  }
}

/**
 * A directory of PNG files, frame-NNNN.png numbered by each frame's index in the animation
 * (so a --frames range keeps its numbers). The frames are written into a temporary directory
 * beside the target, which replaces the target on commit.
 */
export function pngSequenceWriter(
  directory: string,
  force: boolean,
  frames: { firstFrame: number; totalFrames: number },
): FrameWriter {
  const target = directory.replace(/[\\/]+$/, "") || directory;
  const temporary = temporaryBeside(target, "tmp");
  let created = false;
  const fail = (what: "framesCannotWrite" | "framesCannotMove", error: unknown) =>
    new CliError(t(`messages:render.${what}`, { directory, reason: (error as Error).message }), EXIT_RUNTIME);
  return {
    async write(frame, index) {
      try {
        if (!created) {
          mkdirSync(dirname(temporary), { recursive: true });
          mkdirSync(temporary);
          created = true;
        }
        const name = frameFileName(frames.firstFrame + index, frames.totalFrames);
        writeFileSync(join(temporary, name), frame.asPng());
      } catch (error) {
        throw fail("framesCannotWrite", error);
      }
    },
    async commit() {
      checkFramesDirectory(target, force);
      const previous = existsSync(target) ? temporaryBeside(target, "old") : null;
      try {
        if (previous) renameSync(target, previous);
        try {
          renameSync(temporary, target);
        } catch (error) {
          if (previous) renameSync(previous, target);
          throw error;
        }
      } catch (error) {
        throw fail("framesCannotMove", error);
      }
      created = false;
      if (previous) rmSync(previous, { recursive: true, force: true });
    },
    async abort() {
      if (created) rmSync(temporary, { recursive: true, force: true });
      created = false;
    },
  };
}
