import { simplifyPolyline } from "@animlab/core";

type Point = [number, number];

/** Points a freehand stroke keeps at most unless the user asks otherwise. */
export const DEFAULT_FREEHAND_BUDGET = 24;
/** The point budget's bounds (the freehand budget field). */
export const FREEHAND_BUDGET_RANGE = { min: 3, max: 200 } as const;

/** Options of {@link freehandOutline}. */
export interface FreehandOptions {
  /** At most this many points (≥ 3 closed, ≥ 2 open). */
  budget: number;
  /** The stroke is a closed outline (its last point joins the first). */
  closed: boolean;
  /** Points within this distance of the simplified line are dropped (scene units); default 0. */
  tolerance?: number;
}

/**
 * The outline a freehand stroke (the pointer's positions, in scene units) stands for: core's
 * simplifyPolyline (Ramer–Douglas–Peucker, greedy to a point budget) keeps at most `budget` of
 * its most significant points, in stroke order. Repeated positions (a pointer at rest) are
 * dropped first. Returns null when fewer points than an outline needs are left (3 closed, 2
 * open): a click, or a stroke that never left a line for a closed outline.
 */
export function freehandOutline(samples: readonly Point[], options: FreehandOptions): Point[] | null {
  const least = options.closed ? 3 : 2;
  const distinct: Point[] = [];
  for (const p of samples) {
    const last = distinct[distinct.length - 1];
    if (!last || last[0] !== p[0] || last[1] !== p[1]) distinct.push(p);
  }
  // A closed stroke that ends where it began would keep that point twice.
  if (options.closed && distinct.length > 1) {
    const [a, b] = [distinct[0]!, distinct[distinct.length - 1]!];
    if (a[0] === b[0] && a[1] === b[1]) distinct.pop();
  }
  if (distinct.length < least) return null;
  const flat = new Float64Array(2 * distinct.length);
  distinct.forEach((p, i) => {
    flat[2 * i] = p[0];
    flat[2 * i + 1] = p[1];
  });
  const kept = simplifyPolyline(flat, {
    closed: options.closed,
    maxPoints: Math.max(least, Math.floor(options.budget)),
    tolerance: options.tolerance ?? 0,
  });
  if (kept.length < least) return null;
  return Array.from(kept, (i) => distinct[i]!);
}
