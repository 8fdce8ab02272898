/**
 * Axis-aligned bounds of flat xyz positions, as [x0, y0, z0, x1, y1, z1] (minima then maxima),
 * grown range by range: the bounds of two ranges grown into one array are the bounds of their
 * union, so each thread (or each kernel call) bounds its own range.
 */

/** The bounds of nothing: +∞ minima and −∞ maxima (ready to be grown). */
export function emptyBounds(out = new Float64Array(6)): Float64Array {
  out.fill(Number.POSITIVE_INFINITY, 0, 3);
  out.fill(Number.NEGATIVE_INFINITY, 3, 6);
  return out;
}

/**
 * Grows `bounds` by the vertices [first, last) of flat xyz `positions`: one pass, no
 * allocation; a value replaces a minimum only when it is smaller (v < min), a maximum only when
 * it is larger.
 */
export function growBounds(
  positions: ArrayLike<number>,
  first: number,
  last: number,
  bounds: Float64Array,
): Float64Array {
  let x0 = bounds[0]!;
  let y0 = bounds[1]!;
  let z0 = bounds[2]!;
  let x1 = bounds[3]!;
  let y1 = bounds[4]!;
  let z1 = bounds[5]!;
  for (let o = 3 * first, end = 3 * last; o < end; o += 3) {
    const x = positions[o]!;
    const y = positions[o + 1]!;
    const z = positions[o + 2]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
    if (z < z0) z0 = z;
    if (z > z1) z1 = z;
  }
  bounds[0] = x0;
  bounds[1] = y0;
  bounds[2] = z0;
  bounds[3] = x1;
  bounds[4] = y1;
  bounds[5] = z1;
  return bounds;
}
