import { type Drawing, HIGHLIGHT_COLOR, nearestEdge, type Shape, toScene, toView } from "@animlab/core";
import { t } from "../i18n/index.js";
import { SvgDrawingRenderer } from "../render/svgDrawingRenderer.js";
import { SVG_NS } from "../ui/svg.js";
import { pointDragEnded, pointDragStarted } from "../view2d/dragActivity.js";
import { editorSvg, grabRadius, PointDragGesture, pointWithinGrab } from "../view2d/pointDrag.js";
import { clientToDrawing } from "../view2d/pointerMapping.js";
import { TouchPinch } from "../view2d/touchPinch.js";
import type { DrawActions } from "./drawActions.js";
import { featureMarkShapes, penShapes } from "./drawOverlay.js";
import type { MorphActions } from "./morphActions.js";
import { hintLetter } from "./morphEdits.js";

type Point = [number, number];

/** A click within this many grab radii of an open outline's edge inserts into that edge. */
const EDGE_INSERT_FACTOR = 1.5;
/** A freehand stroke drops the points within this many screen pixels of its simplified line. */
const FREEHAND_TOLERANCE_PX = 0.5;

/**
 * The Morph lab's editing view: core's morph drawing as live SVG, with the edited keyframe's
 * points on top as handles (circle.control-point). Drag a handle to move the point (one undo
 * step per drag); a click off the points inserts one into the nearest edge of the edited
 * keyframe (a closed outline always, an open one when the click is near an edge or with Shift;
 * else it is appended). The view transform is held still while editing; on a touch screen one
 * finger drags a point and two fingers pinch to zoom and pan the view (core's pinchView, a
 * change of the view transform, not of the scene).
 *
 * With the drawing tools (drawActions.ts) a press does something else: the pen places a point
 * (a click on the first point, or Enter, closes the outline; Backspace takes the last point back;
 * Escape drops them), freehand draws while the pointer is down (simplified when it is lifted),
 * and the feature tool marks or unmarks the point clicked. Feature points are drawn (green
 * diamonds, numbered) with that tool or the feature-spline method. A new scene's canvas is blank
 * until its keyframes are drawn.
 */
export class MorphView {
  readonly element: SVGSVGElement;
  private readonly renderer: SvgDrawingRenderer;
  private readonly gesture: PointDragGesture;
  /** The fingers on the view: two pinch to zoom and pan it (as in the Path and Motion labs). */
  private readonly pinch = new TouchPinch();
  /** The drawing last given to render (the overlays are redrawn over it as the pointer moves). */
  private drawing: Drawing | null = null;
  /** Where the pointer is over the view (drawing coordinates), for the pen's rubber band. */
  private cursor: [number, number] | null = null;

