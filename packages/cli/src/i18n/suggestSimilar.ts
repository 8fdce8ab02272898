/**
 * The close matches of a mistyped option or command, as commander 14 suggests them
 * (lib/suggestSimilar.js, rewritten here so the CLI can say "Did you mean …" in its own
 * language; commander only offers its English sentence): the candidates at the smallest
 * optimal-string-alignment distance (Damerau–Levenshtein with adjacent transpositions), at most
 * 2 edits, with a similarity (length − distance) / length above 0.4, sorted; `--` prefixes are
 * compared without the dashes.
 */
const MAX_DISTANCE = 3;
const MIN_SIMILARITY = 0.4;

/** The optimal-string-alignment distance of a and b (MAX_DISTANCE or more when far apart). */
function editDistance(a: string, b: string): number {
  if (Math.abs(a.length - b.length) > MAX_DISTANCE) return Math.max(a.length, b.length);
  const d: number[][] = Array.from({ length: a.length + 1 }, (_, i) => [i]);
  for (let j = 0; j <= b.length; j++) d[0]![j] = j;
  for (let j = 1; j <= b.length; j++) {
    for (let i = 1; i <= a.length; i++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      let best = Math.min(d[i - 1]![j]! + 1, d[i]![j - 1]! + 1, d[i - 1]![j - 1]! + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1])
        best = Math.min(best, d[i - 2]![j - 2]! + 1);
      d[i]![j] = best;
    }
  }
  return d[a.length]![b.length]!;
}

/** The candidates closest to `word` (empty when none is close enough). */
export function suggestSimilar(word: string, candidates: readonly string[]): string[] {
  const options = word.startsWith("--");
  const strip = (name: string) => (options ? name.slice(2) : name);
  const target = strip(word);
  let similar: string[] = [];
  let bestDistance = MAX_DISTANCE;
  for (const candidate of new Set(candidates)) {
    const name = strip(candidate);
    if (name.length <= 1) continue;
    const distance = editDistance(target, name);
    const length = Math.max(target.length, name.length);
    if ((length - distance) / length <= MIN_SIMILARITY) continue;
    if (distance < bestDistance) {
      bestDistance = distance;
      similar = [name];
    } else if (distance === bestDistance) similar.push(name);
  }
  similar.sort((a, b) => a.localeCompare(b));
  return options ? similar.map((name) => `--${name}`) : similar;
}
