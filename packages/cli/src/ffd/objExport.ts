import { BufferAttribute, BufferGeometry, Mesh } from "three";
import { OBJExporter } from "three/addons/exporters/OBJExporter.js";

/**
 * A deformed mesh as Wavefront OBJ text, written by three.js's OBJExporter: `v` lines, `vn`
 * normals, and `f a//a b//b c//c` triangles (1-based). The positions are given to three.js as
 * float64 (a Float64Array attribute) and the mesh has the identity transform, so each
 * coordinate is printed as JavaScript's shortest round-trip decimal of core's float64 value:
 * parsing the file back (Number) gives exactly the computed vertices.
 */
export function meshToObj(
  positions: Float64Array,
  normals: Float32Array,
  indices: Uint32Array,
  name: string,
): string {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(positions, 3));
  geometry.setAttribute("normal", new BufferAttribute(normals, 3));
  geometry.setIndex(new BufferAttribute(indices, 1));
  const mesh = new Mesh(geometry);
  mesh.name = objName(name);
  mesh.updateMatrixWorld(true);
  const header = `# animlab FFD export: ${objName(name)}\n# ${positions.length / 3} vertices, ${indices.length / 3} triangles\n`;
  return header + new OBJExporter().parse(mesh);
}

/** An OBJ object name: one line, no control characters. */
function objName(name: string): string {
  const printable = Array.from(name, (c) => (c.charCodeAt(0) < 32 || c.charCodeAt(0) === 127 ? " " : c));
  return printable.join("").trim() || "ffd";
}
