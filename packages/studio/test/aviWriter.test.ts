import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { ffmpegPath, probeVideo, readAviHeader } from "../../../scripts/test/media.js";
import { AviWriter, aviRate } from "../src/export/aviWriter.js";

/** A w × h JPEG of one colour, made by the bundled ffmpeg. */
function jpeg(color: string, width: number, height: number): Uint8Array {
  const run = spawnSync(
    ffmpegPath(),
    [
      "-hide_banner",
      "-loglevel",
      "error",
      "-f",
      "lavfi",
      "-i",
      `color=c=${color}:s=${width}x${height}`,
    ].concat(["-frames:v", "1", "-f", "image2pipe", "-c:v", "mjpeg", "-"]),
    { maxBuffer: 16 * 1024 * 1024 },
  );
  if (run.status !== 0) throw new Error(`ffmpeg made no JPEG: ${run.stderr}`);
  return new Uint8Array(run.stdout);
}

describe("AviWriter: Motion JPEG in a RIFF AVI", () => {
  it("5 frames at 12 fps, 34 × 18 px: ffmpeg decodes 5 MJPEG frames at 12 fps; the headers say so", () => {
    const colors = ["red", "green", "blue", "white", "black"];
    const writer = new AviWriter({ width: 34, height: 18, fps: 12 });
    for (const c of colors) writer.addJpeg(jpeg(c, 34, 18));
    const bytes = writer.finish();
    const file = join(mkdtempSync(join(tmpdir(), "animlab-avi-")), "x.avi");
    writeFileSync(file, bytes);
    expect(probeVideo(file)).toMatchObject({
      codec: "mjpeg",
      width: 34,
      height: 18,
      frameCount: 5,
      distinctFrames: 5,
      fps: 12,
    });
    expect(readAviHeader(readFileSync(file))).toMatchObject({
      microSecPerFrame: 83333,
      totalFrames: 5,
      width: 34,
      height: 18,
      streamType: "vids",
      handler: "MJPG",
      scale: 1,
      rate: 12,
      length: 5,
      frameChunks: 5,
    });
  });

  it("the RIFF size is the file's, every idx1 entry points at its '00dc' chunk with the JPEG's size", () => {
    fc.assert(
      fc.property(
        fc.array(fc.uint8Array({ minLength: 2, maxLength: 40 }), { minLength: 0, maxLength: 6 }),
        fc.integer({ min: 1, max: 120 }),
        (bodies, fps) => {
          const frames = bodies.map((body) => Uint8Array.from([0xff, 0xd8, ...body, 0xff, 0xd9]));
          const writer = new AviWriter({ width: 8, height: 6, fps });
          for (const frame of frames) writer.addJpeg(frame);
          const bytes = writer.finish();
          const view = new DataView(bytes.buffer);
          const text = (at: number) => String.fromCharCode(...bytes.subarray(at, at + 4));
          expect(text(0)).toBe("RIFF");
          expect(view.getUint32(4, true)).toBe(bytes.length - 8);
          const movi = 12 + 8 + view.getUint32(16, true) + 8;
          expect(text(movi)).toBe("movi");
          const idx1 = movi - 8 + 8 + view.getUint32(movi - 4, true);
          expect(text(idx1)).toBe("idx1");
          expect(view.getUint32(idx1 + 4, true)).toBe(16 * frames.length);
          frames.forEach((frame, i) => {
            const entry = idx1 + 8 + 16 * i;
            expect(text(entry)).toBe("00dc");
            expect(view.getUint32(entry + 4, true)).toBe(0x10);
            const chunk = movi + view.getUint32(entry + 8, true);
            expect(text(chunk)).toBe("00dc");
            expect(view.getUint32(chunk + 4, true)).toBe(frame.length);
            expect(view.getUint32(entry + 12, true)).toBe(frame.length);
            expect(bytes.subarray(chunk + 8, chunk + 8 + frame.length)).toEqual(frame);
          });
          expect(idx1 + 8 + 16 * frames.length).toBe(bytes.length);
        },
      ),
    );
  });

  it("stores a whole fps as rate / 1 and any other as rate / 1000", () => {
    expect(aviRate(24)).toEqual({ rate: 24, scale: 1 });
    expect(aviRate(29.97)).toEqual({ rate: 29970, scale: 1000 });
    expect(() => aviRate(0)).toThrow("fps must be a positive number; got 0");
  });

  it("refuses a frame that is no JPEG and a size that is no whole number of pixels, naming them", () => {
    const writer = new AviWriter({ width: 8, height: 6, fps: 10 });
    expect(() => writer.addJpeg(Uint8Array.from([0x89, 0x50, 0x4e, 0x47]))).toThrow(
      "frame 0 is not a JPEG picture (no FF D8 start marker)",
    );
    expect(() => new AviWriter({ width: 0, height: 6, fps: 10 })).toThrow(
      "width must be a whole number of pixels in [1, 65535]; got 0",
    );
    expect(() => new AviWriter({ width: 8, height: 2.5, fps: 10 })).toThrow(
      "height must be a whole number of pixels in [1, 65535]; got 2.5",
    );
  });
});
