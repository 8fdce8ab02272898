import { type ChildProcess, spawn } from "node:child_process";
import { existsSync, mkdirSync, renameSync, rmSync } from "node:fs";
import { dirname } from "node:path";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "../exitCodes.js";
import { t } from "../i18n/index.js";
import { findFfmpeg } from "./ffmpegBinary.js";
import { type FrameWriter, temporaryBeside } from "./frameWriter.js";

export type VideoFormat = "mp4" | "webm" | "avi";

/**
 * Colour conversion from the RGBA frames: MP4 and WebM are yuv420p (what every player decodes),
 * converted with the BT.709 matrix in video range and tagged so; AVI's Motion JPEG frames are
 * JPEG pictures, so full-range yuvj420p with the BT.601 matrix (JFIF's), as a JPEG viewer reads them.
 */
const COLOUR_ARGUMENTS: Record<VideoFormat, string[]> = {
  mp4: bt709(),
  webm: bt709(),
  avi: ["-vf", "scale=out_color_matrix=bt601:out_range=pc,format=yuvj420p"],
};

function bt709(): string[] {
  return [
    "-vf",
    "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p",
    "-colorspace",
    "bt709",
    "-color_primaries",
    "bt709",
    "-color_trc",
    "bt709",
  ];
}

/**
 * Encoder arguments, at a constant frame rate (frame i is shown at i / fps): H.264 (libx264) in
 * MP4, VP9 (libvpx) in WebM, and Motion JPEG in AVI (the course's "images → AVI": every frame a
 * JPEG picture, quality 2 of ffmpeg's 2–31 scale; bitexact so the same frames give the same bytes).
 */
const CODEC_ARGUMENTS: Record<VideoFormat, string[]> = {
  avi: ["-c:v", "mjpeg", "-q:v", "2", "-fflags", "+bitexact", "-flags:v", "+bitexact", "-f", "avi"],
  mp4: ["-c:v", "libx264", "-preset", "medium", "-crf", "18", "-movflags", "+faststart", "-f", "mp4"],
  webm: [
    "-c:v",
    "libvpx-vp9",
    "-crf",
    "31",
    "-b:v",
    "0",
    "-deadline",
    "good",
    "-cpu-used",
    "4",
    "-row-mt",
    "1",
    "-f",
    "webm",
  ],
};

/** H.264 in 4:2:0 needs an even width and height; checked before any frame is rendered. */
export function checkVideoSize(format: VideoFormat, width: number, height: number): void {
  if (format === "mp4" && (width % 2 !== 0 || height % 2 !== 0)) {
    throw new CliError(t("messages:render.evenSize", { width, height }), EXIT_BAD_INPUT);
  }
}

/**
 * A video encoded by ffmpeg from raw RGBA frames piped to its standard input, into a temporary
 * file beside the output that is renamed over it on commit. ffmpeg's own error output is kept
 * and its last line reported if it fails.
 */
export function videoWriter(
  output: string,
  format: VideoFormat,
  force: boolean,
  settings: { width: number; height: number; fps: number },
): FrameWriter {
  const ffmpeg = findFfmpeg();
  const temporary = temporaryBeside(output, `tmp.${format}`);
  const args = [
    "-hide_banner",
    "-loglevel",
    "error",
    "-f",
    "rawvideo",
    "-pix_fmt",
    "rgba",
    "-video_size",
    `${settings.width}x${settings.height}`,
    "-framerate",
    String(settings.fps),
    "-i",
    "pipe:0",
    "-an",
    ...COLOUR_ARGUMENTS[format],
    ...CODEC_ARGUMENTS[format],
    "-y",
    temporary,
  ];
  let child: ChildProcess | null = null;
  let stderr = "";
  let exited: Promise<number | null> = Promise.resolve(null);
  const failure = (what: string) => {
    // ffmpeg's last line of stderr, as ffmpeg wrote it.
    const reason = stderr.trim().split("\n").pop() ?? "";
    return new CliError(
      reason
        ? t("messages:render.ffmpegFailedBecause", { file: output, what, reason })
        : t("messages:render.ffmpegFailed", { file: output, what }),
      EXIT_RUNTIME,
    );
  };
  const start = (): ChildProcess => {
    mkdirSync(dirname(output), { recursive: true });
    const encoder = spawn(ffmpeg, args, { stdio: ["pipe", "ignore", "pipe"] });
    encoder.stderr?.setEncoding("utf8");
    encoder.stderr?.on("data", (text: string) => {
      stderr = (stderr + text).slice(-4000);
    });
    // A write after ffmpeg has gone fails with EPIPE; the exit below reports why it went.
    encoder.stdin?.on("error", () => {});
    exited = new Promise((resolve, reject) => {
      encoder.once("error", (error) =>
        reject(
          new CliError(
            t("messages:render.cannotRun", { file: output, program: ffmpeg, reason: error.message }),
            EXIT_RUNTIME,
          ),
        ),
      );
      encoder.once("close", (code) => resolve(code));
    });
    return encoder;
  };
  const removeTemporary = () => rmSync(temporary, { force: true });
  return {
    async write(frame) {
      child ??= start();
      const stdin = child.stdin;
      if (!stdin || stdin.destroyed) throw failure(t("messages:render.ffmpegStopped"));
      if (!stdin.write(frame.pixels)) {
        // Wait for ffmpeg to take the frame, or to exit (a failed encoder never drains).
        const drained = new Promise<"drained">((resolve) => stdin.once("drain", () => resolve("drained")));
        if ((await Promise.race([drained, exited])) !== "drained")
          throw failure(t("messages:render.ffmpegStopped"));
      }
    },
    async commit() {
      if (!child?.stdin) throw failure(t("messages:render.ffmpegNoFrames"));
      child.stdin.end();
      const code = await exited;
      if (code !== 0) {
        removeTemporary();
        throw failure(t("messages:render.ffmpegExit", { code: String(code) }));
      }
      if (!force && existsSync(output)) {
        removeTemporary();
        throw new CliError(t("messages:file.exists", { file: output }), EXIT_BAD_INPUT);
      }
      try {
        renameSync(temporary, output);
      } catch (error) {
        removeTemporary();
        throw new CliError(
          t("messages:file.cannotWrite", { file: output, reason: (error as Error).message }),
          EXIT_RUNTIME,
        );
      }
    },
    async abort() {
      if (child && child.exitCode === null && child.signalCode === null) {
        child.kill("SIGKILL");
        await exited.catch(() => null);
      }
      removeTemporary();
    },
  };
}
