import { emptyBounds, type FfdScene } from "@animlab/core";
import type { ThreeStage } from "../view3d/threeStage.js";
import type { DeformStep } from "./ffdDeformStep.js";
import type { FfdSceneGraph } from "./ffdSceneGraph.js";
import type { FfdViewState } from "./ffdViewState.js";

/** What a gizmo drag asks of the view. */
export interface GizmoDragHost {
  /** The gesture ended: control points `indices` moved by `delta` (the lab stores it, one undo step). */
  moved(indices: readonly number[], delta: [number, number, number]): void;
  /** The lattice moved during the drag: spheres, edges and gizmo follow, and a render. */
  latticeMoved(scene: FfdScene): void;
}

/**
 * Dragging control points with the gizmo (TransformControls): the primary point, or the whole
 * selection when it is in it, moves by the gizmo's motion; during the drag the mesh follows
 * through core's incremental applyControlPointMove on the binding computed once per mesh and
 * lattice; on release the lab stores the move in the scene (one undo step).
 */
export class GizmoDragging {
  private readonly box = new Float64Array(6);

  constructor(
    private readonly state: FfdViewState,
    private readonly stage: ThreeStage,
    private readonly graph: FfdSceneGraph,
    private readonly step: DeformStep,
    private readonly host: GizmoDragHost,
  ) {}

  /** The gizmo's drag started (true) or ended (false). */
  dragging(dragging: boolean): void {
    this.stage.orbit.enabled = !dragging;
    const object = this.stage.transform.object;
    const { state } = this;
    if (dragging && object) {
      // The incremental update adds to the positions: they must be the lattice's now.
      this.step.settle();
      const index = object.userData.index as number;
      const indices = state.selection.has(index) ? [...state.selection.indices] : [index];
      state.gizmoDrag = { start: object.position.clone(), last: object.position.clone(), indices };
      return;
    }
    const drag = state.gizmoDrag;
    state.gizmoDrag = null;
    if (!drag || !object) return;
    const delta = object.position.clone().sub(drag.start);
    if (delta.lengthSq() === 0) return;
    this.host.moved(drag.indices, [delta.x, delta.y, delta.z]);
  }

  /** During a drag: core's incremental update of the mesh for each moved control point. */
  objectChanged(): void {
    const { built, shownScene, gizmoDrag: drag } = this.state;
    const object = this.stage.transform.object;
    if (!drag || !object || !built || !shownScene) return;
    const d = object.position.clone().sub(drag.last);
    drag.last.copy(object.position);
    const { ffd } = built.animation;
    const positions = this.graph.positions;
    const started = performance.now();
    // The last update also grows the bounds (core does it in the same pass).
    const box = emptyBounds(this.box);
    drag.indices.forEach((index, n) => {
      ffd.moveControlPoint(index, d.x, d.y, d.z);
      const last = n === drag.indices.length - 1;
      ffd.applyControlPointMove(built.binding, index, d.x, d.y, d.z, positions, last ? box : undefined);
      const sphere = this.graph.spheres[index]!;
      if (sphere !== object) sphere.position.add(d);
    });
    const dragMs = performance.now() - started;
    this.step.afterPositions(shownScene, 0, dragMs, null, drag.indices.length > 0 ? box : null);
    this.host.latticeMoved(shownScene);
  }
}
