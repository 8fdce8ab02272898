import { AnimlabInputError } from "../errors.js";
import { type Affine2D, composeAffine, IDENTITY_AFFINE } from "./affine2d.js";

/** Allowed argument counts of each transform function (CSS Transforms 1, 5.1: the SVG transform attribute). */
const ARGUMENT_COUNTS: Record<string, readonly number[]> = {
  matrix: [6],
  translate: [1, 2],
  scale: [1, 2],
  rotate: [1, 3],
  skewX: [1],
  skewY: [1],
};

const DEGREES = Math.PI / 180;

/** The map of one transform function; angles in degrees, as SVG writes them. */
function transformFunction(name: string, v: readonly number[]): Affine2D {
  switch (name) {
    case "matrix":
      return [v[0]!, v[1]!, v[2]!, v[3]!, v[4]!, v[5]!];
    case "translate":
      return [1, 0, 0, 1, v[0]!, v[1] ?? 0];
    case "scale":
      return [v[0]!, 0, 0, v[1] ?? v[0]!, 0, 0];
    case "rotate": {
      const cos = Math.cos(v[0]! * DEGREES);
      const sin = Math.sin(v[0]! * DEGREES);
      const rotation: Affine2D = [cos, sin, -sin, cos, 0, 0];
      if (v.length === 1) return rotation;
      // rotate(a, cx, cy) = translate(cx, cy) rotate(a) translate(-cx, -cy).
      const [cx, cy] = [v[1]!, v[2]!];
      return composeAffine(composeAffine([1, 0, 0, 1, cx, cy], rotation), [1, 0, 0, 1, -cx, -cy]);
    }
    case "skewX":
      return [1, 0, Math.tan(v[0]! * DEGREES), 1, 0, 0];
    default: // skewY
      return [1, Math.tan(v[0]! * DEGREES), 0, 1, 0, 0];
  }
}

/**
 * The affine map of an SVG transform list, e.g. "translate(10 20) rotate(45)": the product of
 * its functions from left to right, so the rightmost applies first (CSS Transforms 1, 5.1).
 * An empty list is the identity. Throws AnimlabInputError (field `transform`) for anything else:
 * an unknown function, a wrong argument count, or an argument that is not a finite number.
 */
export function parseSvgTransform(text: string): Affine2D {
  const item = /\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*,?/y;
  let m = IDENTITY_AFFINE;
  let at = 0;
  const trimmed = text.trim();
  while (at < trimmed.length) {
    item.lastIndex = at;
    const match = item.exec(trimmed);
    if (!match)
      throw new AnimlabInputError(
        "transform",
        text,
        "a list of matrix, translate, scale, rotate, skewX, skewY",
      );
    const name = match[1]!;
    const inner = match[2]!.trim();
    const args = inner === "" ? [] : inner.split(/[\s,]+/).map(Number);
    if (!ARGUMENT_COUNTS[name]!.includes(args.length) || args.some((v) => !Number.isFinite(v)))
      throw new AnimlabInputError(
        `transform ${name}(${inner})`,
        text,
        `${ARGUMENT_COUNTS[name]!.join(" or ")} finite numbers`,
      );
    m = composeAffine(m, transformFunction(name, args));
    at = item.lastIndex;
  }
  return m;
}
