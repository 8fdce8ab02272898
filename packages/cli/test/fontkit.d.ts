/** The part of fontkit 2.0.4 (devDependency, no types of its own) the font tests call. */
declare module "fontkit" {
  interface Font {
    familyName: string;
    postscriptName: string;
    /** Every code point the font's cmap maps to a glyph. */
    characterSet: number[];
    hasGlyphForCodePoint(codePoint: number): boolean;
  }
  export function openSync(path: string): Font;
}
