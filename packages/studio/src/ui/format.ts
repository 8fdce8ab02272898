/** Number formatting for the panels: a true minus sign, trailing zeros trimmed. */

const MINUS = "\u2212";

/** `-0.3` -> `−0.3`; at most `decimals` decimals, no trailing zeros, never `−0`. */
export function formatNumber(value: number, decimals = 4): string {
  if (!Number.isFinite(value)) return String(value);
  const factor = 10 ** decimals;
  let rounded = Math.round(value * factor) / factor;
  if (Object.is(rounded, -0)) rounded = 0;
  const text = String(rounded);
  return text.startsWith("-") ? MINUS + text.slice(1) : text;
}

/** A fixed number of decimals (u = 0.250), with a true minus sign. */
export function formatFixed(value: number, decimals: number): string {
  let text = value.toFixed(decimals);
  if (/^-0\.?0*$/.test(text)) text = text.slice(1);
  return text.startsWith("-") ? MINUS + text.slice(1) : text;
}

/** `(40, 120)` or `(3, 0, −2.121)`. */
export function formatPoint(point: ArrayLike<number>, decimals = 3): string {
  return `(${Array.from(point, (c) => formatNumber(c, decimals)).join(", ")})`;
}

/** P(−1): an index written with a true minus sign. */
export function formatIndex(index: number): string {
  return index < 0 ? MINUS + String(-index) : String(index);
}