  /** `onDragEnd`: a drag of a point ended (the lab redraws what it left stale during the drag). */
  constructor(
    private readonly actions: MorphActions,
    private readonly draw: DrawActions,
    private readonly onDragEnd: () => void = () => {},
  ) {
    const svg = editorSvg("path-view morph-view", "morph-view", t("morphDraw:viewLabel"));
    this.element = svg;
    this.renderer = new SvgDrawingRenderer(svg, { denseLayer: true });
    this.gesture = new PointDragGesture(svg, "morph-drag", {
      pointAt: (x, y) =>
        pointWithinGrab(this.element, this.points.length, (index) => this.centreOf(index), x, y),
      centreOf: (index) => this.centreOf(index),
      dragStarted: (index) => {
        pointDragStarted();
        this.actions.interaction.select(index);
      },
      dragged: (index, centre, mergeKey) => {
        const point = toScene(this.view, centre[0], centre[1]);
        this.actions.movePoint(index, this.round(point), mergeKey);
      },
      dragEnded: () => {
        this.actions.store.closeGroup();
        this.onDragEnd();
        pointDragEnded();
      },
      clicked: (at, shift) => this.onClick(at, shift),
    });
    svg.addEventListener("pointerdown", (event) => this.onPointerDown(event));
    svg.addEventListener("pointermove", (event) => {
      const at = clientToDrawing(this.element, event.clientX, event.clientY);
      if (!at) return;
      const pinched = this.pinch.move(event, at);
      if (pinched) this.actions.store.setView(pinched);
      else if (this.draw.tool === "pen") {
        this.cursor = at;
        if (this.draw.pen.length > 0) this.paint();
      } else if (this.draw.tool === "freehand") {
        if (this.draw.stroke) this.draw.extendStroke(this.round(toScene(this.view, at[0], at[1])));
      } else this.gesture.move(event, at);
    });
    svg.addEventListener("pointerleave", () => {
      this.cursor = null;
      if (this.draw.pen.length > 0) this.paint();
    });
    svg.addEventListener("pointerup", (event) => {
      this.pinch.ended(event);
      if (this.draw.tool === "freehand" && this.draw.stroke)
        this.draw.endStroke((FREEHAND_TOLERANCE_PX * grabRadius(this.element, 1)) / this.view.scale);
      else this.gesture.up(event);
    });
    svg.addEventListener("keydown", (event) => this.onKey(event));
    svg.addEventListener("pointercancel", (event) => {
      this.pinch.ended(event);
      if (this.draw.stroke) this.draw.cancel();
      this.gesture.cancel(event);
    });
  }

  /** A point is being dragged. */
  get dragging(): boolean {
    return this.gesture.dragging;
  }

  /** The edited keyframe's points (none while a new scene's canvas is blank). */
  private get points(): readonly Point[] {
    if (this.draw.draft?.kind === "scene") return [];
    const { scene } = this.actions.store;
    return scene.keyframes[this.actions.activeKey]!.shape.points as Point[];
  }

  private get view() {
    return this.actions.store.view;
  }

  /** Point `index` of the edited keyframe: its centre in drawing coordinates. */
  private centreOf(index: number): Point {
    const p = this.points[index]!;
    return toView(this.view, p[0], p[1]) as Point;
  }

  private colorOf(key: number): string {
    const { display, keyframes } = this.actions.store.scene;
    return key === 0
      ? display.startColor
      : key === keyframes.length - 1
        ? display.endColor
        : display.middleColor;
  }

  /**
   * Draws `drawing` with the edited keyframe's handles on top (circle.control-point). In hint
   * mode the handles are the points of the hint pair's two keyframes instead (the first's
   * circle.control-point, the second's circle.phantom-point). Hints are drawn as lettered
   * markers (circle.highlight, text.label) on both keyframes of the pair.
   */
  render(drawing: Drawing): void {
    this.drawing = drawing;
    this.paint();
  }

