import { cylinderMesh, type FfdMeshSpec, planeMesh } from "@animlab/core";
import { cells, positions } from "bunny";
import { TeapotGeometry } from "three/addons/geometries/TeapotGeometry.js";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";
import { type MeshReadOptions, type MeshVertexSet, vertexSet } from "./meshVertexSet.js";

/** The built-in models an FFD scene may name (`mesh: {type: "builtin", name}`). */
export type BuiltinMeshSpec = Extract<FfdMeshSpec, { type: "builtin" }>;

/**
 * A built-in model's vertices, the same for the studio and the CLI: the cylinder (radius 0.5,
 * height 4) and the plane (side 4) from core at the spec's resolution, the Utah teapot from
 * three.js's TeapotGeometry (size 1, 8 segments per patch), the Stanford bunny (npm `bunny`,
 * its numbers as doubles). `options.weld` welds them as it welds a file.
 *
 * The teapot's Bézier patches meet at seams whose float32 coordinates differ by rounding, so it
 * is closed by three's mergeVertices at its default tolerance 1e-4 (exact joining leaves 2177
 * of its 2592 vertices; 1e-4 leaves 2073): a fixed model, part of what "teapot" means, not a
 * policy applied to anyone's file.
 */
export function builtinMesh(spec: BuiltinMeshSpec, options: MeshReadOptions = {}): MeshVertexSet {
  switch (spec.name) {
    case "cylinder": {
      const mesh = cylinderMesh(0.5, 4, spec.resolution, spec.resolution);
      return vertexSet(mesh.positions, mesh.indices, "mesh", options, "cylinder");
    }
    case "plane": {
      const mesh = planeMesh(4, spec.resolution);
      return vertexSet(mesh.positions, mesh.indices, "mesh", options, "plane");
    }
    case "teapot": {
      const geometry = mergeVertices(
        new TeapotGeometry(1, 8).deleteAttribute("normal").deleteAttribute("uv"),
      );
      const index = geometry.getIndex()!;
      return vertexSet(
        geometry.getAttribute("position").array as ArrayLike<number>,
        index.array as ArrayLike<number>,
        "mesh",
        options,
        "teapot",
      );
    }
    case "bunny":
      return vertexSet(positions.flat(), cells.flat(), "mesh", options, "bunny");
  }
}
