import { AnimlabInputError } from "../errors.js";

/**
 * Numbers as a student's program prints them: one row per line, the columns separated by
 * spaces, tabs, commas or semicolons (`printf("%f %f\n", x, y)`, a CSV file), blocks separated
 * by blank lines. `#` and `//` start a comment to the end of the line. A first line that holds
 * words and no numbers (a CSV header such as `x,y`) is skipped; any other word is an error that
 * names its line.
 */
export interface NumberTable {
  /** The rows, each one line's numbers. */
  rows: number[][];
  /** 1-based line number of each row in the text. */
  lines: number[];
  /** Index in `rows` of the first row of each block (blocks are separated by blank lines). */
  blockStarts: number[];
}

const SEPARATORS = /[\s,;]+/;

/**
 * A token as a number: JavaScript's Number() plus what C's printf writes for the non-finite
 * values ("nan", "-nan", "inf", "-inf", any case), so a program's NaN is a mismatch, not a
 * parse error.
 */
const NAN_TOKEN = /^[+-]?nan(\(.*\))?$/i;

function parseNumber(token: string): number {
  if (NAN_TOKEN.test(token)) return Number.NaN;
  if (/^[+-]?inf(inity)?$/i.test(token))
    return token.startsWith("-") ? Number.NEGATIVE_INFINITY : Number.POSITIVE_INFINITY;
  return Number(token);
}

/** Parses `text` (see {@link NumberTable}); `source` names the file in error messages. */
export function parseNumberTable(text: string, source = "input"): NumberTable {
  const rows: number[][] = [];
  const lines: number[] = [];
  const blockStarts: number[] = [];
  let blank = true;
  let sawContent = false;
  const all = text.split(/\r?\n/);
  for (let l = 0; l < all.length; l++) {
    let line = all[l]!;
    const hash = line.indexOf("#");
    if (hash >= 0) line = line.slice(0, hash);
    const slashes = line.indexOf("//");
    if (slashes >= 0) line = line.slice(0, slashes);
    const tokens = line
      .trim()
      .split(SEPARATORS)
      .filter((token) => token !== "");
    if (tokens.length === 0) {
      blank = true;
      continue;
    }
    const numbers = tokens.map(parseNumber);
    const bad = numbers.findIndex((value, k) => Number.isNaN(value) && !NAN_TOKEN.test(tokens[k]!));
    if (bad >= 0) {
      const header =
        !sawContent &&
        tokens.every((token) => Number.isNaN(Number(token)) && !/^[+-]?(nan|inf)/i.test(token));
      sawContent = true;
      if (header) continue;
      throw new AnimlabInputError(
        `${source} line ${l + 1}`,
        tokens[bad],
        "numbers separated by spaces, tabs, commas or semicolons",
      );
    }
    sawContent = true;
    if (blank) blockStarts.push(rows.length);
    blank = false;
    rows.push(numbers);
    lines.push(l + 1);
  }
  return { rows, lines, blockStarts };
}

/** The rows of block `b` of a table. */
export function tableBlock(table: NumberTable, b: number): number[][] {
  const start = table.blockStarts[b]!;
  const end = b + 1 < table.blockStarts.length ? table.blockStarts[b + 1]! : table.rows.length;
  return table.rows.slice(start, end);
}

/** True when the text is JSON (its first character other than white space is `[` or `{`). */
export function looksLikeJson(text: string): boolean {
  const first = text.trimStart()[0];
  return first === "[" || first === "{";
}
