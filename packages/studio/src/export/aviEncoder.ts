import { t } from "../i18n/index.js";
import type { AnimationEncoder, ExportFrameSource, FrameCanvas } from "./animationEncoder.js";
import { AviWriter } from "./aviWriter.js";

/** JPEG quality of each frame (canvas.toBlob's 0 to 1): high, as ffmpeg's q 2 in the CLI. */
export const AVI_JPEG_QUALITY = 0.92;

/**
 * Motion JPEG in AVI, the course's "images → AVI": each frame is the canvas as a JPEG
 * (canvas.toBlob('image/jpeg')), laid into a RIFF AVI by {@link AviWriter}. Needs no WebCodecs.
 */
export async function createAviEncoder(
  { canvas }: FrameCanvas,
  source: ExportFrameSource,
): Promise<AnimationEncoder> {
  let writer: AviWriter | null = new AviWriter({
    width: source.width,
    height: source.height,
    fps: source.fps,
  });
  return {
    async addFrame() {
      const jpeg = await new Promise<Blob>((resolve, reject) => {
        canvas.toBlob(
          (blob) => (blob ? resolve(blob) : reject(new Error(t("export:errors.noJpeg")))),
          "image/jpeg",
          AVI_JPEG_QUALITY,
        );
      });
      if (!writer) throw new Error(t("export:errors.aviCancelled"));
      writer.addJpeg(new Uint8Array(await jpeg.arrayBuffer()));
    },
    async finish() {
      if (!writer) throw new Error(t("export:errors.aviCancelled"));
      const bytes = writer.finish();
      writer = null;
      return new Blob([bytes], { type: "video/x-msvideo" });
    },
    async cancel() {
      writer = null;
    },
  };
}
