/**
 * A 2D affine map as SVG writes it, matrix(a b c d e f):
 *
 *   x' = a x + c y + e
 *   y' = b x + d y + f
 *
 * (SVG 2 / CSS Transforms 1, "The transform attribute", section 5.1), stored flat [a, b, c, d, e, f].
 */
export type Affine2D = readonly [number, number, number, number, number, number];

/** The identity map. */
export const IDENTITY_AFFINE: Affine2D = [1, 0, 0, 1, 0, 0];

/** The map "first n, then m": m ∘ n, the product M N of the 3×3 matrices (SVG's "m n" in a transform list). */
export function composeAffine(m: Affine2D, n: Affine2D): Affine2D {
  const [a, b, c, d, e, f] = m;
  const [p, q, r, s, t, u] = n;
  return [a * p + c * q, b * p + d * q, a * r + c * s, b * r + d * s, a * t + c * u + e, b * t + d * u + f];
}

/** Maps the point (xy[offset], xy[offset + 1]) in place. */
export function applyAffine(m: Affine2D, xy: number[] | Float64Array, offset: number): void {
  const x = xy[offset]!;
  const y = xy[offset + 1]!;
  xy[offset] = m[0] * x + m[2] * y + m[4];
  xy[offset + 1] = m[1] * x + m[3] * y + m[5];
}
