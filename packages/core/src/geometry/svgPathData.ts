import { AnimlabInputError } from "../errors.js";
import { type Affine2D, applyAffine } from "./affine2d.js";
import { arcToCubics } from "./svgArc.js";

/**
 * SVG path data (the `d` attribute) read into absolute segments of four kinds: M (move to),
 * L (line), Q (quadratic Bézier), C (cubic Bézier) and Z (close). Every command of the SVG 2
 * grammar (SVG 2, section 9.3, "Path data") is accepted, in either case: relative commands are
 * made absolute, H and V become L, the shorthand S and T are made explicit (their first control
 * point is the reflection of the previous segment's last control point, or the current point),
 * and elliptical arcs A become cubic Béziers (svgArc.ts). Numbers follow the grammar's
 * compact forms ("M.5.5", "1e-3", flags written without separators as in "a1 1 0 011 1").
 */
export type PathCommand = "M" | "L" | "Q" | "C" | "Z";

/** One absolute segment. values: M, L [x, y]; Q [x1, y1, x, y]; C [x1, y1, x2, y2, x, y]; Z []. */
export interface PathSegment {
  command: PathCommand;
  values: number[];
}

const ARG_COUNT: Record<string, number> = { m: 2, l: 2, h: 1, v: 1, c: 6, s: 4, q: 4, t: 2, a: 7, z: 0 };

/** What the reader found where it expected something else: names the character offset. */
function refuse(at: number, text: string, allowed: string): never {
  throw new AnimlabInputError(`d at character ${at}`, text.slice(at, at + 12), allowed);
}

/**
 * The segments of SVG path data, absolute and normalised to M, L, Q, C and Z (see the module
 * comment). Throws AnimlabInputError naming the character offset for anything that is not path
 * data. Numbers too large for a double come out as ±Infinity (the caller decides; flattening
 * refuses them).
 */
export function parseSvgPathData(d: string): PathSegment[] {
  const out: PathSegment[] = [];
  const n = d.length;
  let at = 0;
  const skipSeparators = (comma: boolean) => {
    while (at < n && /[\s]/.test(d[at]!)) at++;
    if (comma && d[at] === ",") {
      at++;
      while (at < n && /[\s]/.test(d[at]!)) at++;
    }
  };
  const number = /[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;
  const readNumber = (): number => {
    number.lastIndex = at;
    const match = number.exec(d);
    if (!match) refuse(at, d, "a number");
    at = number.lastIndex;
    return Number(match[0]);
  };
  const readFlag = (): number => {
    const c = d[at];
    if (c !== "0" && c !== "1") refuse(at, d, "an arc flag, 0 or 1");
    at++;
    return c === "1" ? 1 : 0;
  };
  // Current point, subpath start, and the last control point (for S and T).
  let x = 0;
  let y = 0;
  let startX = 0;
  let startY = 0;
  let lastCubic: [number, number] | null = null;
  let lastQuad: [number, number] | null = null;
  let command = "";
  skipSeparators(false);
  if (at < n && !/[Mm]/.test(d[at]!)) refuse(at, d, "a moveto command (M or m) first");
  while (at < n) {
    const c = d[at]!;
    if (/[MmZzLlHhVvCcSsQqTtAa]/.test(c)) {
      command = c;
      at++;
    } else if (command === "" || command === "z" || command === "Z") {
      refuse(at, d, "a path command letter");
    }
    // Else: implicit repetition of the previous command (after M, of L).
    const lower = command.toLowerCase();
    const relative = command === lower;
    skipSeparators(false);
    const args: number[] = [];
    for (let k = 0; k < ARG_COUNT[lower]!; k++) {
      if (k > 0) skipSeparators(true);
      args.push(lower === "a" && (k === 3 || k === 4) ? readFlag() : readNumber());
    }
    const ox = relative ? x : 0;
    const oy = relative ? y : 0;
    let cubic: [number, number] | null = null;
    let quad: [number, number] | null = null;
    switch (lower) {
      case "m":
        x = ox + args[0]!;
        y = oy + args[1]!;
        startX = x;
        startY = y;
        out.push({ command: "M", values: [x, y] });
        // Further coordinate pairs are implicit lineto commands (SVG 2, 9.3.3).
        command = relative ? "l" : "L";
        break;
      case "z":
        out.push({ command: "Z", values: [] });
        x = startX;
        y = startY;
        break;
      case "l":
        x = ox + args[0]!;
        y = oy + args[1]!;
        out.push({ command: "L", values: [x, y] });
        break;
      case "h":
        x = ox + args[0]!;
        out.push({ command: "L", values: [x, y] });
        break;
      case "v":
        y = oy + args[0]!;
        out.push({ command: "L", values: [x, y] });
        break;
      case "c":
      case "s": {
        let x1: number;
        let y1: number;
        let i = 0;
        if (lower === "c") {
          x1 = ox + args[i++]!;
          y1 = oy + args[i++]!;
        } else {
          x1 = lastCubic ? 2 * x - lastCubic[0] : x;
          y1 = lastCubic ? 2 * y - lastCubic[1] : y;
        }
        const x2 = ox + args[i++]!;
        const y2 = oy + args[i++]!;
        x = ox + args[i++]!;
        y = oy + args[i]!;
        out.push({ command: "C", values: [x1, y1, x2, y2, x, y] });
        cubic = [x2, y2];
        break;
      }
      case "q":
      case "t": {
        let x1: number;
        let y1: number;
        if (lower === "q") {
          x1 = ox + args[0]!;
          y1 = oy + args[1]!;
          x = ox + args[2]!;
          y = oy + args[3]!;
        } else {
          x1 = lastQuad ? 2 * x - lastQuad[0] : x;
          y1 = lastQuad ? 2 * y - lastQuad[1] : y;
          x = ox + args[0]!;
          y = oy + args[1]!;
        }
        out.push({ command: "Q", values: [x1, y1, x, y] });
        quad = [x1, y1];
        break;
      }
      case "a": {
        const toX = ox + args[5]!;
        const toY = oy + args[6]!;
        for (const values of arcToCubics(x, y, args[0]!, args[1]!, args[2]!, args[3]!, args[4]!, toX, toY))
          out.push({ command: values.length === 2 ? "L" : "C", values });
        x = toX;
        y = toY;
        break;
      }
    }
    lastCubic = cubic;
    lastQuad = quad;
    skipSeparators(true);
  }
  return out;
}

/** The segments mapped by an affine transform (exact for lines and Béziers: an affine map of a Bézier is the Bézier of the mapped control points). */
export function transformPathSegments(segments: readonly PathSegment[], m: Affine2D): PathSegment[] {
  return segments.map(({ command, values }) => {
    const mapped = values.slice();
    for (let i = 0; i + 1 < mapped.length; i += 2) applyAffine(m, mapped, i);
    return { command, values: mapped };
  });
}

/** Bounds of every coordinate of the segments (end and control points): [minX, minY, maxX, maxY]. */
export function pathControlBounds(segments: readonly PathSegment[]): [number, number, number, number] {
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (const { values } of segments) {
    for (let i = 0; i + 1 < values.length; i += 2) {
      minX = Math.min(minX, values[i]!);
      maxX = Math.max(maxX, values[i]!);
      minY = Math.min(minY, values[i + 1]!);
      maxY = Math.max(maxY, values[i + 1]!);
    }
  }
  return [minX, minY, maxX, maxY];
}
