import {
  type Drawing,
  type PolylineShape,
  type Shape,
  type ShapeRole,
  type SvgElementSpec,
  shapeSvgSpec,
  svgNumber,
} from "@animlab/core";
import { coreText } from "./coreTexts.js";
import type { DenseCanvasLayer, DenseShape } from "./denseCanvasLayer.js";
import type { ScreenColours } from "./screenColours.js";

/**
 * The dense canvas layer's code, fetched with the first drawing that needs it (more than
 * DENSE_SHAPE_COUNT shapes): most scenes never do, so it is not part of a lab's first load
 * (e2e/load-budget.spec.ts). Until it is here, such a drawing is drawn as SVG only.
 */
let denseCode: { DenseCanvasLayer: typeof DenseCanvasLayer; ScreenColours: typeof ScreenColours } | null =
  null;
let denseCodeLoading: Promise<void> | null = null;
function loadDenseCode(): Promise<void> {
  denseCodeLoading ??= Promise.all([import("./denseCanvasLayer.js"), import("./screenColours.js")]).then(
    ([layer, colours]) => {
      denseCode = { DenseCanvasLayer: layer.DenseCanvasLayer, ScreenColours: colours.ScreenColours };
    },
    () => {
      denseCodeLoading = null; // offline before the chunk was cached: try again with the next drawing
    },
  );
  return denseCodeLoading;
}

const SVG_NS = "http://www.w3.org/2000/svg";

/** A drawing of more shapes than this paints its dense layers on a canvas (DenseCanvasLayer). */
export const DENSE_SHAPE_COUNT = 2000;

/** The roles a canvas may paint: the many, non-interactive shapes under the control points. */
const DENSE_ROLES: ReadonlySet<ShapeRole> = new Set<ShapeRole>([
  "control-polygon",
  "curve",
  "compare-curve",
  "current-curve",
  "highlight",
  "tangent",
  "sample",
  "arc-length-marker",
  "uniform-marker",
]);

function isDense(shape: Shape): shape is DenseShape {
  return shape.type !== "text" && DENSE_ROLES.has(shape.role);
}

/** A live element and the shape it shows now. */
interface Rendered {
  readonly element: SVGElement;
  shape: Shape;
  /** A polyline's "x,y" texts, one per vertex (its `points` is them joined by spaces). */
  vertices?: string[];
}

type Tag = SvgElementSpec["tag"];

function tagOf(shape: Shape): Tag {
  if (shape.type === "polyline") return shape.closed ? "polygon" : "polyline";
  return shape.type;
}

/**
 * Renders core drawings into one live `<svg>` element, incrementally. Each shape is keyed by
 * its tag, role and ordinal within that role (the 8th sample circle, the curve polyline), and
 * the element of that key is kept from frame to frame. A shape equal to the one its element
 * shows is not touched at all; a changed one gets its attributes from core's `shapeSvgSpec`
 * (the serialiser of `drawingToSvg`, so the picture on screen is the exported picture), except
 * that a polyline whose vertex count and style are unchanged rewrites the text of its changed
 * vertices only. Dragging one point of a 1,000-point path thus updates the dozens of elements
 * that moved instead of the 11,000 on the page (docs/performance.md, "Studio: editing cost").
 *
 * With `denseLayer`, a drawing of more than DENSE_SHAPE_COUNT shapes paints the run of dense
 * shapes it starts with (curve, grain points, guides: everything under the control points) on
 * one canvas under the SVG (DenseCanvasLayer), since the browser's style, layout and paint cost grows with
 * the number of SVG elements, changed or not; the control points, labels and legend after them
 * stay SVG elements.
 */
export class SvgDrawingRenderer {
  private readonly background: SVGRectElement;
  /** Live elements by role, then tag, in drawing order. */
  private families = new Map<string, Partial<Record<Tag, Rendered[]>>>();
  private dense: DenseCanvasLayer | null = null;
  /** The on-screen colours of core's palette, for the dense canvas (made with the first one). */
  private colours: ScreenColours | null = null;
  /** The drawing shown last (a drawing waiting for the dense layer's code is redrawn if still shown). */
  private lastDrawing: Drawing | null = null;
  /**
   * The last drawing's SVG shapes (its shapes from `from` on) and their entries in drawing
   * order, for the in-place update (updateInPlace).
   */
  private shown: { shapes: readonly Shape[]; from: number; entries: Rendered[] } | null = null;

