import { gifFrameDelays, gifRepeat } from "@animlab/core/animation";
import gifenc from "gifenc";
import { writeFileAtomic } from "../output.js";
import type { FrameWriter } from "./frameWriter.js";

/**
 * An animated GIF, encoded with gifenc: each frame gets its own 256-colour palette (gifenc's
 * deterministic PNN quantizer), so the same frames always give the same bytes. Delays come from
 * core's gifFrameDelays (no drift); a looping animation repeats forever, others play once.
 * The file is written atomically on commit.
 */
export function gifWriter(
  output: string,
  force: boolean,
  source: { frameCount: number; fps: number; loop: boolean },
): FrameWriter {
  const encoder = gifenc.GIFEncoder();
  const delays = gifFrameDelays(source.frameCount, source.fps);
  const repeat = gifRepeat(source.loop);
  return {
    async write(frame, index) {
      const rgba = frame.pixels;
      const palette = gifenc.quantize(rgba, 256);
      encoder.writeFrame(gifenc.applyPalette(rgba, palette), frame.width, frame.height, {
        palette,
        delay: delays[index]! * 10,
        repeat,
      });
    },
    async commit() {
      encoder.finish();
      writeFileAtomic(output, encoder.bytesView(), force);
    },
    async abort() {
      // Nothing is on disk before commit.
    },
  };
}
