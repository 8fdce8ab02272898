/**
 * Every text a catalog module can produce, as one string: its strings, its arrays' and objects'
 * members, and each message function called with placeholder values ("0"). The catalogs'
 * functions are branch-free templates (en.ts), so the result holds every character they write
 * apart from the values themselves. The CJK font subset is made of these characters
 * (scripts/subset-cjk-font.mjs) and a test checks the subset against them.
 */
export function catalogText(value: unknown, seen: Set<unknown> = new Set()): string {
  if (typeof value === "string") return value;
  if (typeof value === "function") {
    const placeholders = Array.from({ length: value.length }, () => "0");
    return catalogText((value as (...args: string[]) => unknown)(...placeholders), seen);
  }
  if (value === null || typeof value !== "object" || seen.has(value)) return "";
  seen.add(value);
  const parts: string[] = [];
  // Only the values: a map from English texts (coreTexts) has English keys, never shown.
  for (const member of Object.values(value)) parts.push(catalogText(member, seen));
  return parts.join("\n");
}

/** The distinct characters (code points) of `text`, sorted. */
export function distinctCharacters(text: string): string[] {
  return [...new Set(Array.from(text))].sort((a, b) => a.codePointAt(0)! - b.codePointAt(0)!);
}
