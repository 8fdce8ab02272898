import { AnimlabInputError } from "../errors.js";
import { type NumberTable, tableBlock } from "./numberTable.js";
import { pointsFromRows } from "./pointRows.js";

/**
 * A student's morph output as frames (flat xy each): blocks separated by blank lines are frames;
 * without blank lines the rows are cut into frames of `pointCount` points (or of
 * `pointCount − 1`, the guide's loop that skips a point, when only that divides the rows).
 */
export function morphFramesFromTable(
  table: NumberTable,
  pointCount: number,
  source = "input",
): Float64Array[] {
  if (table.rows.length === 0) throw new AnimlabInputError(source, "", "at least one frame of x y lines");
  if (table.blockStarts.length > 1) {
    return table.blockStarts.map((start, b) =>
      pointsFromRows(tableBlock(table, b), 2, source, table.lines.slice(start)),
    );
  }
  const rows = table.rows;
  const size = [pointCount, pointCount - 1].find((k) => k > 0 && rows.length % k === 0);
  if (size === undefined) {
    throw new AnimlabInputError(
      source,
      `${rows.length} lines`,
      `frames separated by blank lines, or a multiple of the ${pointCount} points of a shape`,
    );
  }
  const frames: Float64Array[] = [];
  for (let start = 0; start < rows.length; start += size) {
    frames.push(pointsFromRows(rows.slice(start, start + size), 2, source, table.lines.slice(start)));
  }
  return frames;
}