  /**
   * The last drawing with the overlays on top: feature marks, hint markers, the edited
   * keyframe's handles, and the pen's or freehand's outline in progress. A new scene's canvas
   * shows only the outlines drawn for it so far.
   */
  private paint(): void {
    const given = this.drawing;
    if (!given) return;
    const { scene } = this.actions.store;
    const draft = this.draw.draft;
    const blank = draft?.kind === "scene";
    const drawing: Drawing = blank ? { ...given, background: "#ffffff", shapes: [] } : given;
    const key = this.actions.activeKey;
    const selected = this.actions.interaction.selected;
    const handle = (
      p: Point,
      index: number,
      role: "control-point" | "phantom-point",
      color: string,
      on: boolean,
    ) => {
      const [cx, cy] = toView(this.view, p[0], p[1]) as [number, number];
      return {
        type: "circle",
        role,
        cx,
        cy,
        r: on ? 6 : 4.5,
        fill: on ? "#ffcc00" : "#ffffff",
        stroke: color,
        strokeWidth: 2,
        index,
      } satisfies Shape;
    };
    const [a, b] = this.actions.hintKeys;
    const pointsOf = (k: number) => scene.keyframes[k]!.shape.points as Point[];
    const handles: Shape[] = this.actions.hintMode
      ? [
          ...pointsOf(a).map((p, i) =>
            handle(p, i, "control-point", this.colorOf(a), i === this.actions.pendingHint),
          ),
          ...pointsOf(b).map((p, i) => handle(p, i, "phantom-point", this.colorOf(b), false)),
        ]
      : this.points.map((p, i) => handle(p, i, "control-point", this.colorOf(key), i === selected));
    const markers: Shape[] = [];
    // Feature points matter to the feature-point + spline method: shown with it, or while marking.
    const showFeatures = !blank && (this.draw.tool === "features" || scene.morph.method === "feature-spline");
    if (showFeatures) {
      scene.keyframes.forEach((k, index) => {
        markers.push(
          ...featureMarkShapes(k.shape.points as Point[], k.shape.features ?? [], this.view, {
            key: index,
            edited: index === key,
          }),
        );
      });
    }
    const pen = penShapes(this.draw, this.view, {
      cursor: this.cursor,
      closing: this.closesPen(),
      drafts: draft?.kind === "scene" ? draft.shapes : [],
      colors: [scene.display.startColor, scene.display.endColor],
    });
    if (!blank)
      scene.morph.correspondence.hints.forEach(([i, j], h) => {
        for (const [k, index] of [
          [a, i],
          [b, j],
        ] as const) {
          const p = pointsOf(k)[index];
          if (!p) continue;
          const [cx, cy] = toView(this.view, p[0], p[1]) as [number, number];
          markers.push(
            {
              type: "circle",
              role: "highlight",
              cx,
              cy,
              r: 8,
              fill: "none",
              stroke: HIGHLIGHT_COLOR,
              strokeWidth: 2,
              index: h,
            },
            {
              type: "text",
              role: "label",
              x: cx + 9,
              y: cy - 9,
              text: hintLetter(h),
              size: 14,
              fill: "#c85a00",
            },
          );
        }
      });
    this.renderer.render({ ...drawing, shapes: [...drawing.shapes, ...markers, ...handles, ...pen] });
    this.element.dataset.keyframe = String(key);
    this.element.dataset.mode = this.actions.hintMode ? "hint" : "edit";
    this.element.dataset.tool = this.draw.tool;
    this.element.dataset.draft = draft?.kind ?? "none";
  }

  /** The pen's outline can be closed, and the pointer is on its first point: a click there closes it. */
  private closesPen(): boolean {
    const first = this.draw.pen[0];
    if (!first || !this.cursor || this.draw.pen.length < this.draw.minimumPoints) return false;
    const [x, y] = toView(this.view, first[0], first[1]);
    return Math.hypot(x! - this.cursor[0], y! - this.cursor[1]) <= grabRadius(this.element);
  }

  /** The drawing tools' keys: Enter closes the pen's outline, Backspace takes its last point back, Escape cancels. */
  private onKey(event: KeyboardEvent): void {
    let handled = false;
    if (event.key === "Escape") {
      if (this.draw.tool !== "edit" || this.draw.draft) handled = this.draw.cancel();
      if (!handled && this.actions.hintMode) {
        this.actions.cancelHint();
        handled = true;
      }
    } else if (event.key === "Enter" && this.draw.tool === "pen") {
      this.draw.closePen();
      handled = true;
    } else if (event.key === "Backspace" && this.draw.tool === "pen") {
      handled = this.draw.removeLastPenPoint();
    }
    if (handled) {
      event.preventDefault();
      event.stopPropagation();
    }
  }

  /** In hint mode: the nearest point of the hint pair's keyframes within grab distance. */
  private hintTargetAt(x: number, y: number): [number, number] | null {
    let best: [number, number] | null = null;
    let bestDistance = grabRadius(this.element);
    const { scene } = this.actions.store;
    for (const key of this.actions.hintKeys) {
      (scene.keyframes[key]!.shape.points as Point[]).forEach((p, index) => {
        const [vx, vy] = toView(this.view, p[0], p[1]) as [number, number];
        const distance = Math.hypot(vx - x, vy - y);
        // The second keyframe wins ties only once the first point is chosen.
        const preferred =
          distance < bestDistance || (distance === bestDistance && this.actions.pendingHint !== null);
        if (preferred) {
          bestDistance = distance;
          best = [key, index];
        }
      });
    }
    return best;
  }

