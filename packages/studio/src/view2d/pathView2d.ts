import { buildPathCurve, closestPointOnCurve, type PathDrawing, toScene, toView } from "@animlab/core";
import type { StudioActions } from "../app/actions.js";
import { SvgDrawingRenderer } from "../render/svgDrawingRenderer.js";
import type { EditableScene } from "../state/editableScene.js";
import { clientToDrawing, drawingUnitsPerPixel } from "./pointerMapping.js";

const SVG_NS = "http://www.w3.org/2000/svg";
/** A press that moves less than this (CSS px) is a click. */
const CLICK_SLOP_PX = 4;
/** Control points are grabbed within this radius (CSS px) of their centre. */
const GRAB_RADIUS_PX = 10;
/** The Explain panel follows the curve while the pointer is this close to it (CSS px). */
const HOVER_RADIUS_PX = 24;

interface Drag {
  pointerId: number;
  index: number;
  /** Pointer minus point centre, in drawing units, so the point does not jump under the pointer. */
  offset: [number, number];
  mergeKey: string;
}

interface Press {
  pointerId: number;
  clientX: number;
  clientY: number;
  shift: boolean;
}

let dragCounter = 0;

/**
 * The 2D path view: core's drawing as live SVG (a path scene's, or a motion scene's with its
 * markers and moving object), and the editing gestures on the path. Click on empty
 * canvas appends a control point (Shift+click inserts it into the nearest segment), drag a
 * point to move it (one undo step per drag), click a point to select it, arrow keys nudge the
 * selected point. All geometry goes through core (toScene / toView with the fixed view,
 * closestPointOnCurve); the view transform is held still while editing.
 */
export class PathView2d<S extends EditableScene> {
  readonly element: SVGSVGElement;
  private readonly renderer: SvgDrawingRenderer;
  private drag: Drag | null = null;
  private press: Press | null = null;

  constructor(private readonly actions: StudioActions<S>) {
    const svg = document.createElementNS(SVG_NS, "svg");
    svg.setAttribute("xmlns", SVG_NS);
    svg.setAttribute("class", "path-view");
    svg.dataset.testid = "path-view";
    svg.setAttribute("role", "application");
    svg.setAttribute("tabindex", "0");
    svg.setAttribute(
      "aria-label",
      "Path view. Click to add a control point, Shift+click to insert one into the nearest segment, drag a point to move it, arrow keys nudge the selected point.",
    );
    this.element = svg;
    this.renderer = new SvgDrawingRenderer(svg);
    svg.addEventListener("pointerdown", (event) => this.onPointerDown(event));
    svg.addEventListener("pointermove", (event) => this.onPointerMove(event));
    svg.addEventListener("pointerup", (event) => this.onPointerUp(event));
    svg.addEventListener("pointercancel", (event) => this.onPointerCancel(event));
    svg.addEventListener("pointerleave", () => {
      if (!this.drag) this.actions.interaction.setHover(null);
    });
    svg.addEventListener("keydown", (event) => this.onKeyDown(event));
    svg.addEventListener("keyup", (event) => {
      if (event.key.startsWith("Arrow")) this.actions.store.closeGroup();
    });
  }

  render(drawing: PathDrawing): void {
    this.renderer.render(drawing);
    this.element.classList.toggle("dragging", this.drag !== null);
  }

  private round(point: number[]): number[] {
    return roundForView(point, this.view.scale);
  }

  private get scene(): S {
    return this.actions.store.scene;
  }

  private get view() {
    return this.actions.store.view;
  }

  /** The control point within grab radius of a drawing position, nearest first. */
  private pointAt(x: number, y: number): number | null {
    if (!this.scene.display.showControlPoints) return null;
    const radius = GRAB_RADIUS_PX * Math.max(1, drawingUnitsPerPixel(this.element));
    let best: number | null = null;
    let bestDistance = radius;
    const xy = [0, 0];
    this.scene.path.points.forEach((point, index) => {
      toView(this.view, point[0]!, point[1]!, xy);
      const distance = Math.hypot(xy[0]! - x, xy[1]! - y);
      if (distance <= bestDistance) {
        bestDistance = distance;
        best = index;
      }
    });
    return best;
  }

