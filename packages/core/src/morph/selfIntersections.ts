/**
 * Number of proper crossings between non-adjacent edges of an outline (a simple polygon has
 * none). Edges are bucketed in a uniform grid of about sqrt(m) x sqrt(m) cells over the
 * bounding box and only edges sharing a cell are tested, so typical outlines cost close to
 * O(m) instead of O(m^2); each pair is counted once (tested in the cell of the lowest index
 * they share). Touching at an end point or overlapping collinearly is not counted.
 */
export function countSelfIntersections(xy: ArrayLike<number>, closed: boolean): number {
  const n = xy.length / 2;
  const m = closed ? n : n - 1;
  if (m < 3) return 0;
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < n; i++) {
    minX = Math.min(minX, xy[2 * i]!);
    maxX = Math.max(maxX, xy[2 * i]!);
    minY = Math.min(minY, xy[2 * i + 1]!);
    maxY = Math.max(maxY, xy[2 * i + 1]!);
  }
  const side = Math.max(1, Math.ceil(Math.sqrt(m)));
  const cellW = (maxX - minX) / side || 1;
  const cellH = (maxY - minY) / side || 1;
  const cells = new Map<number, number[]>();
  const cellOf = (v: number, lo: number, size: number) =>
    Math.min(side - 1, Math.max(0, Math.floor((v - lo) / size)));
  for (let e = 0; e < m; e++) {
    const p = e;
    const q = e + 1 === n ? 0 : e + 1;
    const x0 = cellOf(Math.min(xy[2 * p]!, xy[2 * q]!), minX, cellW);
    const x1 = cellOf(Math.max(xy[2 * p]!, xy[2 * q]!), minX, cellW);
    const y0 = cellOf(Math.min(xy[2 * p + 1]!, xy[2 * q + 1]!), minY, cellH);
    const y1 = cellOf(Math.max(xy[2 * p + 1]!, xy[2 * q + 1]!), minY, cellH);
    for (let cx = x0; cx <= x1; cx++) {
      for (let cy = y0; cy <= y1; cy++) {
        const key = cx * side + cy;
        const list = cells.get(key);
        if (list) list.push(e);
        else cells.set(key, [e]);
      }
    }
  }
  const seen = new Set<number>();
  let count = 0;
  for (const list of cells.values()) {
    for (let a = 0; a < list.length; a++) {
      for (let b = a + 1; b < list.length; b++) {
        const e = list[a]!;
        const f = list[b]!;
        const lo = Math.min(e, f);
        const hi = Math.max(e, f);
        if (hi - lo <= 1 || (closed && lo === 0 && hi === m - 1)) continue; // adjacent edges
        const pairKey = lo * m + hi;
        if (seen.has(pairKey)) continue;
        seen.add(pairKey);
        if (segmentsCross(xy, lo, hi, n)) count++;
      }
    }
  }
  return count;
}

function orientation(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return Math.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

function segmentsCross(xy: ArrayLike<number>, e: number, f: number, n: number): boolean {
  const e1 = e + 1 === n ? 0 : e + 1;
  const f1 = f + 1 === n ? 0 : f + 1;
  const [ax, ay, bx, by] = [xy[2 * e]!, xy[2 * e + 1]!, xy[2 * e1]!, xy[2 * e1 + 1]!];
  const [cx, cy, dx, dy] = [xy[2 * f]!, xy[2 * f + 1]!, xy[2 * f1]!, xy[2 * f1 + 1]!];
  return (
    orientation(ax, ay, bx, by, cx, cy) * orientation(ax, ay, bx, by, dx, dy) < 0 &&
    orientation(cx, cy, dx, dy, ax, ay) * orientation(cx, cy, dx, dy, bx, by) < 0
  );
}
