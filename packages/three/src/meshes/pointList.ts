import { failMeshFile as fail } from "./meshFileError.js";
import type { PointListFormat } from "./meshFileFormat.js";

/**
 * Point lists an FFD scene can deform instead of a mesh (no faces): a JSON file, either an array
 * of [x, y, z] or { "points": [[x, y, z], ...] }, or a CSV file with one point per line,
 * `x,y,z`, an optional header line of names (e.g. `x,y,z`), blank lines and `#` comments
 * skipped. Numbers are read as JavaScript reads them (correctly rounded doubles), so a point
 * comes back out of `animlab sample` with every digit it went in with. Problems are one line
 * naming the file and the line or entry at fault.
 */

/** The points of a point list's text, flat xyz; problems throw a MeshFileError naming `file`. */
export function readPointList(text: string, format: PointListFormat, file: string): Float64Array {
  const points = format === "json" ? jsonPoints(text, file) : csvPoints(text, file);
  if (points.length === 0) fail(file, "no points in the point list");
  return points;
}

function jsonPoints(text: string, file: string): Float64Array {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    return fail(file, `not valid JSON: ${(error as Error).message}`);
  }
  const field = Array.isArray(value) ? "" : "points";
  const list = Array.isArray(value) ? value : (value as { points?: unknown } | null)?.points;
  if (!Array.isArray(list))
    return fail(file, 'a point list is an array of [x, y, z] or { "points": [[x, y, z], ...] }');
  const out = new Float64Array(3 * list.length);
  list.forEach((point: unknown, i) => {
    const where = `${field}[${i}]`;
    if (!Array.isArray(point) || point.length !== 3)
      fail(file, `${where} must be a point [x, y, z]; got ${JSON.stringify(point)?.slice(0, 40)}`);
    for (let a = 0; a < 3; a++) {
      const c = (point as unknown[])[a];
      if (typeof c !== "number" || !Number.isFinite(c))
        fail(file, `${where}[${a}] must be a finite number; got ${JSON.stringify(c)?.slice(0, 20)}`);
      out[3 * i + a] = c as number;
    }
  });
  return out;
}

function csvPoints(text: string, file: string): Float64Array {
  const out: number[] = [];
  const lines = text.split(/\r?\n/);
  let header = true;
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n]!.trim();
    if (line === "" || line.startsWith("#")) continue;
    const fields = line.split(",").map((field) => field.trim());
    const numbers = fields.map((field) => (field === "" ? Number.NaN : Number(field)));
    // The first data line may be a header of names (none of its fields a number).
    if (header && numbers.every((x) => Number.isNaN(x))) {
      header = false;
      continue;
    }
    header = false;
    if (fields.length !== 3)
      fail(file, `line ${n + 1}: ${fields.length} values; a point is x,y,z (3 values)`);
    for (let a = 0; a < 3; a++) {
      if (!Number.isFinite(numbers[a]))
        fail(file, `line ${n + 1}: "${fields[a]!.slice(0, 20)}" is not a finite number`);
      out.push(numbers[a]!);
    }
  }
  return Float64Array.from(out);
}
