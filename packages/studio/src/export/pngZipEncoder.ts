import { frameFileName } from "@animlab/core/animation";
import { type Zippable, zipSync } from "fflate";
import { t } from "../i18n/index.js";
import type { EncoderFactory } from "./animationEncoder.js";

/** A fixed date for the zip entries, so the same frames always give the same zip. */
const ENTRY_DATE = new Date(2000, 0, 1);

/**
 * The PNG sequence as one zip (fflate): frame-0000.png, … named as the CLI names them (by the
 * frame's index in the animation). PNGs are already compressed, so entries are stored.
 */
export function pngZipEncoderFactory(firstFrame: number, totalFrames: number): EncoderFactory {
  return async ({ canvas }) => {
    const files: Zippable = {};
    return {
      async addFrame(index) {
        const png = await new Promise<Blob>((resolve, reject) => {
          canvas.toBlob(
            (blob) => (blob ? resolve(blob) : reject(new Error(t("export:errors.noPng")))),
            "image/png",
          );
        });
        files[frameFileName(firstFrame + index, totalFrames)] = new Uint8Array(await png.arrayBuffer());
      },
      async finish() {
        const zip = zipSync(files, { level: 0, mtime: ENTRY_DATE });
        return new Blob([zip], { type: "application/zip" });
      },
      async cancel() {
        for (const name of Object.keys(files)) delete files[name];
      },
    };
  };
}
