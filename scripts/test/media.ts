// Test support shared by the CLI tests (packages/cli/test) and the studio's browser tests
// (packages/studio/e2e): decode GIFs with omggif, probe MP4 and WebM files with the ffmpeg that
// @ffmpeg-installer/ffmpeg ships (it has no ffprobe: `ffmpeg -i` names the codec, and the
// framemd5 muxer decodes every frame and prints its size and checksum).
import { spawnSync } from "node:child_process";
import { createRequire } from "node:module";
import { GifReader } from "omggif";

export interface DecodedGif {
  width: number;
  height: number;
  /** Every frame composited as a viewer shows it, RGBA. */
  frames: Uint8Array[];
  /** Frame delays in hundredths of a second. */
  delays: number[];
  /** The NETSCAPE loop count (0 = forever), or null when the GIF plays once. */
  loopCount: number | null;
}

export function decodeGif(bytes: Uint8Array): DecodedGif {
  if (String.fromCharCode(...bytes.subarray(0, 6)) !== "GIF89a") throw new Error("not a GIF89a file");
  const reader = new GifReader(bytes);
  const canvas = new Uint8Array(reader.width * reader.height * 4);
  const frames: Uint8Array[] = [];
  const delays: number[] = [];
  for (let i = 0; i < reader.numFrames(); i++) {
    reader.decodeAndBlitFrameRGBA(i, canvas);
    frames.push(canvas.slice());
    delays.push(reader.frameInfo(i).delay);
  }
  const loop = reader.loopCount() as number | null | undefined;
  return { width: reader.width, height: reader.height, frames, delays, loopCount: loop ?? null };
}

/** The number of distinct pictures among `frames` (byte-wise). */
export function distinctFrames(frames: readonly Uint8Array[]): number {
  return new Set(frames.map((frame) => Buffer.from(frame).toString("base64"))).size;
}

export function pngSize(bytes: Uint8Array): { width: number; height: number } {
  const buffer = Buffer.from(bytes);
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (!signature.every((byte, i) => buffer[i] === byte)) throw new Error("not a PNG file");
  if (buffer.subarray(12, 16).toString("ascii") !== "IHDR") throw new Error("PNG without IHDR first");
  return { width: buffer.readUInt32BE(16), height: buffer.readUInt32BE(20) };
}

/** The container a file's first bytes say it is. */
export function containerOf(bytes: Uint8Array): "mp4" | "webm" | "gif" | "zip" | "unknown" {
  const buffer = Buffer.from(bytes.subarray(0, 64));
  if (buffer.subarray(4, 8).toString("ascii") === "ftyp") return "mp4";
  if (buffer.readUInt32BE(0) === 0x1a45dfa3 && buffer.includes("webm")) return "webm";
  if (buffer.subarray(0, 6).toString("ascii") === "GIF89a") return "gif";
  if (buffer.readUInt32BE(0) === 0x504b0304) return "zip";
  return "unknown";
}

export function ffmpegPath(): string {
  const require = createRequire(import.meta.url);
  return (require("@ffmpeg-installer/ffmpeg") as { path: string }).path;
}

export interface VideoProbe {
  /** ffmpeg's codec name: "h264", "vp9", … */
  codec: string;
  pixelFormat: string;
  width: number;
  height: number;
  /** Frames decoded. */
  frameCount: number;
  /** Distinct decoded pictures (by MD5). */
  distinctFrames: number;
}

/** Decodes every frame of the first video stream with ffmpeg. */
export function probeVideo(file: string): VideoProbe {
  const ffmpeg = ffmpegPath();
  // `ffmpeg -i` alone exits 1 ("At least one output file must be specified") after the header.
  const info = spawnSync(ffmpeg, ["-hide_banner", "-i", file], { encoding: "utf8" }).stderr;
  const stream = /Stream #0:0[^:]*: Video: (\w+)[^,]*, (\w+)/.exec(info);
  if (!stream) throw new Error(`no video stream in ${file}:\n${info}`);
  const decoded = spawnSync(
    ffmpeg,
    ["-hide_banner", "-loglevel", "error", "-i", file, "-map", "0:v:0", "-vsync", "0", "-f", "framemd5", "-"],
    { encoding: "utf8", maxBuffer: 64 * 1024 * 1024 },
  );
  if (decoded.status !== 0) throw new Error(`ffmpeg could not decode ${file}: ${decoded.stderr}`);
  const lines = decoded.stdout.split("\n");
  const size = lines.map((line) => /^#dimensions 0: (\d+)x(\d+)/.exec(line)).find((m) => m !== null);
  if (!size) throw new Error(`ffmpeg printed no frame size for ${file}`);
  const hashes = lines.filter((line) => /^0,/.test(line)).map((line) => line.split(",").pop()!.trim());
  return {
    codec: stream[1]!,
    pixelFormat: stream[2]!,
    width: Number(size[1]),
    height: Number(size[2]),
    frameCount: hashes.length,
    distinctFrames: new Set(hashes).size,
  };
}
