import { t } from "../i18n/index.js";

/**
 * The FFD lab's counts with their plurals (ffd:counts, `_one`/`_other`): "1 triangle",
 * "1839 vertices", "27 control points". The number is written as is (no digit grouping): it is
 * the count a student compares with their own program's output.
 */

/** "1839 vertices", "1 vertex". */
export function vertexCount(count: number): string {
  return t("ffd:counts.vertices", { count });
}

/** "12 triangles", "1 triangle". */
export function triangleCount(count: number): string {
  return t("ffd:counts.triangles", { count });
}

/** "27 control points". */
export function controlPointCount(count: number): string {
  return t("ffd:counts.controlPoints", { count });
}
