import { closestPointOnCurve, type PathDrawing, toScene, toView } from "@animlab/core";
import type { StudioActions } from "../app/actions.js";
import { SvgDrawingRenderer } from "../render/svgDrawingRenderer.js";
import "./pathView2d.css";
import { curveOfPath } from "../state/curveOfScene.js";
import type { EditableScene } from "../state/editableScene.js";
import { editorSvg, PointDragGesture, pointWithinGrab } from "./pointDrag.js";
import { clientToDrawing, drawingUnitsPerPixel } from "./pointerMapping.js";

/** The Explain panel follows the curve while the pointer is this close to it (CSS px). */
const HOVER_RADIUS_PX = 24;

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
  private readonly gesture: PointDragGesture;

  constructor(private readonly actions: StudioActions<S>) {
    const svg = editorSvg(
      "path-view",
      "path-view",
      "Path view. Click to add a control point, Shift+click to insert one into the nearest segment, drag a point to move it, arrow keys nudge the selected point.",
    );
    this.element = svg;
    this.renderer = new SvgDrawingRenderer(svg, { denseLayer: true });
    this.gesture = new PointDragGesture(svg, "drag", {
      pointAt: (x, y) => this.pointAt(x, y),
      centreOf: (index) => this.centreOf(index),
      dragStarted: (index) => {
        this.actions.interaction.select(index);
        this.element.classList.add("dragging");
      },
      dragged: (index, centre, mergeKey) => {
        const scenePoint = toScene(this.view, centre[0], centre[1]);
        this.actions.movePoint(index, this.round(scenePoint), mergeKey);
      },
      dragEnded: () => {
        this.actions.store.closeGroup();
        this.element.classList.remove("dragging");
      },
      clicked: (at, shift) => this.onClick(at, shift),
    });
    svg.addEventListener("pointerdown", (event) => this.onPointerDown(event));
    svg.addEventListener("pointermove", (event) => this.onPointerMove(event));
    svg.addEventListener("pointerup", (event) => this.gesture.up(event));
    svg.addEventListener("pointercancel", (event) => this.gesture.cancel(event));
    svg.addEventListener("pointerleave", () => {
      if (!this.gesture.dragging) this.actions.interaction.setHover(null);
    });
    svg.addEventListener("keydown", (event) => this.onKeyDown(event));
    svg.addEventListener("keyup", (event) => {
      if (event.key.startsWith("Arrow")) this.actions.store.closeGroup();
    });
  }

  render(drawing: PathDrawing): void {
    this.renderer.render(drawing);
    this.element.classList.toggle("dragging", this.gesture.dragging);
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

  /** Control point `index`'s centre in drawing coordinates. */
  private centreOf(index: number): [number, number] {
    const point = this.scene.path.points[index]!;
    const centre = toView(this.view, point[0]!, point[1]!);
    return [centre[0]!, centre[1]!];
  }

  /** The control point within grab radius of a drawing position, nearest first. */
  private pointAt(x: number, y: number): number | null {
    if (!this.scene.display.showControlPoints) return null;
    return pointWithinGrab(
      this.element,
      this.scene.path.points.length,
      (index) => this.centreOf(index),
      x,
      y,
    );
  }

  private onPointerDown(event: PointerEvent): void {
    if (event.button !== 0 || this.scene.path.dimension !== 2) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    this.element.focus({ preventScroll: true });
    this.gesture.down(event, at);
  }

  private onPointerMove(event: PointerEvent): void {
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    if (this.gesture.move(event, at)) this.updateHover(at);
    else if (this.scene.path.dimension === 2) this.updateHover(at);
  }

  /** A click on empty canvas appends a control point; Shift+click inserts it into the nearest segment. */
  private onClick(at: [number, number], shift: boolean): void {
    if (!this.insideDrawing(at)) return;
    const point = this.round(toScene(this.view, at[0], at[1]));
    if (shift) {
      const curve = curveOfPath(this.scene.path);
      this.actions.insertPoint(closestPointOnCurve(curve, point).segment, point);
    } else {
      this.actions.appendPoint(point);
    }
  }

  private insideDrawing([x, y]: [number, number]): boolean {
    const { width, height } = this.scene.display;
    return x >= 0 && y >= 0 && x <= width && y <= height;
  }

  private updateHover(at: [number, number]): void {
    const curve = curveOfPath(this.scene.path);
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
