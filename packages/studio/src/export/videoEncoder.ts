import {
  BufferTarget,
  CanvasSource,
  canEncodeVideo,
  Mp4OutputFormat,
  Output,
  QUALITY_HIGH,
  type VideoCodec,
  WebMOutputFormat,
} from "mediabunny";
import { t } from "../i18n/index.js";
import { formatNumber } from "../ui/format.js";
import type { AnimationEncoder, ExportFrameSource, FrameCanvas } from "./animationEncoder.js";

export type VideoFormat = "webm" | "mp4";

const CODEC: Record<VideoFormat, { codec: VideoCodec; name: string }> = {
  webm: { codec: "vp9", name: t("export:formats.webm") },
  mp4: { codec: "avc", name: t("export:formats.mp4") },
};

/** Whether this browser can encode the format at this size and rate, and if not, why. */
export type VideoSupport = { ok: true } | { ok: false; reason: string };

/**
 * Checks WebCodecs: that VideoEncoder exists and that VideoEncoder.isConfigSupported accepts
 * the codec at this size and rate (through mediabunny's canEncodeVideo, which builds the codec
 * string). H.264 in 4:2:0 also needs an even width and height.
 */
export async function videoSupport(
  format: VideoFormat,
  size: { width: number; height: number; fps: number },
): Promise<VideoSupport> {
  const { codec, name } = CODEC[format];
  if (typeof VideoEncoder === "undefined") {
    return {
      ok: false,
      reason: t("export:errors.noWebCodecs", { name }),
    };
  }
  if (format === "mp4" && (size.width % 2 !== 0 || size.height % 2 !== 0)) {
    return {
      ok: false,
      reason: t("export:errors.evenSize", { name, width: size.width, height: size.height }),
    };
  }
  const supported = await canEncodeVideo(codec, {
    width: size.width,
    height: size.height,
    frameRate: size.fps,
    quality: QUALITY_HIGH,
  }).catch(() => false);
  return supported
    ? { ok: true }
    : {
        ok: false,
        reason: t("export:errors.codecUnsupported", {
          name,
          codec: codec.toUpperCase(),
          width: size.width,
          height: size.height,
          fps: formatNumber(size.fps),
        }),
      };
}

/**
 * A video through WebCodecs and mediabunny's muxers: VP9 in WebM or H.264 in MP4, frame i
 * shown at i / fps (the constant rate of core's frame timing), the whole file in memory.
 */
export function videoEncoderFactory(format: VideoFormat) {
  return async ({ canvas }: FrameCanvas, source: ExportFrameSource): Promise<AnimationEncoder> => {
    const target = new BufferTarget();
    const output = new Output({
      format: format === "mp4" ? new Mp4OutputFormat({ fastStart: "in-memory" }) : new WebMOutputFormat(),
      target,
    });
    const video = new CanvasSource(canvas, { codec: CODEC[format].codec, quality: QUALITY_HIGH });
    output.addVideoTrack(video, { frameRate: source.fps });
    await output.start();
    return {
      async addFrame(index) {
        await video.add(index / source.fps, 1 / source.fps);
      },
      async finish() {
        await output.finalize();
        if (!target.buffer) throw new Error(t("export:errors.noMuxerFile", { name: CODEC[format].name }));
        return new Blob([target.buffer], { type: format === "mp4" ? "video/mp4" : "video/webm" });
      },
      async cancel() {
        if (output.state !== "canceled" && output.state !== "finalized") await output.cancel();
      },
    };
  };
}
