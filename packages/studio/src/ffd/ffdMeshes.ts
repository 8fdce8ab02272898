import { cylinderMesh, type FfdMeshSpec, planeMesh, type TriangleMesh } from "@animlab/core";
import { cells, positions } from "bunny";
import type { BufferGeometry } from "three";
import { TeapotGeometry } from "three/addons/geometries/TeapotGeometry.js";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";

/** An indexed triangle mesh from a three.js geometry (positions welded where they coincide), as the CLI. */
function fromGeometry(geometry: BufferGeometry): TriangleMesh {
  const welded = mergeVertices(geometry.deleteAttribute("normal").deleteAttribute("uv"));
  const position = welded.getAttribute("position");
  const index = welded.getIndex();
  return {
    positions: Float32Array.from(position.array as ArrayLike<number>),
    indices: index
      ? Uint32Array.from(index.array as ArrayLike<number>)
      : Uint32Array.from({ length: position.count }, (_, i) => i),
  };
}

/**
 * The mesh an FFD scene names, built as the CLI builds it (packages/cli/src/meshes.ts): the
 * cylinder and plane from core, the Utah teapot from three.js, the Stanford bunny (npm `bunny`).
 * The studio cannot read a scene's mesh file (`mesh.type: "file"`): that throws.
 */
export function ffdMesh(spec: FfdMeshSpec): TriangleMesh {
  if (spec.type === "file")
    throw new Error(`mesh.path: the studio cannot read mesh files ("${spec.path}"); use animlab render`);
  switch (spec.name) {
    case "cylinder":
      return cylinderMesh(0.5, 4, spec.resolution, spec.resolution);
    case "plane":
      return planeMesh(4, spec.resolution);
    case "teapot":
      return fromGeometry(new TeapotGeometry(1, 8));
    case "bunny":
      return { positions: Float32Array.from(positions.flat()), indices: Uint32Array.from(cells.flat()) };
  }
}
