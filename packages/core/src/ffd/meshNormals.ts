/**
 * Vertex normals of a triangle mesh: the sum of the (unnormalised) face normals
 * (b - a) x (c - a) of the triangles around each vertex, normalised — area-weighted, as
 * three.js's computeVertexNormals. Vertices with no area around them get (0, 0, 0). Used to
 * re-light a deformed mesh.
 */
export function vertexNormals(
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
  out = new Float32Array(positions.length),
): Float32Array {
  out.fill(0);
  for (let f = 0; f + 2 < indices.length; f += 3) {
    const a = indices[f]! * 3;
    const b = indices[f + 1]! * 3;
    const c = indices[f + 2]! * 3;
    const ux = positions[b]! - positions[a]!;
    const uy = positions[b + 1]! - positions[a + 1]!;
    const uz = positions[b + 2]! - positions[a + 2]!;
    const vx = positions[c]! - positions[a]!;
    const vy = positions[c + 1]! - positions[a + 1]!;
    const vz = positions[c + 2]! - positions[a + 2]!;
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    // Written out for the three corners (no array per triangle: this runs every frame).
    out[a] = out[a]! + nx;
    out[a + 1] = out[a + 1]! + ny;
    out[a + 2] = out[a + 2]! + nz;
    out[b] = out[b]! + nx;
    out[b + 1] = out[b + 1]! + ny;
    out[b + 2] = out[b + 2]! + nz;
    out[c] = out[c]! + nx;
    out[c + 1] = out[c + 1]! + ny;
    out[c + 2] = out[c + 2]! + nz;
  }
  for (let o = 0; o < out.length; o += 3) {
    const x = out[o]!;
    const y = out[o + 1]!;
    const z = out[o + 2]!;
    const squared = x * x + y * y + z * z;
    if (squared > 0) {
      const inverse = 1 / Math.sqrt(squared);
      out[o] = x * inverse;
      out[o + 1] = y * inverse;
      out[o + 2] = z * inverse;
    }
  }
  return out;
}
