import { gifFrameDelays, gifRepeat } from "@animlab/core/animation";
import { applyPalette, GIFEncoder, quantize } from "gifenc";
import type { EncoderFactory } from "./animationEncoder.js";

/**
 * An animated GIF with gifenc, as the CLI writes it: a 256-colour palette per frame (gifenc's
 * deterministic quantizer), core's drift-free delays, repeat forever only for a loop.
 */
export const createGifEncoder: EncoderFactory = async ({ context }, source) => {
  const encoder = GIFEncoder();
  const delays = gifFrameDelays(source.frameCount, source.fps);
  const repeat = gifRepeat(source.loop);
  const { width, height } = source;
  return {
    async addFrame(index) {
      const rgba = context.getImageData(0, 0, width, height).data;
      const palette = quantize(rgba, 256);
      encoder.writeFrame(applyPalette(rgba, palette), width, height, {
        palette,
        delay: delays[index]! * 10,
        repeat,
      });
    },
    async finish() {
      encoder.finish();
      return new Blob([encoder.bytesView().slice()], { type: "image/gif" });
    },
    async cancel() {
      // Nothing outside this closure holds the encoder's bytes.
    },
  };
};
