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
    for (const o of [a, b, c]) {
      out[o] = out[o]! + nx;
      out[o + 1] = out[o + 1]! + ny;
      out[o + 2] = out[o + 2]! + nz;
    }
  }
  for (let o = 0; o < out.length; o += 3) {
    const length = Math.hypot(out[o]!, out[o + 1]!, out[o + 2]!);
    if (length > 0) {
      out[o] = out[o]! / length;
      out[o + 1] = out[o + 1]! / length;
      out[o + 2] = out[o + 2]! / length;
    }
  }
  return out;
}
