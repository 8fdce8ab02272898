/**
 * The shape a translated catalog must have: the same keys as the English one, nested the same
 * way, every leaf a string. The zh-CN modules are typed `Messages<typeof en>`, so a missing or
 * an extra key is a type error.
 */
export type Messages<T> = { readonly [K in keyof T]: T[K] extends string ? string : Messages<T[K]> };
