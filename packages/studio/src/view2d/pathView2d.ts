import { closestPointOnCurve, type PathDrawing, snapToGrid, toScene, toView } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { SvgDrawingRenderer } from "../render/svgDrawingRenderer.js";
import "./pathView2d.css";
import { t } from "../i18n/index.js";
import { curveOfPath } from "../state/curveOfScene.js";
import type { EditableScene } from "../state/editableScene.js";
import type { Hover } from "../state/interaction.js";
import { formatFixed, formatNumber, formatPoint } from "../ui/format.js";
import { SVG_NS } from "../ui/svg.js";
import { pointDragEnded, pointDragStarted } from "./dragActivity.js";
import { GridLayer } from "./gridLayer.js";
import type { GridPreference } from "./gridPreference.js";
import { HoverTooltip, type TooltipRow } from "./hoverTooltip.js";
import {
  editorSvg,
  GRAB_RADIUS_PX,
  PointDragGesture,
  pointWithinGrab,
  TOUCH_GRAB_RADIUS_PX,
} from "./pointDrag.js";
import { clientToDrawing, drawingUnitsPerPixel } from "./pointerMapping.js";
import { TouchPinch } from "./touchPinch.js";

/** The Explain panel follows the curve while the pointer is this close to it (CSS px). */
const HOVER_RADIUS_PX = 24;
/** Radius of the dot that marks P(u) under the pointer (drawing units at 1:1, CSS px on screen). */
const HOVER_DOT_RADIUS = 4.5;

/** What a lab adds to the 2D path view. */
export interface PathView2dOptions {
  /**
   * The arc length s from the start of the path to (segment, u), for the hover tooltip (the
   * Motion lab: core's arc-length parameterization of the scene's motion). Without it the
   * tooltip has no s row.
   */
  readonly arcLengthAt?: (segment: number, u: number) => number;
  /**
   * The grid, axes and snapping preference (the Path lab's Display section). Without it the
   * view has no grid.
   */
  readonly grid?: GridPreference;
}

/**
 * The 2D path view: core's drawing as live SVG (a path scene's, or a motion scene's with its
 * markers and moving object), and the editing gestures on the path. Click on empty
 * canvas appends a control point (Shift+click inserts it into the nearest segment), drag a
 * point to move it (one undo step per drag), click a point to select it, arrow keys nudge the
 * selected point. On a touch screen a tap adds, a finger drags a point, and two fingers pinch to
 * zoom and pan the view (core's pinchView: a change of the view transform, never an edit of the
 * scene). With the grid on, added, dragged and nudged points snap to multiples of its step
 * (core's snapToGrid). All geometry goes through core (toScene / toView, closestPointOnCurve);
 * the view transform is held still while editing.
 */
export class PathView2d<S extends EditableScene> {
  readonly element: SVGSVGElement;
  private readonly renderer: SvgDrawingRenderer;
  private readonly gesture: PointDragGesture;
  private readonly tooltip = new HoverTooltip("hover-tooltip");
  private readonly hoverDot: SVGCircleElement;
  private readonly gridLayer: GridLayer | null;
  /** The fingers on the view: two pinch to zoom and pan it. */
  private readonly pinch = new TouchPinch();
  /** The kind of pointer of the last press ("mouse", "pen", "touch"), for the grab radius. */
  private pressedWith = "mouse";
  /**
   * The drawing position of the current point drag's last move (null before its first), where
   * the hover is looked for once the drag ends.
   */
  private dragLast: [number, number] | null = null;