  /**
   * `options.denseLayer`: paint a large drawing's dense layers on a canvas placed just before
   * the <svg> in its parent (the Path and Motion labs' view; its CSS puts the two in one box).
   * `options.underlay`: an element of the view's own kept between the background and core's
   * shapes (the 2D view's grid; on a dense drawing it lies over the canvas, under the SVG shapes).
   */
  constructor(
    readonly svg: SVGSVGElement,
    private readonly options: { denseLayer?: boolean; underlay?: SVGElement } = {},
  ) {
    this.background = document.createElementNS(SVG_NS, "rect");
    this.background.setAttribute("class", "background");
    this.background.setAttribute("x", "0");
    this.background.setAttribute("y", "0");
    svg.append(this.background);
    if (options.underlay) svg.append(options.underlay);
  }

  /** The last element before core's shapes: the view's underlay (e.g. its grid), or the background. */
  private get firstShapeAfter(): SVGElement {
    return this.options.underlay ?? this.background;
  }

  render(drawing: Drawing): void {
    const { svg } = this;
    const size = `0 0 ${drawing.width} ${drawing.height}`;
    if (svg.getAttribute("viewBox") !== size) {
      svg.setAttribute("viewBox", size);
      svg.setAttribute("width", String(drawing.width));
      svg.setAttribute("height", String(drawing.height));
      svg.style.setProperty("--aspect", String(drawing.width / drawing.height));
      this.background.setAttribute("width", String(drawing.width));
      this.background.setAttribute("height", String(drawing.height));
    }
    const { shapes } = drawing;
    let denseCount = 0;
    if (this.options.denseLayer && shapes.length > DENSE_SHAPE_COUNT)
      while (denseCount < shapes.length && isDense(shapes[denseCount]!)) denseCount++;
    if (denseCount > 0 && !denseCode) {
      // Drawn as SVG this once; redrawn with the canvas when its code has come (if still shown).
      this.lastDrawing = drawing;
      void loadDenseCode().then(() => {
        if (denseCode && this.lastDrawing === drawing) this.render(drawing);
      });
      denseCount = 0;
    }
    this.lastDrawing = drawing;
    if (denseCount > 0 && denseCode) {
      this.colours ??= new denseCode.ScreenColours(svg);
      this.dense ??= new denseCode.DenseCanvasLayer(this.colours);
      const { canvas } = this.dense;
      if (svg.previousSibling !== canvas) svg.before(canvas);
      svg.classList.add("dense");
      this.dense.render(
        shapes.slice(0, denseCount) as DenseShape[],
        drawing.width,
        drawing.height,
        drawing.background,
      );
    } else if (this.dense) {
      this.dense.canvas.remove();
      svg.classList.remove("dense");
      this.dense = null;
    }
    // The canvas under the SVG shows the background (and the dense shapes).
    setAttribute(this.background, "fill", denseCount > 0 ? "none" : drawing.background);
    if (this.updateInPlace(shapes, denseCount)) return;

    const used = new Map<Rendered[], number>();
    const entries: Rendered[] = [];
    let cursor: ChildNode | null = this.firstShapeAfter.nextSibling;
    for (let s = denseCount; s < shapes.length; s++) {
      const shape = shapes[s]!;
      const list = this.listOf(shape.role, tagOf(shape));
      const ordinal = used.get(list) ?? 0;
      used.set(list, ordinal + 1);
      let entry = list[ordinal];
      if (!entry) {
        entry = { element: document.createElementNS(SVG_NS, tagOf(shape)), shape };
        writeShape(entry, shape);
        list.push(entry);
      } else if (!sameShape(entry.shape, shape)) {
        updateShape(entry, shape);
      }
      if (entry.element !== cursor) svg.insertBefore(entry.element, cursor);
      cursor = entry.element.nextSibling;
      entries.push(entry);
    }
    this.shown = { shapes, from: denseCount, entries };
    // Elements of keys this drawing does not have any more.
    for (const tags of this.families.values()) {
      for (const list of Object.values(tags)) {
        const keep = used.get(list) ?? 0;
        for (let i = keep; i < list.length; i++) list[i]!.element.remove();
        list.length = keep;
      }
    }
  }