  private onPointerDown(event: PointerEvent): void {
    if (event.button !== 0 || this.scene.path.dimension !== 2) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    this.element.focus({ preventScroll: true });
    const index = this.pointAt(at[0], at[1]);
    if (index !== null) {
      const point = this.scene.path.points[index]!;
      const centre = toView(this.view, point[0]!, point[1]!);
      dragCounter += 1;
      this.drag = {
        pointerId: event.pointerId,
        index,
        offset: [at[0] - centre[0]!, at[1] - centre[1]!],
        mergeKey: `drag:${dragCounter}`,
      };
      this.element.setPointerCapture(event.pointerId);
      this.actions.interaction.select(index);
      this.element.classList.add("dragging");
    } else {
      this.press = {
        pointerId: event.pointerId,
        clientX: event.clientX,
        clientY: event.clientY,
        shift: event.shiftKey,
      };
    }
    event.preventDefault();
  }

  private onPointerMove(event: PointerEvent): void {
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    const { drag } = this;
    if (drag && drag.pointerId === event.pointerId) {
      const scenePoint = toScene(this.view, at[0] - drag.offset[0], at[1] - drag.offset[1]);
      this.actions.movePoint(drag.index, this.round(scenePoint), drag.mergeKey);
      this.updateHover(at);
      return;
    }
    if (this.scene.path.dimension === 2) this.updateHover(at);
  }

  private onPointerUp(event: PointerEvent): void {
    if (this.drag && this.drag.pointerId === event.pointerId) {
      this.endDrag(event.pointerId);
      return;
    }
    const press = this.press;
    this.press = null;
    if (!press || press.pointerId !== event.pointerId) return;
    const moved = Math.hypot(event.clientX - press.clientX, event.clientY - press.clientY);
    if (moved > CLICK_SLOP_PX) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at || !this.insideDrawing(at)) return;
    const point = this.round(toScene(this.view, at[0], at[1]));
    if (press.shift) {
      const curve = buildPathCurve(this.scene.path);
      this.actions.insertPoint(closestPointOnCurve(curve, point).segment, point);
    } else {
      this.actions.appendPoint(point);
    }
  }

  private onPointerCancel(event: PointerEvent): void {
    if (this.drag && this.drag.pointerId === event.pointerId) this.endDrag(event.pointerId);
    this.press = null;
  }

  private endDrag(pointerId: number): void {
    if (this.element.hasPointerCapture(pointerId)) this.element.releasePointerCapture(pointerId);
    this.drag = null;
    this.actions.store.closeGroup();
    this.element.classList.remove("dragging");
  }

  private insideDrawing([x, y]: [number, number]): boolean {
    const { width, height } = this.scene.display;
    return x >= 0 && y >= 0 && x <= width && y <= height;
  }

  private updateHover(at: [number, number]): void {
    const curve = buildPathCurve(this.scene.path);
    const query = toScene(this.view, at[0], at[1]);
    const closest = closestPointOnCurve(curve, query);
    const radius = HOVER_RADIUS_PX * Math.max(1, drawingUnitsPerPixel(this.element));
    const near = closest.distance * this.view.scale <= radius;
    this.actions.interaction.setHover(
      near ? { segment: closest.segment, u: closest.u, point: closest.point } : null,
    );
  }

  private onKeyDown(event: KeyboardEvent): void {
    const index = this.actions.interaction.selected;
    if (index === null || this.scene.path.dimension !== 2) return;
    const step = event.shiftKey ? 10 : 1;
    const delta: Record<string, [number, number]> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, -step],
      ArrowDown: [0, step],
    };
    const d = delta[event.key];
    if (!d) return;
    event.preventDefault();
    const point = this.scene.path.points[index]!;
    const at = toView(this.view, point[0]!, point[1]!);
    const moved = toScene(this.view, at[0]! + d[0], at[1]! + d[1]);
    this.actions.movePoint(index, this.round(moved), `nudge:${index}`);
  }
}

/**
 * Pointer positions are rounded to the decimals that keep the error below 1/100 of a pixel at
 * the view's scale, so saved scenes stay readable (e.g. 3 decimals at about 1 px per unit).
 */
function roundForView(point: number[], scale: number): number[] {
  const decimals = Math.min(12, Math.max(0, Math.ceil(Math.log10(scale)) + 2));
  const factor = 10 ** decimals;
  return point.map((c) => Math.round(c * factor) / factor);
}