  private round(point: number[]): Point {
    const decimals = Math.max(0, Math.min(6, Math.ceil(Math.log10(Math.max(1, this.view.scale))) + 1));
    const f = 10 ** decimals;
    return [Math.round(point[0]! * f) / f, Math.round(point[1]! * f) / f];
  }

  private onPointerDown(event: PointerEvent): void {
    if (event.button !== 0) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    this.element.focus({ preventScroll: true });
    if (this.pinch.down(event, at, this.view)) {
      // Two fingers are down: whatever the first one was doing is dropped, and the view follows both.
      this.gesture.abandon();
      if (this.draw.stroke) this.draw.cancel();
      event.preventDefault();
      return;
    }
    if (this.actions.hintMode) {
      const target = this.hintTargetAt(at[0], at[1]);
      if (target) this.actions.pickHintPoint(target[0], target[1]);
      event.preventDefault();
      return;
    }
    const tool = this.draw.tool;
    if (tool === "pen") {
      event.preventDefault();
      this.cursor = at;
      if (this.closesPen()) this.draw.closePen();
      else this.draw.placePenPoint(this.round(toScene(this.view, at[0], at[1])));
      return;
    }
    if (tool === "freehand") {
      event.preventDefault();
      this.element.setPointerCapture?.(event.pointerId);
      this.draw.beginStroke(this.round(toScene(this.view, at[0], at[1])));
      return;
    }
    if (tool === "features") {
      event.preventDefault();
      const index = pointWithinGrab(this.element, this.points.length, (i) => this.centreOf(i), at[0], at[1]);
      if (index !== null) this.draw.toggleFeature(index);
      return;
    }
    this.gesture.down(event, at);
  }

  /**
   * A click off the points adds one to the edited keyframe. It goes into the nearest edge (core's
   * nearestEdge, on the points as drawn) when the outline is closed, when the click is within
   * EDGE_INSERT_FACTOR grab radii of an edge of an open outline, or with Shift; otherwise (away
   * from an open outline) it is appended after the last point.
   */
  private onClick(at: [number, number], shift: boolean): void {
    const point = this.round(toScene(this.view, at[0], at[1]));
    const count = this.points.length;
    const drawn = new Float64Array(2 * count);
    for (let i = 0; i < count; i++) {
      const [x, y] = this.centreOf(i);
      drawn[2 * i] = x;
      drawn[2 * i + 1] = y;
    }
    const closed = this.actions.store.scene.closed;
    const near = count >= 2 ? nearestEdge(drawn, closed, at) : null;
    const intoEdge =
      near !== null && (shift || closed || near.distance <= EDGE_INSERT_FACTOR * grabRadius(this.element));
    if (intoEdge) this.actions.insertPoint(near.edge + 1, point);
    else this.actions.appendPoint(point);
  }
}

/** A second, read-only view (the compare pane). */
export class MorphCompareView {
  readonly element: SVGSVGElement;
  private readonly renderer: SvgDrawingRenderer;

  constructor() {
    const svg = document.createElementNS(SVG_NS, "svg");
    svg.setAttribute("xmlns", SVG_NS);
    svg.setAttribute("class", "path-view morph-view morph-compare-view");
    svg.dataset.testid = "morph-compare-view";
    svg.setAttribute("role", "img");
    this.element = svg;
    this.renderer = new SvgDrawingRenderer(svg, { denseLayer: true });
  }

  render(drawing: Drawing, label: string): void {
    this.renderer.render(drawing);
    this.element.setAttribute("aria-label", label);
  }
}
