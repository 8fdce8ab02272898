import { cylinderMesh, type FfdMeshSpec, planeMesh, type TriangleMesh } from "@animlab/core";
import { cells, positions } from "bunny";
import type { BufferGeometry } from "three";
import { TeapotGeometry } from "three/addons/geometries/TeapotGeometry.js";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";
import { meshStore } from "./meshStore.js";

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

/** What identifies the mesh `spec` names now: the spec, and for a file the hash of its content. */
export function ffdMeshKey(spec: FfdMeshSpec): string {
  const key = JSON.stringify(spec);
  return spec.type === "file" ? `${key}#${meshStore.resolved(spec.path)?.hash ?? "missing"}` : key;
}

/**
 * The mesh an FFD scene names, built as the CLI builds it (packages/cli/src/meshes.ts): the
 * cylinder and plane from core, the Utah teapot from three.js, the Stanford bunny (npm `bunny`),
 * or a mesh file imported in this browser (meshStore: the lab loads it from IndexedDB first;
 * one not loaded throws, naming mesh.path).
 */
export function ffdMesh(spec: FfdMeshSpec): TriangleMesh {
  if (spec.type === "file") {
    const file = meshStore.resolved(spec.path);
    if (!file)
      throw new Error(
        `mesh.path: "${spec.path}" is not in this browser's mesh store; open the file with "Open mesh…"`,
      );
    return file.mesh;
  }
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
