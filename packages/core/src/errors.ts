/**
 * Errors raised by @animlab/core for input it cannot accept.
 *
 * Every error names the offending field (a dotted path such as `path.points[3][1]` or a
 * function argument such as `tension`), the value it received and what is allowed, so that a
 * message shown to a user or printed by the CLI says exactly what to fix.
 */
export class AnimlabInputError extends Error {
  override readonly name = "AnimlabInputError";
  /** Dotted path or argument name of the bad input. */
  readonly field: string;
  /** The value that was rejected (as received). */
  readonly value: unknown;
  /** A short statement of what is allowed. */
  readonly allowed: string;
  /**
   * The field as a structured path (names and indices, e.g. ["keys", 3] or ["path", "points",
   * 3, 1]) for code that maps the error onto its own data (the scene schema puts it under its
   * own path); [field] when the thrower gave none. Never parsed from the message.
   */
  readonly path: readonly (string | number)[];

  constructor(field: string, value: unknown, allowed: string, path?: readonly (string | number)[]) {
    super(`${field} must be ${allowed}; got ${describeValue(value)}`);
    this.field = field;
    this.value = value;
    this.allowed = allowed;
    this.path = path ?? [field];
  }
}

/** A compact, safe rendering of a value for an error message (never longer than ~80 chars). */
export function describeValue(value: unknown): string {
  if (typeof value === "number") {
    if (Number.isNaN(value)) return "NaN";
    if (!Number.isFinite(value)) return value > 0 ? "Infinity" : "-Infinity";
    return String(value);
  }
  if (typeof value === "string") {
    const clipped = value.length > 60 ? `${value.slice(0, 57)}...` : value;
    return JSON.stringify(clipped);
  }
  if (value === undefined) return "undefined";
  if (value === null) return "null";
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (ArrayBuffer.isView(value)) return `a typed array of length ${(value as Float64Array).length}`;
  if (typeof value === "object") return "an object";
  return String(value);
}

/** Throws unless `value` is a finite number in [min, max]. */
export function requireNumberInRange(field: string, value: unknown, min: number, max: number): number {
  if (typeof value !== "number" || !Number.isFinite(value) || value < min || value > max) {
    throw new AnimlabInputError(field, value, `a finite number in [${min}, ${max}]`);
  }
  return value;
}

/** Throws unless `value` is an integer in [min, max]. */
export function requireIntegerInRange(field: string, value: unknown, min: number, max: number): number {
  if (typeof value !== "number" || !Number.isInteger(value) || value < min || value > max) {
    throw new AnimlabInputError(field, value, `an integer in [${min}, ${max}]`);
  }
  return value;
}
