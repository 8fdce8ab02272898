import type { CircleShape, PolylineShape } from "@animlab/core";
import type { ScreenColours } from "./screenColours.js";

/** The shapes a dense layer draws: circles and polylines (no text). */
export type DenseShape = CircleShape | PolylineShape;

/** An axis-aligned rectangle in drawing units. */
interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

const EMPTY: Box = { x0: Number.POSITIVE_INFINITY, y0: Number.POSITIVE_INFINITY, x1: -1, y1: -1 };

function isEmpty(box: Box): boolean {
  return !(box.x0 <= box.x1 && box.y0 <= box.y1);
}

function union(a: Box, b: Box): Box {
  return {
    x0: Math.min(a.x0, b.x0),
    y0: Math.min(a.y0, b.y0),
    x1: Math.max(a.x1, b.x1),
    y1: Math.max(a.y1, b.y1),
  };
}

function intersects(a: Box, b: Box): boolean {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

/** Half the stroke, and a pixel for antialiasing and round caps. */
function reach(shape: DenseShape): number {
  const stroke = shape.type === "circle" ? (shape.stroke ? (shape.strokeWidth ?? 1) : 0) : shape.strokeWidth;
  return (shape.type === "circle" ? shape.r : 0) + stroke / 2 + 1;
}

/** Whether circle c's box (circleBox) meets `box`; allocates nothing (it runs for every circle of a repaint). */
function circleMeets(c: CircleShape, box: Box): boolean {
  const r = reach(c);
  return c.cx - r <= box.x1 && box.x0 <= c.cx + r && c.cy - r <= box.y1 && box.y0 <= c.cy + r;
}

function circleBox(c: CircleShape): Box {
  const r = reach(c);
  return { x0: c.cx - r, y0: c.cy - r, x1: c.cx + r, y1: c.cy + r };
}

/** Bounding box of the vertices from..to (inclusive, vertex indices) of a polyline (one object allocated). */
function vertexBox(line: PolylineShape, from: number, to: number): Box {
  const p = line.points;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = -1;
  let y1 = -1;
  let any = false;
  for (let v = Math.max(0, from); v <= to && 2 * v + 1 < p.length; v++) {
    const x = p[2 * v]!;
    const y = p[2 * v + 1]!;
    if (!any) {
      x0 = x1 = x;
      y0 = y1 = y;
      any = true;
      continue;
    }
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  if (!any) return EMPTY;
  const r = reach(line);
  return { x0: x0 - r, y0: y0 - r, x1: x1 + r, y1: y1 + r };
}

function shapeBox(shape: DenseShape): Box {
  return shape.type === "circle" ? circleBox(shape) : vertexBox(shape, 0, shape.points.length / 2 - 1);
}

/**
 * What changed from `a` to `b` (shapes of one kind and role): nothing (empty box), the
 * area of the change, or null when the two cannot be compared piecewise (redraw it all).
 * A polyline with the same vertex count changed where its vertices moved, plus the chords
 * into and out of them.
 */
function changedBox(a: DenseShape, b: DenseShape): Box | null {
  if (a === b) return EMPTY;
  if (a.type === "circle" && b.type === "circle") {
    const same =
      a.cx === b.cx &&
      a.cy === b.cy &&
      a.r === b.r &&
      a.fill === b.fill &&
      a.stroke === b.stroke &&
      a.strokeWidth === b.strokeWidth;
    return same ? EMPTY : union(circleBox(a), circleBox(b));
  }
  if (a.type === "polyline" && b.type === "polyline") {
    const styled =
      a.closed === b.closed &&
      a.stroke === b.stroke &&
      a.strokeWidth === b.strokeWidth &&
      a.dash === b.dash &&
      a.fill === b.fill;
    // A dashed or filled line changes beyond its moved vertices (dash phase, fill area).
    if (!styled || a.points.length !== b.points.length || a.dash || a.fill || a.closed) {
      return union(shapeBox(a), shapeBox(b));
    }
    const p = a.points;
    const q = b.points;
    let first = -1;
    let last = -1;
    for (let i = 0; i < q.length; i++) {
      if (p[i] !== q[i]) {
        if (first < 0) first = i >> 1;
        last = i >> 1;
      }
    }
    if (first < 0) return EMPTY;
    return union(vertexBox(a, first - 1, last + 1), vertexBox(b, first - 1, last + 1));
  }
  return null;
}

/**
 * The dense layers of a drawing (thousands of grain points, a curve of tens of thousands of
 * chords) painted on one <canvas> instead of one SVG element each. The canvas lies exactly
 * under the view's <svg> (the same box, `.path-view-dense` in pathView2d.css; the SVG's own
 * background is then transparent), so it must hold the run of shapes the display list starts
 * with: the SVG elements drawn after them (control points, labels) stay on top as in the
 * exported picture. Each frame repaints only the area that changed: the boxes of the shapes
 * that moved (before and after), clipped, with every shape that overlaps it redrawn in order
 * (a "dirty rectangle"). Dragging one point of a 1,000-point path repaints the few segments
 * around it. The shapes are painted as core's SVG serialiser writes them: round joins and
 * caps, the same widths and dashes, and the colours the screen shows core's SVG elements in
 * (ScreenColours: core's palette in the light theme, styles.css's dark counterparts in the dark).
 */
export class DenseCanvasLayer {
  readonly canvas: HTMLCanvasElement;
  private shapes: DenseShape[] = [];
  private background = "";
  private size = { width: 0, height: 0, pixelRatio: 0 };
  /** CSS pixels per drawing unit, as last laid out (ResizeObserver), or 0 if not yet known. */
  private cssScale = 0;
  /** The canvas's 2D context, asked for once (getContext on every repaint cost milliseconds). */
  private context: CanvasRenderingContext2D | null = null;

  /** Core's colours as the screen shows them (the dark theme's mapping of the SVG layer). */
  private readonly colours: ScreenColours;

  /** `colours`: the on-screen colours of the view's SVG, over the canvas, which the canvas takes. */
  constructor(colours: ScreenColours) {
    this.colours = colours;
    // Another colour scheme: every colour is read again, the whole canvas repainted.
    this.colours.onChange = () => {
      if (this.size.width > 0) this.paint({ x0: 0, y0: 0, x1: this.size.width, y1: this.size.height });
    };
    this.canvas = document.createElement("canvas");
    this.canvas.className = "path-view-dense";
    this.canvas.dataset.testid = "path-view-dense";
    this.canvas.setAttribute("aria-hidden", "true");
    new ResizeObserver((entries) => {
      const box = entries[0]?.contentRect;
      if (!box || this.size.width === 0) return;
      this.cssScale = box.width / this.size.width;
      // Sharp again after a resize: repaint at the new resolution.
      if (Math.abs(this.wantedRatio() - this.size.pixelRatio) > 0.05) this.resizeAndPaint();
    }).observe(this.canvas);
  }

  /** The number of shapes painted now. */
  get count(): number {
    return this.shapes.length;
  }

  /** Paints `shapes` over `background` in a width × height drawing (its --aspect is set here too). */
  render(shapes: DenseShape[], width: number, height: number, background: string): void {
    const resized =
      width !== this.size.width ||
      height !== this.size.height ||
      Math.abs(this.wantedRatio() - this.size.pixelRatio) > 0.05;
    let dirty: Box | null = resized || background !== this.background ? null : EMPTY;
    if (dirty && shapes.length !== this.shapes.length) dirty = null;
    for (let i = 0; dirty && i < shapes.length; i++) {
      const a = this.shapes[i]!;
      const b = shapes[i]!;
      // An unchanged shape (the same object, when core's drawing builder kept it) adds nothing.
      if (a === b) continue;
      const change = a.role === b.role ? changedBox(a, b) : null;
      if (change !== EMPTY) dirty = change ? union(dirty, change) : null;
    }
    this.shapes = shapes;
    this.background = background;
    if (resized) {
      this.size = { ...this.size, width, height };
      this.canvas.style.setProperty("--aspect", String(width / height));
      this.resizeAndPaint();
      return;
    }
    if (dirty && isEmpty(dirty)) return;
    this.paint(dirty ?? { x0: 0, y0: 0, x1: width, y1: height });
  }

  /** Device pixels per drawing unit: the canvas is sized for it, so it is as sharp as SVG. */
  private wantedRatio(): number {
    const css = this.cssScale > 0 ? this.cssScale : 1;
    return Math.max(0.25, Math.min(4, css * (window.devicePixelRatio || 1)));
  }

  private resizeAndPaint(): void {
    const { width, height } = this.size;
    const ratio = this.wantedRatio();
    this.size.pixelRatio = ratio;
    this.canvas.width = Math.max(1, Math.round(width * ratio));
    this.canvas.height = Math.max(1, Math.round(height * ratio));
    this.paint({ x0: 0, y0: 0, x1: width, y1: height });
  }

  private paint(area: Box): void {
    // A CPU-backed canvas: the browser paints it with the SVG around it instead of giving it a
    // compositor layer of its own, which would make every frame re-test the thousands of SVG
    // elements drawn over it for overlap (measured: most of a frame's main-thread time).
    this.context ??= this.canvas.getContext("2d", { willReadFrequently: true });
    const { context } = this;
    if (!context) return;
    const { width, height } = this.size;
    const sx = this.canvas.width / width;
    const sy = this.canvas.height / height;
    // Whole device pixels, so the cleared area and the redrawn area coincide.
    const x0 = Math.max(0, Math.floor(area.x0 * sx));
    const y0 = Math.max(0, Math.floor(area.y0 * sy));
    const x1 = Math.min(this.canvas.width, Math.ceil(area.x1 * sx));
    const y1 = Math.min(this.canvas.height, Math.ceil(area.y1 * sy));
    if (x1 <= x0 || y1 <= y0) return;
    const clip = { x0: x0 / sx, y0: y0 / sy, x1: x1 / sx, y1: y1 / sy };
    context.save();
    context.setTransform(1, 0, 0, 1, 0, 0);
    context.beginPath();
    context.rect(x0, y0, x1 - x0, y1 - y0);
    context.clip();
    context.clearRect(x0, y0, x1 - x0, y1 - y0);
    const { colours } = this;
    context.fillStyle = colours.fill(this.background);
    context.fillRect(x0, y0, x1 - x0, y1 - y0);
    context.setTransform(sx, 0, 0, sy, 0, 0);
    context.lineJoin = "round";
    context.lineCap = "round";
    for (const shape of this.shapes) {
      if (shape.type === "circle") {
        if (circleMeets(shape, clip)) paintCircle(context, shape, colours);
      } else {
        paintPolyline(context, shape, clip, colours);
      }
    }
    context.restore();
  }
}

function paintCircle(context: CanvasRenderingContext2D, c: CircleShape, colours: ScreenColours): void {
  context.beginPath();
  context.arc(c.cx, c.cy, c.r, 0, 2 * Math.PI);
  if (c.fill !== "none") {
    context.fillStyle = colours.fill(c.fill);
    context.fill();
  }
  if (c.stroke) {
    context.strokeStyle = colours.stroke(c.stroke);
    context.lineWidth = c.strokeWidth ?? 1;
    context.stroke();
  }
}

/**
 * Strokes the chords of `line` that reach into `clip` (a dashed, filled or closed line is drawn
 * whole, so its dash phase and fill stay those of the SVG element).
 */
function paintPolyline(
  context: CanvasRenderingContext2D,
  line: PolylineShape,
  clip: Box,
  colours: ScreenColours,
): void {
  const p = line.points;
  const count = p.length >> 1;
  if (count === 0) return;
  const whole = Boolean(line.dash || line.fill || line.closed);
  if (whole && !intersects(shapeBox(line), clip)) return;
  const margin = reach(line);
  context.beginPath();
  let open = false;
  for (let v = 0; v < count; v++) {
    const x = p[2 * v]!;
    const y = p[2 * v + 1]!;
    if (whole) {
      if (v === 0) context.moveTo(x, y);
      else context.lineTo(x, y);
      continue;
    }
    const nx = v + 1 < count ? p[2 * v + 2]! : x;
    const ny = v + 1 < count ? p[2 * v + 3]! : y;
    const chordIn =
      Math.min(x, nx) - margin <= clip.x1 &&
      Math.max(x, nx) + margin >= clip.x0 &&
      Math.min(y, ny) - margin <= clip.y1 &&
      Math.max(y, ny) + margin >= clip.y0;
    if (chordIn) {
      if (!open) context.moveTo(x, y);
      context.lineTo(nx, ny);
      open = true;
    } else {
      open = false;
    }
  }
  if (whole && line.closed) context.closePath();
  if (line.fill && line.fill !== "none") {
    context.fillStyle = colours.fill(line.fill);
    context.fill();
  }
  // A fill-only shape (stroke "none" or width 0, as the Morph lab's brush fills are): the SVG
  // draws no outline, while a canvas would keep its last pen (it ignores "none" and a 0 width).
  if (line.stroke === "none" || !(line.strokeWidth > 0)) return;
  context.strokeStyle = colours.stroke(line.stroke);
  context.lineWidth = line.strokeWidth;
  context.setLineDash(line.dash ? line.dash.split(/[\s,]+/).map(Number) : []);
  context.stroke();
  context.setLineDash([]);
}