  constructor(
    private readonly actions: PathActions<S>,
    private readonly options: PathView2dOptions = {},
  ) {
    const svg = editorSvg("path-view", "path-view", t("studio:view2d.ariaLabel"));
    this.element = svg;
    this.gridLayer = options.grid ? new GridLayer() : null;
    this.renderer = new SvgDrawingRenderer(svg, {
      denseLayer: true,
      ...(this.gridLayer ? { underlay: this.gridLayer.element } : {}),
    });
    this.gesture = new PointDragGesture(svg, "drag", {
      pointAt: (x, y) => this.pointAt(x, y),
      centreOf: (index) => this.centreOf(index),
      dragStarted: (index) => {
        pointDragStarted();
        this.dragLast = null;
        this.hideHoverMarks();
        this.actions.interaction.select(index);
        this.element.classList.add("dragging");
      },
      dragged: (index, centre, mergeKey) => {
        const scenePoint = toScene(this.view, centre[0], centre[1]);
        this.actions.movePoint(index, this.placed(scenePoint), mergeKey);
      },
      dragEnded: () => {
        const last = this.dragLast;
        this.dragLast = null;
        this.actions.store.closeGroup();
        this.element.classList.remove("dragging");
        // No hover search ran during the drag (a search over every segment per move): the hover
        // is looked for once, where the pointer last moved to, as that move's search would have.
        if (last && this.scene.path.dimension === 2) this.updateHover(last, null);
        pointDragEnded();
      },
      clicked: (at, shift) => this.onClick(at, shift),
    });
    svg.addEventListener("pointerdown", (event) => this.onPointerDown(event));
    svg.addEventListener("pointermove", (event) => this.onPointerMove(event));
    svg.addEventListener("pointerup", (event) => {
      this.pinch.ended(event);
      this.gesture.up(event);
    });
    svg.addEventListener("pointercancel", (event) => {
      this.pinch.ended(event);
      this.gesture.cancel(event);
    });
    svg.addEventListener("pointerleave", () => {
      this.hideHoverMarks();
      if (!this.gesture.dragging) this.actions.interaction.setHover(null);
    });
    this.hoverDot = document.createElementNS(SVG_NS, "circle");
    this.hoverDot.setAttribute("class", "hover-point");
    this.hoverDot.dataset.testid = "hover-point";
    this.hoverDot.setAttribute("r", String(HOVER_DOT_RADIUS));
    this.hoverDot.style.display = "none";
    svg.addEventListener("keydown", (event) => this.onKeyDown(event));
    svg.addEventListener("keyup", (event) => {
      if (event.key.startsWith("Arrow")) this.actions.store.closeGroup();
    });
  }

  render(drawing: PathDrawing): void {
    this.renderer.render(drawing);
    if (this.gridLayer && this.options.grid)
      this.gridLayer.render(this.options.grid.setting, this.view, drawing.width, drawing.height);
    // The hover dot is the view's own mark, on top of core's drawing (and never exported).
    if (this.element.lastChild !== this.hoverDot) this.element.append(this.hoverDot);
    this.element.classList.toggle("dragging", this.gesture.dragging);
  }

  private round(point: number[]): number[] {
    return roundForView(point, this.view.scale);
  }

