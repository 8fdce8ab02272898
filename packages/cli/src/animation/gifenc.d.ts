// Types of the parts of gifenc 1.0.3 (no bundled types) that animlab uses. In Node the package
// is CommonJS, so it is imported as a default export.
declare module "gifenc" {
  export type Palette = number[][];
  export interface GifFrameOptions {
    palette?: Palette;
    /** Milliseconds (written in hundredths of a second). */
    delay?: number;
    /** 0 repeats forever, −1 plays once; written with the first frame. */
    repeat?: number;
  }
  export interface GifEncoder {
    writeFrame(index: Uint8Array, width: number, height: number, options?: GifFrameOptions): void;
    finish(): void;
    bytesView(): Uint8Array;
  }
  const gifenc: {
    GIFEncoder(options?: { initialCapacity?: number }): GifEncoder;
    quantize(rgba: Uint8Array | Uint8ClampedArray, maxColors: number): Palette;
    applyPalette(rgba: Uint8Array | Uint8ClampedArray, palette: Palette): Uint8Array;
  };
  export default gifenc;
}
