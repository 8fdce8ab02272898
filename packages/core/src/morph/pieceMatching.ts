/**
 * Which item of one list turns into which of another, by their centres. The first min(m, n)
 * pairs are a one-to-one assignment minimising the sum of squared centre distances (exhaustive
 * search while there are at most 40,320 = 8! injective maps, greedy nearest pairs beyond). Each
 * item left on the longer side then pairs with the nearest centre of the shorter side when
 * `leftOver` is "nearest" (so one piece turns into several, or several into one: every item of
 * both lists is in a pair), or with −1 (nothing) when it is "alone". Pairs come sorted by
 * (from index, to index), −1 first.
 */
export function matchByCentres(
  from: readonly (readonly [number, number])[],
  to: readonly (readonly [number, number])[],
  leftOver: "nearest" | "alone" = "nearest",
): [number, number][] {
  const cost = (i: number, j: number) => (from[i]![0] - to[j]![0]) ** 2 + (from[i]![1] - to[j]![1]) ** 2;
  const swap = from.length > to.length;
  const short = swap ? to.length : from.length;
  const long = swap ? from.length : to.length;
  const c = (s: number, l: number) => (swap ? cost(l, s) : cost(s, l));
  const assigned = new Int32Array(short);
  let maps = 1;
  for (let k = 0; k < short && maps <= 40_320; k++) maps *= long - k;
  if (maps <= 40_320) {
    // Depth-first search over injective maps short -> long with a running bound.
    let best = Number.POSITIVE_INFINITY;
    const current = new Int32Array(short);
    const used = new Uint8Array(long);
    const search = (s: number, sum: number) => {
      if (sum >= best) return;
      if (s === short) {
        best = sum;
        assigned.set(current);
        return;
      }
      for (let l = 0; l < long; l++) {
        if (used[l]) continue;
        used[l] = 1;
        current[s] = l;
        search(s + 1, sum + c(s, l));
        used[l] = 0;
      }
    };
    search(0, 0);
  } else {
    const pairs: [number, number, number][] = [];
    for (let s = 0; s < short; s++) for (let l = 0; l < long; l++) pairs.push([c(s, l), s, l]);
    pairs.sort((a, b) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2]);
    const shortDone = new Uint8Array(short);
    const longDone = new Uint8Array(long);
    for (const [, s, l] of pairs) {
      if (shortDone[s] || longDone[l]) continue;
      shortDone[s] = 1;
      longDone[l] = 1;
      assigned[s] = l;
    }
  }
  const out: [number, number][] = [];
  const longTaken = new Uint8Array(long);
  for (let s = 0; s < short; s++) {
    longTaken[assigned[s]!] = 1;
    out.push(swap ? [assigned[s]!, s] : [s, assigned[s]!]);
  }
  for (let l = 0; l < long; l++) {
    if (longTaken[l]) continue;
    if (leftOver === "alone" || short === 0) {
      out.push(swap ? [l, -1] : [-1, l]);
      continue;
    }
    let nearest = 0;
    for (let s = 1; s < short; s++) if (c(s, l) < c(nearest, l)) nearest = s;
    out.push(swap ? [l, nearest] : [nearest, l]);
  }
  return out.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
}