  /** Where a point placed by the pointer at `scenePoint` goes: onto the grid if it is on, else rounded. */
  private placed(scenePoint: number[]): number[] {
    const grid = this.options.grid?.setting;
    if (grid?.enabled) return scenePoint.map((c) => snapToGrid(c, grid.step));
    return this.round(scenePoint);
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
      this.pressedWith === "touch" ? TOUCH_GRAB_RADIUS_PX : GRAB_RADIUS_PX,
    );
  }

  private onPointerDown(event: PointerEvent): void {
    if (event.button !== 0 || this.scene.path.dimension !== 2) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    this.element.focus({ preventScroll: true });
    this.pressedWith = event.pointerType;
    if (this.pinch.down(event, at, this.view)) {
      // Two fingers are down: whatever the first one was doing is dropped, and the view follows both.
      this.gesture.abandon();
      this.hideHoverMarks();
      event.preventDefault();
      return;
    }
    this.gesture.down(event, at);
  }

  private onPointerMove(event: PointerEvent): void {
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    const pinched = this.pinch.move(event, at);
    if (pinched) {
      this.actions.store.setView(pinched);
      return;
    }
    // A drag's own moves look for no hover (a search over every segment): dragEnded does, once.
    if (this.gesture.move(event, at)) this.dragLast = at;
    else if (this.scene.path.dimension === 2)
      this.updateHover(at, event.pointerType === "touch" ? null : { x: event.clientX, y: event.clientY });
  }

  /**
   * A click on empty canvas appends a control point (on a closed path it inserts it);
   * Shift+click inserts it into the nearest segment (core's closestPointOnCurve).
   */
  private onClick(at: [number, number], shift: boolean): void {
    if (!this.insideDrawing(at)) return;
    const point = this.placed(toScene(this.view, at[0], at[1]));
    // On a closed path a plain click inserts too: an appended point would join the last point
    // to P0 through it, a spike across the outline.
    if (shift || this.scene.path.closed) {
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

  /**
   * The curve point nearest to the pointer (core's closestPointOnCurve) becomes the hover, if
   * within HOVER_RADIUS_PX; with `pointer` (a mouse or pen hovering, not dragging) it is marked
   * with a dot and explained in the tooltip beside the pointer.
   */
  private updateHover(at: [number, number], pointer: { x: number; y: number } | null): void {
    const curve = curveOfPath(this.scene.path);
    const query = toScene(this.view, at[0], at[1]);
    const closest = closestPointOnCurve(curve, query);
    const radius = HOVER_RADIUS_PX * Math.max(1, drawingUnitsPerPixel(this.element));
    const near = closest.distance * this.view.scale <= radius;
    const hover = near ? { segment: closest.segment, u: closest.u, point: closest.point } : null;
    this.actions.interaction.setHover(hover);
    if (hover && pointer) this.showHoverMarks(hover, pointer);
    else this.hideHoverMarks();
  }

  /** The dot on P(u) and the tooltip: segment i, u, P(u), |P′(u)| (and s), all from core. */
  private showHoverMarks(hover: Hover, pointer: { x: number; y: number }): void {
    const { segment, u, point } = hover;
    const centre = toView(this.view, point[0]!, point[1]!);
    const unitsPerPixel = drawingUnitsPerPixel(this.element);
    this.hoverDot.setAttribute("cx", String(centre[0]));
    this.hoverDot.setAttribute("cy", String(centre[1]));
    this.hoverDot.setAttribute("r", String(HOVER_DOT_RADIUS * Math.max(1, unitsPerPixel)));
    this.hoverDot.style.display = "";
    const curve = curveOfPath(this.scene.path);
    const derivative = new Float64Array(3);
    curve.derivativeAt(segment, u, derivative);
    const speed = Math.hypot(...derivative.subarray(0, curve.dim));
    const rows: TooltipRow[] = [
      { name: t("studio:view2d.tooltipSegment"), value: String(segment), testId: "hover-tooltip-segment" },
      { name: "u", value: formatFixed(u, 3), testId: "hover-tooltip-u", exact: String(u) },
      {
        name: "P(u)",
        value: formatPoint(point, 2),
        testId: "hover-tooltip-point",
        exact: JSON.stringify(point),
      },
      { name: "|P′(u)|", value: formatNumber(speed, 2), testId: "hover-tooltip-speed", exact: String(speed) },
    ];
    const { arcLengthAt } = this.options;
    if (arcLengthAt) {
      const s = arcLengthAt(segment, u);
      rows.push({ name: "s", value: formatNumber(s, 2), testId: "hover-tooltip-s", exact: String(s) });
    }
    const host = this.element.parentElement;
    if (!host) return;
    const matrix = this.element.getScreenCTM();
    const screenPoint = matrix ? new DOMPoint(centre[0], centre[1]).matrixTransform(matrix) : pointer;
    this.tooltip.show(rows, pointer, screenPoint, this.element.getBoundingClientRect(), host);
  }

  private hideHoverMarks(): void {
    this.hoverDot.style.display = "none";
    this.tooltip.hide();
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
    const grid = this.options.grid?.setting;
    if (grid?.enabled) {
      // With the grid on an arrow moves one grid step (scene y is up, the view's y is down).
      const moved = [point[0]! + Math.sign(d[0]) * grid.step, point[1]! - Math.sign(d[1]) * grid.step];
      this.actions.movePoint(index, this.placed(moved), `nudge:${index}`);
      return;
    }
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
