import { orientRing, type PathRing } from "./pathRings.js";
import { signedArea } from "./polygon.js";

/** A filled piece of a shape: one outer outline and the holes cut out of it (none for an open path). */
export interface PathPiece {
  outer: PathRing;
  holes: PathRing[];
}

/** Whether (x, y) lies inside the closed ring, by the even-odd crossing rule (a ray towards +x). */
export function ringContains(ring: PathRing, x: number, y: number): boolean {
  const { xy } = ring;
  const n = xy.length / 2;
  let inside = false;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = xy[2 * i]!;
    const yi = xy[2 * i + 1]!;
    const xj = xy[2 * j]!;
    const yj = xy[2 * j + 1]!;
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/**
 * The subpaths of one shape grouped into pieces, as the even-odd and nonzero fill rules agree on
 * for nested outlines: closed rings taken from the largest |area| down, each placed in the
 * smallest ring already seen that contains its first point; inside nothing, or inside a hole,
 * it is a new piece's outer outline (an island), inside an outer outline it is that piece's
 * hole. Outer outlines are turned counter-clockwise (positive shoelace area), holes clockwise,
 * so the pieces fill the same region under the nonzero rule. An open subpath is a piece of its
 * own. Pieces come in document order of their outer outlines.
 */
export function pathPieces(rings: readonly PathRing[]): PathPiece[] {
  const closed = rings
    .map((ring, index) => ({ ring, index, area: Math.abs(signedArea(ring.xy, true)) }))
    .filter(({ ring }) => ring.closed)
    .sort((a, b) => b.area - a.area || a.index - b.index);
  // role[k]: for closed[k], the index in `closed` of its piece's outer ring (itself when outer).
  const outerOf: number[] = [];
  const isHole: boolean[] = [];
  for (let k = 0; k < closed.length; k++) {
    const { xy } = closed[k]!.ring;
    let parent = -1;
    for (let p = k - 1; p >= 0; p--) {
      if (ringContains(closed[p]!.ring, xy[0]!, xy[1]!)) {
        parent = p;
        break;
      }
    }
    const hole = parent >= 0 && !isHole[parent];
    isHole.push(hole);
    outerOf.push(hole ? parent : k);
  }
  const pieces = new Map<number, { piece: PathPiece; order: number }>();
  for (let k = 0; k < closed.length; k++) {
    if (isHole[k]) continue;
    pieces.set(k, {
      piece: { outer: orientRing(closed[k]!.ring, true), holes: [] },
      order: closed[k]!.index,
    });
  }
  for (let k = 0; k < closed.length; k++)
    if (isHole[k]) pieces.get(outerOf[k]!)!.piece.holes.push(orientRing(closed[k]!.ring, false));
  const ordered = [...pieces.values()];
  rings.forEach((ring, index) => {
    if (!ring.closed) ordered.push({ piece: { outer: ring, holes: [] }, order: index });
  });
  return ordered.sort((a, b) => a.order - b.order).map((entry) => entry.piece);
}
