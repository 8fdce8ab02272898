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
export function containerOf(bytes: Uint8Array): "mp4" | "webm" | "avi" | "gif" | "zip" | "unknown" {
  const buffer = Buffer.from(bytes.subarray(0, 64));
  if (
    buffer.subarray(0, 4).toString("ascii") === "RIFF" &&
    buffer.subarray(8, 12).toString("ascii") === "AVI "
  )
    return "avi";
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
  /** The stream's frame rate as the demuxer reads it ("24 fps" in `ffmpeg -i`), or null. */
  fps: number | null;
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
  const rate = /Stream #0:0[^\n]*?, ([\d.]+) fps/.exec(info);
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
    fps: rate ? Number(rate[1]) : null,
    distinctFrames: new Set(hashes).size,
  };
}

/** The main and first stream headers of an AVI (RIFF) file, as a player reads them. */
export interface AviHeader {
  /** avih: dwMicroSecPerFrame, dwTotalFrames, dwWidth, dwHeight. */
  microSecPerFrame: number;
  totalFrames: number;
  width: number;
  height: number;
  /** strh of the first stream: fccType, fccHandler, dwScale, dwRate (fps = rate / scale), dwLength. */
  streamType: string;
  handler: string;
  scale: number;
  rate: number;
  length: number;
  /** The '00dc' chunks (compressed video frames) in the movi list. */
  frameChunks: number;
}

/**
 * Reads an AVI's headers (RIFF 'AVI ', LIST 'hdrl' with 'avih' and the first LIST 'strl' /
 * 'strh', per Microsoft's AVI RIFF reference) and counts the video chunks in LIST 'movi'.
 */
export function readAviHeader(bytes: Uint8Array): AviHeader {
  const b = Buffer.from(bytes);
  if (b.toString("ascii", 0, 4) !== "RIFF" || b.toString("ascii", 8, 12) !== "AVI ")
    throw new Error("not an AVI file");
  const header: Partial<AviHeader> = { frameChunks: 0 };
  const walk = (start: number, end: number): void => {
    let at = start;
    while (at + 8 <= end) {
      const id = b.toString("ascii", at, at + 4);
      const size = b.readUInt32LE(at + 4);
      const body = at + 8;
      if (id === "LIST") {
        const type = b.toString("ascii", body, body + 4);
        if (type === "movi") {
          for (let c = body + 4; c + 8 <= body + size; ) {
            const chunk = b.toString("ascii", c, c + 4);
            const chunkSize = b.readUInt32LE(c + 4);
            if (chunk === "00dc") header.frameChunks!++;
            if (chunk === "LIST") c += 12;
            else c += 8 + chunkSize + (chunkSize % 2);
          }
        } else walk(body + 4, body + size);
      } else if (id === "avih") {
        header.microSecPerFrame = b.readUInt32LE(body);
        header.totalFrames = b.readUInt32LE(body + 16);
        header.width = b.readUInt32LE(body + 32);
        header.height = b.readUInt32LE(body + 36);
      } else if (id === "strh" && header.streamType === undefined) {
        header.streamType = b.toString("ascii", body, body + 4);
        header.handler = b.toString("ascii", body + 4, body + 8);
        header.scale = b.readUInt32LE(body + 20);
        header.rate = b.readUInt32LE(body + 24);
        header.length = b.readUInt32LE(body + 32);
      }
      at = body + size + (size % 2);
    }
  };
  walk(12, Math.min(b.length, 8 + b.readUInt32LE(4)));
  return header as AviHeader;
}
