import { AnimlabInputError } from "../errors.js";

/**
 * The points of a student's output rows: each row is `dim` coordinates, or `dim + 1` numbers whose
 * first is a running index (0, 1, 2, … or 1, 2, 3, …, as `printf("%d %f %f\n", i, x, y)` prints
 * it), which is dropped. Flat coordinates, `dim` per point.
 */
export function pointsFromRows(
  rows: readonly (readonly number[])[],
  dim: number,
  source = "input",
  lines?: readonly number[],
): Float64Array {
  const indexed =
    rows.length > 0 && rows.every((row, i) => row.length === dim + 1 && isRunningIndex(rows, i));
  const out = new Float64Array(rows.length * dim);
  rows.forEach((row, i) => {
    const offset = indexed ? 1 : 0;
    if (row.length !== dim + offset) {
      throw new AnimlabInputError(
        `${source} line ${lines?.[i] ?? i + 1}`,
        row.join(" "),
        `${dim} coordinates per line (or a running index and ${dim} coordinates)`,
      );
    }
    for (let axis = 0; axis < dim; axis++) out[i * dim + axis] = row[offset + axis]!;
  });
  return out;
}

function isRunningIndex(rows: readonly (readonly number[])[], i: number): boolean {
  const start = rows[0]![0]!;
  return (start === 0 || start === 1) && rows[i]![0] === start + i;
}

/** Nested [x, y(, z)] arrays of flat coordinates (for JSON and overlays). */
export function nestedPoints(flat: ArrayLike<number>, dim: number): number[][] {
  const out: number[][] = [];
  for (let i = 0; i + dim <= flat.length; i += dim)
    out.push(Array.from({ length: dim }, (_, a) => flat[i + a]!));
  return out;
}
