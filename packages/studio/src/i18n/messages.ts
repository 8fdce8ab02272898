/**
 * The shape a translated catalog must have: the same keys as the English one, nested the same
 * way, every leaf a string. The zh-CN modules are typed `Messages<typeof en>`, so a missing or
 * an extra key is a type error.
 */
export type Messages<T> = { readonly [K in keyof T]: T[K] extends string ? string : Messages<T[K]> };

/** "control point" -> "Control point": a glossary term at the start of an English label. */
export function capitalized(term: string): string {
  return term.charAt(0).toUpperCase() + term.slice(1);
}
