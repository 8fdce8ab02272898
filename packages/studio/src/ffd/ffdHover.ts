import type { ThreeStage } from "../view3d/threeStage.js";
import { pickControlPoint, pickVertex } from "./ffdPicking.js";
import type { FfdSceneGraph } from "./ffdSceneGraph.js";
import { latticePointIndex } from "./ffdVertexInfo.js";
import type { FfdViewState } from "./ffdViewState.js";
import type { FfdViewEvents } from "./ffdViewTypes.js";
import { HoverTooltip } from "./hoverTooltip.js";

/** What the pointer's hover asks of the view. */
export interface HoverHost {
  /** The hovered control point changed: restyle the points and render. */
  hoveredPointChanged(): void;
  /** The vertex under the pointer changed: publish it for tests and tools. */
  pointerMoved(): void;
}

/**
 * The pointer over the FFD view with no button down: the control point under it is highlighted
 * (what a click would select; not while the pointer is on the gizmo's handles) and named in the
 * tooltip; the vertex of the mesh under it is explained (the Explain panel; the tooltip shows
 * its (s, t, u) when no control point is under the pointer). A press or leaving the view clears it.
 */
export class PointerHover {
  private readonly tooltip: HoverTooltip;

  constructor(
    private readonly state: FfdViewState,
    private readonly stage: ThreeStage,
    private readonly canvas: HTMLCanvasElement,
    container: HTMLElement,
    private readonly graph: FfdSceneGraph,
    private readonly events: Pick<FfdViewEvents, "hovered">,
    private readonly host: HoverHost,
  ) {
    this.tooltip = new HoverTooltip(container);
    canvas.addEventListener("pointermove", (event) => {
      if (event.buttons === 0 && !state.gizmoDrag && !state.meshDrag) this.update(event);
      else this.clear();
    });
    canvas.addEventListener("pointerdown", () => this.clear());
    canvas.addEventListener("pointerleave", () => {
      this.clear();
      this.setHoveredPoint(null);
    });
  }

  /** The pointer moved with no button down: the point and vertex under it, the tooltip. */
  private update(event: PointerEvent): void {
    const { state, stage } = this;
    const built = state.built;
    if (!built) return;
    stage.raycaster.setFromCamera(stage.pointer(event), stage.camera);
    const onGizmo = stage.transform.axis !== null;
    const point = onGizmo ? null : pickControlPoint(stage, this.graph.spheres);
    this.setHoveredPoint(point);
    const vertex = pickVertex(stage, this.graph.mesh, this.graph.positions, event);
    state.pointedVertex = vertex;
    if (onGizmo)
      this.tooltip.hide(); // the arrows speak for themselves
    else if (point !== null) {
      this.tooltip.showControlPoint(
        `P${latticePointIndex(built.animation.lattice, point).join("")}`,
        state.selection.has(point),
        event.clientX,
        event.clientY,
      );
    } else if (vertex !== null) {
      // (s, t, u): the vertex's lattice coordinates in core's binding (computed once per mesh and lattice).
      const local = built.binding.local;
      this.tooltip.showVertex(
        vertex,
        [local[3 * vertex]!, local[3 * vertex + 1]!, local[3 * vertex + 2]!],
        event.clientX,
        event.clientY,
      );
    } else this.tooltip.hide();
    this.events.hovered(vertex);
    this.host.pointerMoved();
  }

  /** The pointer left the view or pressed (a gesture starts): no tooltip, no vertex under it. */
  clear(): void {
    this.tooltip.hide();
    if (this.state.pointedVertex === null) return;
    this.state.pointedVertex = null;
    this.host.pointerMoved();
  }

  /** The control point under the pointer (null: none); the canvas's class and data-hovered-point. */
  setHoveredPoint(index: number | null): void {
    const { state, canvas } = this;
    if (index === state.hoveredPoint) return;
    state.hoveredPoint = index;
    canvas.classList.toggle("ffd-point-hover", index !== null);
    if (index === null) delete canvas.dataset.hoveredPoint;
    else canvas.dataset.hoveredPoint = String(index);
    if (!state.built || !state.shownScene) return;
    this.host.hoveredPointChanged();
  }
}
