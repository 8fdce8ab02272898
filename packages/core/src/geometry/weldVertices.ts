import { AnimlabInputError } from "../errors.js";

/** A vertex list after weldVertices: the kept vertices, the remapped triangles and where each input vertex went. */
export interface WeldedVertices {
  /** The kept vertices, flat xyz, in the order of their first occurrence; their coordinates are the input's, bit for bit. */
  readonly positions: Float64Array;
  /** The input's triangle corners (or 0, 1, 2, … for a triangle soup) as indices of kept vertices. */
  readonly indices: Uint32Array;
  /** For every input vertex, the index of the kept vertex it became. */
  readonly map: Uint32Array;
}

/**
 * Welds the vertices of a mesh: input vertex v becomes the earliest kept vertex within Euclidean
 * distance `tolerance` of it, or is kept itself if there is none. With tolerance 0 only vertices
 * with identical coordinates are one (−0 and 0 alike): a mesh stored as a triangle soup (STL,
 * de-indexed glTF) gets back the vertices its triangles share, and no coordinate moves.
 *
 * - Kept vertices keep their own coordinates (no averaging), so welding never moves a vertex
 *   by more than `tolerance` and a kept vertex not at all.
 * - No chaining: a is kept, b within tolerance of a joins a, c within tolerance of b but not of
 *   a is kept — every vertex ends within `tolerance` of the one it joined.
 * - Triangles whose corners join are kept (their area is then 0; vertexNormals skips them).
 *
 * Candidates are found through a hash of grid cells of side 2 · tolerance (the 27 cells around
 * a vertex hold every kept vertex within 2 · tolerance, with room for the rounding of x / cell),
 * so the cost is O(count) for meshes whose vertices do not pile up in a few cells.
 */
export function weldVertices(
  positions: ArrayLike<number>,
  indices: ArrayLike<number> | null,
  tolerance: number,
): WeldedVertices {
  if (typeof tolerance !== "number" || !Number.isFinite(tolerance) || tolerance < 0)
    throw new AnimlabInputError("tolerance", tolerance, "a finite number >= 0");
  const count = positions.length / 3;
  if (!Number.isInteger(count))
    throw new AnimlabInputError(
      "positions",
      positions.length,
      "a multiple of 3 numbers (x, y, z per vertex)",
    );
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i]))
      throw new AnimlabInputError(`positions[${i}]`, positions[i], "a finite number");
  }
  const corners = indices ?? { length: count };
  for (let i = 0; indices && i < indices.length; i++) {
    const v = indices[i]!;
    if (!Number.isInteger(v) || v < 0 || v >= count)
      throw new AnimlabInputError(`indices[${i}]`, v, `a vertex index from 0 to ${count - 1}`);
  }
  const table = new CellTable(count);
  const cell = 2 * tolerance;
  const map = new Uint32Array(count);
  const kept = new Float64Array(positions.length);
  const next = new Int32Array(count).fill(-1);
  let keptCount = 0;
  for (let v = 0; v < count; v++) {
    // x + 0 turns −0 into 0, so that both fall in one cell.
    const x = positions[3 * v]! + 0;
    const y = positions[3 * v + 1]! + 0;
    const z = positions[3 * v + 2]! + 0;
    let found = -1;
    if (tolerance === 0) {
      found = table.head(x, y, z);
    } else {
      const cx = Math.floor(x / cell);
      const cy = Math.floor(y / cell);
      const cz = Math.floor(z / cell);
      for (let a = -1; a <= 1; a++)
        for (let b = -1; b <= 1; b++)
          for (let c = -1; c <= 1; c++) {
            for (let k = table.head(cx + a, cy + b, cz + c); k >= 0; k = next[k]!) {
              if (found >= 0 && k >= found) continue;
              // Compared in units of the tolerance: no overflow or underflow of the squares.
              const dx = (kept[3 * k]! - x) / tolerance;
              const dy = (kept[3 * k + 1]! - y) / tolerance;
              const dz = (kept[3 * k + 2]! - z) / tolerance;
              if (dx * dx + dy * dy + dz * dz <= 1) found = k;
            }
          }
    }
    if (found >= 0) {
      map[v] = found;
      continue;
    }
    const k = keptCount++;
    kept[3 * k] = positions[3 * v]!;
    kept[3 * k + 1] = positions[3 * v + 1]!;
    kept[3 * k + 2] = positions[3 * v + 2]!;
    map[v] = k;
    if (tolerance === 0) table.insert(x, y, z, k, next);
    else table.insert(Math.floor(x / cell), Math.floor(y / cell), Math.floor(z / cell), k, next);
  }
  const out = new Uint32Array(corners.length);
  for (let i = 0; i < out.length; i++) out[i] = map[indices ? indices[i]! : i]!;
  return { positions: kept.slice(0, 3 * keptCount), indices: out, map };
}

/**
 * Open-addressing hash table from a key of three doubles (a grid cell, or exact coordinates) to
 * the last kept vertex inserted there; earlier ones are chained through `next`.
 */
class CellTable {
  private readonly mask: number;
  private readonly keys: Float64Array;
  private readonly heads: Int32Array;
  private readonly bits = new Float64Array(3);
  private readonly words = new Uint32Array(this.bits.buffer);

  constructor(count: number) {
    let capacity = 16;
    while (capacity < 2 * count) capacity *= 2;
    this.mask = capacity - 1;
    this.keys = new Float64Array(3 * capacity);
    this.heads = new Int32Array(capacity).fill(-1);
  }

  /** The newest kept vertex in the cell (x, y, z), or -1. */
  head(x: number, y: number, z: number): number {
    const slot = this.find(x, y, z);
    return this.heads[slot]!;
  }

  insert(x: number, y: number, z: number, vertex: number, next: Int32Array): void {
    const slot = this.find(x, y, z);
    next[vertex] = this.heads[slot]!;
    this.heads[slot] = vertex;
    this.keys[3 * slot] = x;
    this.keys[3 * slot + 1] = y;
    this.keys[3 * slot + 2] = z;
  }

  /** The slot holding the key, or the empty slot where it would go (linear probing). */
  private find(x: number, y: number, z: number): number {
    this.bits[0] = x;
    this.bits[1] = y;
    this.bits[2] = z;
    let h = 0x811c9dc5;
    for (let w = 0; w < 6; w++) h = Math.imul(h ^ this.words[w]!, 0x01000193);
    h ^= h >>> 15;
    for (let slot = h & this.mask; ; slot = (slot + 1) & this.mask) {
      if (this.heads[slot] === -1) return slot;
      if (this.keys[3 * slot] === x && this.keys[3 * slot + 1] === y && this.keys[3 * slot + 2] === z)
        return slot;
    }
  }
}
