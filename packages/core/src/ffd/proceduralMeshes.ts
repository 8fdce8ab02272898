import { requireIntegerInRange } from "../errors.js";

/** An indexed triangle mesh: flat positions (xyz) and triangle indices. */
export interface TriangleMesh {
  positions: Float32Array;
  indices: Uint32Array;
}

/**
 * A closed cylinder along +y (radius r, height h, base at y = 0), with `rings` rings of
 * `segments` vertices up its side and a centre vertex on each cap: finely tessellated for
 * bending and twisting demos. Triangles wind counter-clockwise seen from outside.
 */
export function cylinderMesh(radius = 0.5, height = 4, segments = 48, rings = 64): TriangleMesh {
  requireIntegerInRange("segments", segments, 3, 4096);
  requireIntegerInRange("rings", rings, 1, 4096);
  const positions: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= rings; r++) {
    const y = (height * r) / rings;
    for (let s = 0; s < segments; s++) {
      const a = (2 * Math.PI * s) / segments;
      positions.push(radius * Math.cos(a), y, radius * Math.sin(a));
    }
  }
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * segments + s;
      const b = r * segments + ((s + 1) % segments);
      const c = a + segments;
      const d = b + segments;
      indices.push(a, c, b, b, c, d);
    }
  }
  const bottom = positions.length / 3;
  positions.push(0, 0, 0);
  const top = bottom + 1;
  positions.push(0, height, 0);
  for (let s = 0; s < segments; s++) {
    const next = (s + 1) % segments;
    indices.push(bottom, s, next);
    indices.push(top, rings * segments + next, rings * segments + s);
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}

/** A square grid in the x-z plane (y = 0), `divisions` cells a side, centred on the origin. */
export function planeMesh(size = 4, divisions = 64): TriangleMesh {
  requireIntegerInRange("divisions", divisions, 1, 4096);
  const positions: number[] = [];
  const indices: number[] = [];
  for (let i = 0; i <= divisions; i++) {
    for (let j = 0; j <= divisions; j++)
      positions.push(size * (j / divisions - 0.5), 0, size * (i / divisions - 0.5));
  }
  const row = divisions + 1;
  for (let i = 0; i < divisions; i++) {
    for (let j = 0; j < divisions; j++) {
      const a = i * row + j;
      indices.push(a, a + row, a + 1, a + 1, a + row, a + row + 1);
    }
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}
