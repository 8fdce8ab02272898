import { t } from "../i18n/index.js";

/**
 * A Motion JPEG AVI file (the course's output mode 2, "images → AVI") from JPEG pictures, written
 * as Microsoft's AVI RIFF format lays it out (AVI 1.0 with an idx1 index, one video stream):
 *
 *   RIFF 'AVI '
 *     LIST 'hdrl'
 *       'avih'  MainAVIHeader (56 bytes): µs per frame, flags (HASINDEX), frames, size
 *       LIST 'strl'
 *         'strh'  AVIStreamHeader (56 bytes): 'vids', 'MJPG', rate / scale = fps, length
 *         'strf'  BITMAPINFOHEADER (40 bytes): width, height, 24 bits, compression 'MJPG'
 *     LIST 'movi'
 *       '00dc' <JPEG>   one chunk per frame, padded to an even size
 *     'idx1'  per frame: '00dc', AVIIF_KEYFRAME, offset from the 'movi' code, size
 *
 * Every number is little-endian; a chunk is its code, its 32-bit size and its data, padded with
 * one zero byte when the size is odd. Frame i is shown at i · scale / rate seconds. RIFF sizes
 * are 32-bit: a file over 4 GiB cannot be written (an AVI 2.0 'AVIX' extension would be needed).
 */

/** AVIF_HASINDEX: the file has an idx1 index. */
const AVIF_HASINDEX = 0x10;
/** AVIIF_KEYFRAME: every Motion JPEG frame is a key frame. */
const AVIIF_KEYFRAME = 0x10;
const MAX_RIFF_BYTES = 2 ** 32 - 1;

export interface AviSettings {
  width: number;
  height: number;
  /** Frames per second; a whole number is stored exactly as rate / 1, any other as rate / 1000. */
  fps: number;
}

/** The frame rate as AVI's dwRate / dwScale. */
export function aviRate(fps: number): { rate: number; scale: number } {
  if (!(fps > 0) || !Number.isFinite(fps))
    throw new RangeError(t("export:errors.aviFps", { fps: String(fps) }));
  return Number.isInteger(fps) ? { rate: fps, scale: 1 } : { rate: Math.round(fps * 1000), scale: 1000 };
}

/** Collects JPEG frames in order; `finish` lays out the AVI file. */
export class AviWriter {
  private readonly frames: Uint8Array[] = [];
  private bytes = 0;

  constructor(private readonly settings: AviSettings) {
    for (const field of ["width", "height"] as const) {
      const value = settings[field];
      if (!Number.isInteger(value) || value < 1 || value > 65535)
        throw new RangeError(t("export:errors.aviSize", { field, value: String(value) }));
    }
    aviRate(settings.fps);
  }

  /** Adds one frame: a complete JPEG file (starting with the SOI marker FF D8). */
  addJpeg(jpeg: Uint8Array): void {
    if (jpeg.length < 4 || jpeg[0] !== 0xff || jpeg[1] !== 0xd8)
      throw new Error(t("export:errors.aviNotJpeg", { index: this.frames.length }));
    this.frames.push(jpeg);
    this.bytes += 8 + jpeg.length + (jpeg.length % 2) + 16;
    if (this.bytes > MAX_RIFF_BYTES - 1024) throw new Error(t("export:errors.aviTooLarge"));
  }

  get frameCount(): number {
    return this.frames.length;
  }

  /** The whole file. */
  finish(): Uint8Array<ArrayBuffer> {
    const { width, height, fps } = this.settings;
    const { rate, scale } = aviRate(fps);
    const count = this.frames.length;
    const largest = this.frames.reduce((max, frame) => Math.max(max, frame.length), 0);
    const moviData = this.frames.reduce((sum, f) => sum + 8 + f.length + (f.length % 2), 0);
    const hdrlSize = 4 + (8 + 56) + (8 + 4 + (8 + 56) + (8 + 40));
    const total = 12 + (8 + hdrlSize) + (8 + 4 + moviData) + (8 + 16 * count);
    const out = new Uint8Array(new ArrayBuffer(total));
    const view = new DataView(out.buffer);
    let at = 0;
    const code = (text: string) => {
      for (let i = 0; i < 4; i++) out[at + i] = text.charCodeAt(i);
      at += 4;
    };
    const u32 = (value: number) => {
      view.setUint32(at, value, true);
      at += 4;
    };
    const u16 = (value: number) => {
      view.setUint16(at, value, true);
      at += 2;
    };
    code("RIFF");
    u32(total - 8);
    code("AVI ");
    code("LIST");
    u32(hdrlSize);
    code("hdrl");
    code("avih");
    u32(56);
    u32(Math.round((1e6 * scale) / rate)); // dwMicroSecPerFrame
    u32(Math.ceil((largest * rate) / scale)); // dwMaxBytesPerSec (an upper bound)
    u32(0); // dwPaddingGranularity
    u32(AVIF_HASINDEX); // dwFlags
    u32(count); // dwTotalFrames
    u32(0); // dwInitialFrames
    u32(1); // dwStreams
    u32(largest); // dwSuggestedBufferSize
    u32(width);
    u32(height);
    at += 16; // dwReserved[4]
    code("LIST");
    u32(4 + (8 + 56) + (8 + 40));
    code("strl");
    code("strh");
    u32(56);
    code("vids"); // fccType
    code("MJPG"); // fccHandler
    u32(0); // dwFlags
    u16(0); // wPriority
    u16(0); // wLanguage
    u32(0); // dwInitialFrames
    u32(scale); // dwScale
    u32(rate); // dwRate: rate / scale frames per second
    u32(0); // dwStart
    u32(count); // dwLength, in frames
    u32(largest); // dwSuggestedBufferSize
    u32(0xffffffff); // dwQuality: the default
    u32(0); // dwSampleSize: frames vary in size
    u16(0); // rcFrame: left, top, right, bottom
    u16(0);
    u16(width);
    u16(height);
    code("strf");
    u32(40);
    u32(40); // biSize
    u32(width); // biWidth
    u32(height); // biHeight
    u16(1); // biPlanes
    u16(24); // biBitCount
    code("MJPG"); // biCompression
    u32(width * height * 3); // biSizeImage
    at += 16; // biXPelsPerMeter, biYPelsPerMeter, biClrUsed, biClrImportant
    code("LIST");
    u32(4 + moviData);
    const movi = at;
    code("movi");
    const offsets = new Uint32Array(count);
    this.frames.forEach((frame, i) => {
      offsets[i] = at - movi;
      code("00dc");
      u32(frame.length);
      out.set(frame, at);
      at += frame.length + (frame.length % 2);
    });
    code("idx1");
    u32(16 * count);
    this.frames.forEach((frame, i) => {
      code("00dc");
      u32(AVIIF_KEYFRAME);
      u32(offsets[i]!);
      u32(frame.length);
    });
    if (at !== total) throw new Error(t("export:errors.aviLayout", { at, total }));
    return out;
  }
}
