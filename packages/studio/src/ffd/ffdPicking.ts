import type { Mesh, Object3D } from "three";
import { Vector3 } from "three";
import type { ThreeStage } from "../view3d/threeStage.js";

/**
 * What is under the pointer in the FFD view: the control point (a sphere), the vertex of the
 * mesh.
 */

/** The visible control point on the stage raycaster's ray (the spheres are drawn on top: the nearest). */
export function pickControlPoint(stage: ThreeStage, spheres: readonly Object3D[]): number | null {
  const hit = stage.raycaster.intersectObjects(
    spheres.filter((s) => s.visible),
    false,
  )[0];
  return (hit?.object.userData.index as number | undefined) ?? null;
}

/**
 * The vertex of `mesh` under the pointer: the hit triangle's corner nearest the hit point, at
 * the shown `positions` (the raycaster is set from the pointer).
 */
export function pickVertex(
  stage: ThreeStage,
  mesh: Mesh,
  positions: Float32Array,
  event: PointerEvent,
): number | null {
  stage.raycaster.setFromCamera(stage.pointer(event), stage.camera);
  const hit = stage.raycaster.intersectObject(mesh, false)[0];
  if (!hit?.face) return null;
  const p = positions;
  let best = hit.face.a;
  let bestDistance = Number.POSITIVE_INFINITY;
  for (const v of [hit.face.a, hit.face.b, hit.face.c]) {
    const d = hit.point.distanceToSquared(new Vector3(p[3 * v], p[3 * v + 1], p[3 * v + 2]));
    if (d < bestDistance) {
      bestDistance = d;
      best = v;
    }
  }
  return best;
}

// What a click makes of the selection is the selection model's rule (state/ffdSelection.ts).
export { clickedSelection } from "../state/ffdSelection.js";
