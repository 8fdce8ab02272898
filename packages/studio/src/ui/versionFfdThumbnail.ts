import {
  drawingToSvg,
  ffdDrawing,
  LatticeAnimation,
  meshWireTrails,
  parseSceneOfKind,
  type TriangleMesh,
} from "@animlab/core";
import { builtinMesh, toTriangleMesh } from "@animlab/three";
import { resolveMeshFile } from "../state/meshFileResolver.js";

/**
 * The Versions… panel's picture of an FFD version: core's 2D line drawing of the scene
 * (render/ffdDrawing.ts, the same drawing `animlab render ffd.json -o x.svg` and `animlab
 * figures` make): the mesh's wire deformed by the lattice at t = 0 (core's LatticeAnimation and
 * FreeFormDeformation), the lattice lines and control points on top (unless the scene hides the
 * lattice), seen from the scene's camera, in its background and lattice colours. Fetched with
 * the first FFD version shown (versionsPanel.ts), so the shell does not carry the FFD code.
 *
 * The mesh is a built-in model, from @animlab/three's builtinMesh as the FFD lab (ffd/ffdMeshes.ts)
 * and the CLI read it, or a mesh file imported in this browser, read from the FFD lab's mesh
 * store (state/meshFileResolver.ts: the lab registers it when built; the panel lists the open
 * lab's versions, so FFD versions show while the FFD lab is open). A file this browser does not
 * have gives no picture.
 */

/** The picture's size in pixels: twice the panel's 96 × 64 px box, so its lines stay crisp. */
export const FFD_THUMBNAIL_SIZE = { width: 192, height: 128 } as const;

/**
 * The SVG of an FFD version (`sceneText`, the stored scene JSON), or null when its mesh is a file
 * this browser does not have (see above). A scene core refuses throws.
 */
export async function ffdThumbnailSvg(sceneText: string): Promise<string | null> {
  const scene = parseSceneOfKind(JSON.parse(sceneText), "ffd");
  const mesh: TriangleMesh | null =
    scene.mesh.type === "builtin"
      ? toTriangleMesh(builtinMesh(scene.mesh), scene.mesh.name)
      : await resolveMeshFile(scene.mesh.path);
  if (!mesh) return null;
  const animation = new LatticeAnimation(scene, mesh.positions);
  animation.setTime(0);
  const binding = animation.ffd.bind(mesh.positions);
  const positions = animation.ffd.deform(binding, new Float64Array(mesh.positions.length));
  const drawing = ffdDrawing({
    divisions: scene.lattice.divisions,
    controlPoints: Float64Array.from(animation.ffd.controlPoints),
    positions,
    wire: meshWireTrails(mesh.indices, mesh.positions.length / 3),
    camera: scene.display.camera,
    ...FFD_THUMBNAIL_SIZE,
    padding: 8,
    background: scene.display.background,
    latticeColor: scene.display.latticeColor,
  });
  const shown = scene.display.showLattice
    ? drawing
    : {
        ...drawing,
        shapes: drawing.shapes.filter((s) => s.role !== "control-polygon" && s.role !== "control-point"),
      };
  return drawingToSvg(shown, scene.title);
}
