/**
 * A safe file name stem from a scene title: lower case, letters and digits of any script kept,
 * every other run of characters turned into one hyphen, at most 80 characters.
 * "Cardinal spline (tau = 0.5)" -> "cardinal-spline-tau-0-5"; an empty result -> "scene".
 */
export function fileStem(title: string): string {
  const stem = title
    .normalize("NFKC")
    .toLowerCase()
    .replace(/[^\p{L}\p{N}]+/gu, "-")
    .replace(/^-+|-+$/g, "")
    .slice(0, 80)
    .replace(/-+$/, "");
  return stem || "scene";
}
