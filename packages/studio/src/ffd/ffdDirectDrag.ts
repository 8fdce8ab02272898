import type { FfdScene } from "@animlab/core";
import { Plane, Vector3 } from "three";
import { t } from "../i18n/index.js";
import type { ThreeStage } from "../view3d/threeStage.js";
import type { DeformStep } from "./ffdDeformStep.js";
import { pickVertex } from "./ffdPicking.js";
import type { FfdSceneGraph } from "./ffdSceneGraph.js";
import type { FfdViewState } from "./ffdViewState.js";
import type { FfdViewEvents } from "./ffdViewTypes.js";

/** What a direct-manipulation drag asks of the view. */
export interface DirectDragHost {
  /** The lattice moved during the drag: spheres, edges and gizmo follow. */
  latticeMoved(scene: FfdScene): void;
  requestRender(): void;
}

/**
 * Direct manipulation (Hsu, Hughes, Kaufman 1992): in mesh-drag mode (or with Alt) a press on
 * the mesh picks the vertex under the cursor and the drag moves it in the plane through it
 * facing the camera; core's directManipulation solves the smallest lattice change ΔP = B⁺ΔX
 * that moves it there, live, and the release gives the lab the change (one undo step). The
 * listeners are in the capture phase, so such a press reaches neither OrbitControls nor
 * TransformControls (both listen in the bubble phase).
 */
export class DirectDragging {
  constructor(
    private readonly state: FfdViewState,
    private readonly stage: ThreeStage,
    private readonly canvas: HTMLCanvasElement,
    private readonly graph: FfdSceneGraph,
    private readonly step: DeformStep,
    private readonly events: Pick<FfdViewEvents, "meshDragged" | "hovered" | "error">,
    private readonly host: DirectDragHost,
  ) {
    canvas.addEventListener("pointerdown", (event) => this.press(event), { capture: true });
    canvas.addEventListener("pointermove", (event) => this.move(event), { capture: true });
    canvas.addEventListener("pointerup", (event) => this.release(event), { capture: true });
    canvas.addEventListener("pointercancel", (event) => this.release(event), { capture: true });
  }

  /**
   * Press: in mesh-drag mode (or with Alt) a press on the mesh picks the vertex under the
   * cursor; the cursor then moves it in the plane through it facing the camera.
   */
  private press(event: PointerEvent): void {
    const { state } = this;
    if (!(state.directMode || event.altKey) || event.button !== 0 || this.stage.transform.axis !== null)
      return;
    const built = state.built;
    if (!built || !state.shownScene || state.gizmoDrag || state.gesturing) return;
    // The CPU positions of the frame shown first (on the GPU path they may lag a playing
    // animation by up to one still frame), then the vertex under the cursor among them.
    this.step.settle();
    const vertex = pickVertex(this.stage, this.graph.mesh, this.graph.positions, event);
    if (vertex === null) return; // off the mesh: orbit as usual
    event.stopImmediatePropagation();
    event.preventDefault();
    if (built.binding.influence[vertex] === 0) {
      this.events.error(t("ffd:view.outsideVertex", { vertex, outside: built.animation.ffd.outside }));
      return;
    }
    const p = this.graph.positions;
    const start = new Vector3(p[3 * vertex], p[3 * vertex + 1], p[3 * vertex + 2]);
    const normal = this.stage.camera.getWorldDirection(new Vector3());
    const plane = new Plane().setFromNormalAndCoplanarPoint(normal, start);
    const startHit = this.stage.raycaster.ray.intersectPlane(plane, new Vector3());
    if (!startHit) return;
    this.canvas.setPointerCapture(event.pointerId);
    this.stage.orbit.enabled = false;
    state.meshDrag = {
      pointerId: event.pointerId,
      vertex,
      plane,
      startHit,
      start,
      startPoints: Float64Array.from(built.animation.ffd.controlPoints),
      probe: new Float32Array(3 * (vertex + 1)),
    };
    state.direct = {
      vertex,
      start: [start.x, start.y, start.z],
      target: [start.x, start.y, start.z],
      active: true,
    };
    this.events.hovered(vertex);
  }

  /**
   * Move: the target is the vertex at the press plus the cursor's motion in the plane; core's
   * directManipulation solves the smallest lattice change dP = B+ dX that moves the vertex
   * there (Hsu, Hughes, Kaufman 1992), then the mesh is deformed anew.
   */
  private move(event: PointerEvent): void {
    const { state } = this;
    const drag = state.meshDrag;
    const { built, shownScene } = state;
    if (!drag || event.pointerId !== drag.pointerId || !built || !shownScene) return;
    event.stopImmediatePropagation();
    this.stage.raycaster.setFromCamera(this.stage.pointer(event), this.stage.camera);
    const hit = this.stage.raycaster.ray.intersectPlane(drag.plane, new Vector3());
    if (!hit) return;
    const target = drag.start.clone().add(hit.sub(drag.startHit));
    const { ffd } = built.animation;
    // The vertex where the current lattice puts it (core's deform of that one vertex: the
    // shown positions may still wait for a split step).
    const p = ffd.deform(built.binding, drag.probe, drag.vertex, drag.vertex + 1);
    const o = 3 * drag.vertex;
    const delta = [target.x - p[o]!, target.y - p[o + 1]!, target.z - p[o + 2]!];
    state.direct = { ...state.direct!, target: [target.x, target.y, target.z] };
    if (delta.every((d) => d === 0)) return;
    const started = performance.now();
    ffd.directManipulation(built.binding, [drag.vertex], delta);
    if (this.step.requestSplit(ffd, built.binding)) {
      this.host.latticeMoved(shownScene);
      this.host.requestRender();
      return;
    }
    ffd.deform(built.binding, this.graph.positions);
    const dragMs = performance.now() - started;
    this.step.afterPositions(shownScene, 0, dragMs);
    this.host.latticeMoved(shownScene);
    this.host.requestRender();
  }

  /** Release: the lattice's change goes to the lab (one undo step). */
  private release(event: PointerEvent): void {
    const { state } = this;
    const drag = state.meshDrag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.stopImmediatePropagation();
    state.meshDrag = null;
    this.stage.orbit.enabled = true;
    if (this.canvas.hasPointerCapture(event.pointerId)) this.canvas.releasePointerCapture(event.pointerId);
    if (state.direct) state.direct = { ...state.direct, active: false };
    const built = state.built;
    if (!built) return;
    const points = built.animation.ffd.controlPoints;
    const changes: { index: number; delta: [number, number, number] }[] = [];
    for (let index = 0; index < points.length / 3; index++) {
      const delta: [number, number, number] = [0, 1, 2].map(
        (a) => points[3 * index + a]! - drag.startPoints[3 * index + a]!,
      ) as [number, number, number];
      if (delta.some((d) => d !== 0)) changes.push({ index, delta });
    }
    // The next show() evaluates the stored scene anew (also if the lab refuses the change).
    state.shownTime = Number.NaN;
    if (changes.length > 0) this.events.meshDragged(drag.vertex, changes);
    this.host.requestRender();
  }
}