  /**
   * The update of a drawing whose SVG shapes have, position by position, the role and tag of the
   * last one's (a point drag: the same list with a few shapes moved): each shape's element is
   * then the one at its position, the DOM order stays, and only the shapes that are not the last
   * drawing's own objects are compared (a drawing builder keeps the unchanged ones), with no DOM
   * access for the others. Returns false, having changed nothing the full update would not,
   * when the drawing's shape list differs in length or kinds (the keyed update then runs).
   */
  private updateInPlace(shapes: readonly Shape[], from: number): boolean {
    const { shown } = this;
    if (!shown || shown.from !== from || shown.shapes.length !== shapes.length) return false;
    const before = shown.shapes;
    for (let s = from; s < shapes.length; s++) {
      const a = before[s]!;
      const b = shapes[s]!;
      if (a === b) continue;
      if (a.role !== b.role || tagOf(a) !== tagOf(b)) return false;
      const entry = shown.entries[s - from]!;
      if (!sameShape(entry.shape, b)) updateShape(entry, b);
    }
    shown.shapes = shapes;
    return true;
  }

  private listOf(role: string, tag: Tag): Rendered[] {
    let tags = this.families.get(role);
    if (!tags) {
      tags = {};
      this.families.set(role, tags);
    }
    let list = tags[tag];
    if (!list) {
      list = [];
      tags[tag] = list;
    }
    return list;
  }
}

/** Writes every attribute of `shape` (core's spec) into the entry's element. */
function writeShape(entry: Rendered, shape: Shape): void {
  const spec = shapeSvgSpec(shape);
  syncAttributes(entry.element, spec.attributes);
  const text = spec.text === undefined ? undefined : coreText(spec.text);
  if (text !== undefined && entry.element.textContent !== text) entry.element.textContent = text;
  entry.shape = shape;
  entry.vertices = shape.type === "polyline" ? vertexTexts(shape.points) : undefined;
}

/** Brings the element from its shape to `shape`: only the changed vertices of a moved polyline. */
function updateShape(entry: Rendered, shape: Shape): void {
  const before = entry.shape;
  if (
    shape.type === "polyline" &&
    before.type === "polyline" &&
    entry.vertices &&
    before.points.length === shape.points.length &&
    samePolylineStyle(before, shape)
  ) {
    const { vertices } = entry;
    const previous = before.points;
    const next = shape.points;
    for (let i = 0; i + 1 < next.length; i += 2) {
      if (previous[i] !== next[i] || previous[i + 1] !== next[i + 1])
        vertices[i / 2] = `${svgNumber(next[i]!)},${svgNumber(next[i + 1]!)}`;
    }
    // The same text as core's svgPoints (shapeSvgSpec's "points"): vertices joined by spaces.
    entry.element.setAttribute("points", vertices.join(" "));
    entry.shape = shape;
    return;
  }
  writeShape(entry, shape);
}

/** core's svgPoints, one text per vertex. */
function vertexTexts(points: number[]): string[] {
  const texts = new Array<string>(points.length >> 1);
  for (let i = 0; i + 1 < points.length; i += 2)
    texts[i >> 1] = `${svgNumber(points[i]!)},${svgNumber(points[i + 1]!)}`;
  return texts;
}

function samePolylineStyle(a: PolylineShape, b: PolylineShape): boolean {
  return (
    a.role === b.role &&
    a.closed === b.closed &&
    a.stroke === b.stroke &&
    a.strokeWidth === b.strokeWidth &&
    a.dash === b.dash &&
    a.fill === b.fill &&
    a.tag === b.tag
  );
}

/** Whether two shapes draw the same element (every field compared, a polyline's points too). */
function sameShape(a: Shape, b: Shape): boolean {
  if (a === b) return true;
  switch (b.type) {
    case "polyline": {
      if (a.type !== "polyline" || !samePolylineStyle(a, b)) return false;
      const p = a.points;
      const q = b.points;
      if (p.length !== q.length) return false;
      for (let i = 0; i < q.length; i++) if (p[i] !== q[i]) return false;
      return true;
    }
    case "circle":
      return (
        a.type === "circle" &&
        a.role === b.role &&
        a.cx === b.cx &&
        a.cy === b.cy &&
        a.r === b.r &&
        a.fill === b.fill &&
        a.stroke === b.stroke &&
        a.strokeWidth === b.strokeWidth &&
        a.index === b.index
      );
    case "text":
      return (
        a.type === "text" &&
        a.role === b.role &&
        a.x === b.x &&
        a.y === b.y &&
        a.text === b.text &&
        a.size === b.size &&
        a.fill === b.fill &&
        a.anchor === b.anchor
      );
  }
}

function setAttribute(element: Element, name: string, value: string): void {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
}

function syncAttributes(element: Element, attributes: [string, string][]): void {
  const wanted = new Set(attributes.map(([name]) => name));
  for (const name of element.getAttributeNames()) {
    if (!wanted.has(name)) element.removeAttribute(name);
  }
  for (const [name, value] of attributes) setAttribute(element, name, value);
}
