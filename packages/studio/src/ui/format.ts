/**
 * Number formatting for the panels, in the studio's language (i18n/index.ts): its
 * Intl.NumberFormat's decimal separator and, for counts, its digit grouping; a true minus sign,
 * trailing zeros trimmed. Measured values have no digit grouping: they are the numbers a
 * student compares with (or copies into) their own program's output.
 */
const MINUS = "\u2212";

/**
 * The language numbers are formatted in: set once at start by i18n/index.ts (English until
 * then). Kept here rather than read from i18n, so that this module has no dependency on the
 * studio's start-up (the e2e specs format their expected numbers with it, in Node).
 */
let numberLanguage = "en";

/** Formats numbers in `language` from now on (i18n/index.ts calls it with the studio's language). */
export function setNumberLanguage(language: string): void {
  numberLanguage = language;
  decimalSeparator = undefined;
  countFormat = undefined;
}

/**
 * The language's decimal separator, from its Intl.NumberFormat ("." in both en and zh-CN). The
 * digits themselves come from toFixed / String: the exact decimal rounding the CLI's numbers use
 * too (Intl rounds the shortest decimal form, which differs on ties such as 1.005).
 */
let decimalSeparator: string | undefined;
function localized(text: string): string {
  decimalSeparator ??=
    new Intl.NumberFormat(numberLanguage).formatToParts(1.5).find((part) => part.type === "decimal")?.value ??
    ".";
  const signed = text.startsWith("-") ? MINUS + text.slice(1) : text;
  return decimalSeparator === "." ? signed : signed.replace(".", decimalSeparator);
}

/** `-0.3` -> `−0.3`; at most `decimals` decimals, no trailing zeros, never `−0`. */
export function formatNumber(value: number, decimals = 4): string {
  if (!Number.isFinite(value)) return String(value);
  const factor = 10 ** decimals;
  let rounded = Math.round(value * factor) / factor;
  if (Object.is(rounded, -0)) rounded = 0;
  return localized(String(rounded));
}

/** A fixed number of decimals (u = 0.250), with a true minus sign, never `−0.000`. */
export function formatFixed(value: number, decimals: number): string {
  let text = value.toFixed(decimals);
  if (/^-0\.?0*$/.test(text)) text = text.slice(1);
  return localized(text);
}

let countFormat: Intl.NumberFormat | undefined;
/** An integer count in the language's format (with its digit grouping: 12,345). */
export function formatCount(value: number): string {
  countFormat ??= new Intl.NumberFormat(numberLanguage, { maximumFractionDigits: 0 });
  return countFormat.format(value).replace("-", MINUS);
}

/** `(40, 120)` or `(3, 0, −2.121)`. */
export function formatPoint(point: ArrayLike<number>, decimals = 3): string {
  return `(${Array.from(point, (c) => formatNumber(c, decimals)).join(", ")})`;
}

/** P(−1): an index written with a true minus sign. */
export function formatIndex(index: number): string {
  return index < 0 ? MINUS + String(-index) : String(index);
}

/** Decimals a number box shows while it does not have focus. */
export const FIELD_DECIMALS = 3;

/**
 * A number box's text while it does not have focus: at most FIELD_DECIMALS decimals, trailing
 * zeros trimmed, an ASCII minus (the text of an <input type="number">): 345.55831 -> "345.558".
 * With focus the box shows String(value), the full precision.
 */
export function fieldText(value: number): string {
  if (!Number.isFinite(value)) return "";
  const factor = 10 ** FIELD_DECIMALS;
  const rounded = Math.round(value * factor) / factor;
  return String(Object.is(rounded, -0) ? 0 : rounded);
}
