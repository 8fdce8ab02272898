import {
  AnimlabInputError,
  bezierSubdivisions,
  flattenPathSegments,
  parseSvgPathData,
  parseSvgTransform,
  pathControlBounds,
  transformPathSegments,
} from "@animlab/core";
import { t } from "../i18n/index.js";

export { bezierSubdivisions };

/**
 * The DOM-free part of importing a shape from an SVG file into a Morph keyframe: the caps, the
 * outline of one shape element (path data read by core's parseSvgPathData: everything absolute,
 * shorthand curves made explicit, arcs made cubic Béziers; then the transforms applied and the
 * Béziers flattened by core's flattenPathSegments), the choice among several shapes, and the map
 * into the keyframe's coordinates. The DOM walk that feeds it is svgShapeImport.ts.
 */

export type Point = [number, number];

export interface SvgImportLimits {
  /** File size in bytes. */
  maxBytes: number;
  /** Elements in the document. */
  maxElements: number;
  /** Element nesting depth. */
  maxDepth: number;
  /** Points of the flattened outline of one element. */
  maxPoints: number;
}

export const SVG_IMPORT_LIMITS: SvgImportLimits = {
  maxBytes: 2_000_000,
  maxElements: 20_000,
  maxDepth: 64,
  maxPoints: 5_000,
};

/** A refusal, with a one-line reason in the studio's language (the caller prefixes the file name). */
export class SvgImportError extends Error {
  override readonly name = "SvgImportError";
}

/** A shape element as the DOM walk hands it over. */
export interface SvgShapeElement {
  /** Local name: path, polygon, polyline, rect, circle, ellipse, line. */
  tag: string;
  attributes: Readonly<Record<string, string | null | undefined>>;
  /** transform attributes from the outermost ancestor down to the element itself. */
  transforms: readonly string[];
  /** How the status line names it, e.g. `<path id="body">` or `<polygon> #3`. */
  label: string;
}

/** A flattened subpath in the SVG's user coordinates (y down). */
export interface FlatOutline {
  points: Point[];
  closed: boolean;
  /** Indices of segment end points (corners, kept as feature points). */
  corners: number[];
}

export const SHAPE_TAGS = ["path", "polygon", "polyline", "rect", "circle", "ellipse", "line"] as const;

/**
 * The file's size, its element count and nesting depth, by a scan of its tags (comments, CDATA,
 * processing instructions and declarations skipped), and active content (scripts, event
 * handlers): refused before any XML parser sees the text.
 */
export function checkSvgText(text: string, bytes: number, limits: SvgImportLimits = SVG_IMPORT_LIMITS): void {
  if (bytes > limits.maxBytes)
    throw new SvgImportError(t("studio:svgImport.tooLarge", { bytes, limit: limits.maxBytes }));
  let depth = 0;
  let elements = 0;
  const tag =
    /<!--[\s\S]*?-->|<!\[CDATA\[[\s\S]*?\]\]>|<[?!][^>]*>|<(\/?)[A-Za-z_][^\s/>]*(?:[^>"']|"[^"]*"|'[^']*')*?(\/?)>/g;
  for (let match = tag.exec(text); match; match = tag.exec(text)) {
    if (match[1] === undefined) continue; // comment, CDATA, <?...?>, <!...>
    if (match[1] === "/") depth--;
    else {
      refuseActiveContent(match[0]);
      elements++;
      if (elements > limits.maxElements)
        throw new SvgImportError(t("studio:svgImport.tooManyElements", { limit: limits.maxElements }));
      if (match[2] !== "/") {
        depth++;
        if (depth > limits.maxDepth)
          throw new SvgImportError(t("studio:svgImport.tooDeep", { limit: limits.maxDepth }));
      }
    }
  }
}

/**
 * A start tag that could run code if the document were ever scripted: <script>, or an on…
 * event-handler attribute (outside quoted values). Refused outright — the import only reads
 * geometry, and refusing before parsing means no parser (nor a Content Security Policy report)
 * ever sees a handler.
 */
function refuseActiveContent(tag: string): void {
  const name = /^<([^\s/>]+)/.exec(tag)?.[1] ?? "";
  if (/^(?:[\w.-]+:)?script$/i.test(name)) throw new SvgImportError(t("studio:svgImport.script"));
  const outsideQuotes = tag.replace(/"[^"]*"|'[^']*'/g, '""');
  const handler = /[\s"']((?:[\w.-]+:)?on[a-z]+)\s*=/i.exec(outsideQuotes);
  if (handler)
    throw new SvgImportError(t("studio:svgImport.handler", { tag: name.slice(0, 40), handler: handler[1] }));
}

const number = (attributes: SvgShapeElement["attributes"], name: string, fallback?: number): number => {
  const raw = attributes[name];
  if (raw === null || raw === undefined || raw.trim() === "") {
    if (fallback !== undefined) return fallback;
    throw new SvgImportError(t("studio:svgImport.missing", { name }));
  }
  const value = Number(raw.trim().replace(/px$/, ""));
  if (!Number.isFinite(value))
    throw new SvgImportError(t("studio:svgImport.notFinite", { name, value: clip(raw) }));
  return value;
};

function clip(text: string): string {
  return text.length > 40 ? `${text.slice(0, 37)}...` : text;
}

/** The numbers of a points attribute (polygon, polyline), in pairs. */
export function parsePointList(raw: string | null | undefined): Point[] {
  const text = (raw ?? "").trim();
  if (text === "") throw new SvgImportError(t("studio:svgImport.emptyPoints"));
  const parts = text.split(/[\s,]+/);
  const values = parts.map(Number);
  const bad = values.findIndex((v) => !Number.isFinite(v));
  if (bad >= 0) throw new SvgImportError(t("studio:svgImport.pointNotFinite", { value: clip(parts[bad]!) }));
  if (values.length % 2 !== 0)
    throw new SvgImportError(t("studio:svgImport.oddPoints", { count: values.length }));
  const out: Point[] = [];
  for (let i = 0; i < values.length; i += 2) out.push([values[i]!, values[i + 1]!]);
  return out;
}

/** The element as path data (SVG 2 "equivalent path" of the basic shapes). */
export function elementPathData(element: SvgShapeElement): string {
  const a = element.attributes;
  switch (element.tag) {
    case "path": {
      const d = (a.d ?? "").trim();
      if (d === "") throw new SvgImportError(t("studio:svgImport.emptyPath"));
      return d;
    }
    case "polygon":
    case "polyline": {
      const points = parsePointList(a.points);
      const d = points.map(([x, y], i) => `${i === 0 ? "M" : "L"}${x} ${y}`).join(" ");
      return element.tag === "polygon" ? `${d} Z` : d;
    }
    case "line":
      return `M${number(a, "x1", 0)} ${number(a, "y1", 0)} L${number(a, "x2", 0)} ${number(a, "y2", 0)}`;
    case "rect": {
      const x = number(a, "x", 0);
      const y = number(a, "y", 0);
      const w = number(a, "width");
      const h = number(a, "height");
      if (!(w > 0 && h > 0))
        throw new SvgImportError(t("studio:svgImport.rectSize", { width: w, height: h }));
      // rx, ry: one defaults to the other, both clamped to half the side (SVG 2, 10.2).
      const rxGiven = a.rx != null && a.rx !== "" && a.rx !== "auto";
      const ryGiven = a.ry != null && a.ry !== "" && a.ry !== "auto";
      let rx = rxGiven ? number(a, "rx") : ryGiven ? number(a, "ry") : 0;
      let ry = ryGiven ? number(a, "ry") : rx;
      rx = Math.min(Math.max(0, rx), w / 2);
      ry = Math.min(Math.max(0, ry), h / 2);
      if (rx === 0 || ry === 0) return `M${x} ${y} H${x + w} V${y + h} H${x} Z`;
      return [
        `M${x + rx} ${y} H${x + w - rx} A${rx} ${ry} 0 0 1 ${x + w} ${y + ry}`,
        `V${y + h - ry} A${rx} ${ry} 0 0 1 ${x + w - rx} ${y + h}`,
        `H${x + rx} A${rx} ${ry} 0 0 1 ${x} ${y + h - ry}`,
        `V${y + ry} A${rx} ${ry} 0 0 1 ${x + rx} ${y} Z`,
      ].join(" ");
    }
    case "circle":
    case "ellipse": {
      const cx = number(a, "cx", 0);
      const cy = number(a, "cy", 0);
      const rx = element.tag === "circle" ? number(a, "r") : number(a, "rx");
      const ry = element.tag === "circle" ? rx : number(a, "ry");
      if (!(rx > 0 && ry > 0))
        throw new SvgImportError(t("studio:svgImport.radius", { tag: element.tag, rx, ry }));
      return `M${cx + rx} ${cy} A${rx} ${ry} 0 0 1 ${cx} ${cy + ry} A${rx} ${ry} 0 0 1 ${cx - rx} ${cy} A${rx} ${ry} 0 0 1 ${cx} ${cy - ry} A${rx} ${ry} 0 0 1 ${cx + rx} ${cy} Z`;
    }
    default:
      throw new SvgImportError(t("studio:svgImport.notShape", { tag: element.tag }));
  }
}

/** Checks a transform attribute by core's parseSvgTransform; a refusal names the attribute. */
export function checkTransform(raw: string): string {
  try {
    parseSvgTransform(raw);
  } catch (error) {
    if (error instanceof AnimlabInputError)
      throw new SvgImportError(t("studio:svgImport.transform", { value: clip(raw), message: error.message }));
    throw error;
  }
  return raw.trim();
}

/**
 * The subpaths of one shape element in the SVG's root user coordinates: the path data read by
 * core (absolute, S/T made C/Q, arcs made cubic Béziers), then the ancestors' and the element's
 * transforms applied (exact on Béziers: an affine map moves the control points), curves flattened to within 1/1000 of the element's size,
 * segment end points kept as corners. Refuses NaN or infinite coordinates, an empty path, and
 * more than `maxPoints` points.
 */
export function elementOutlines(
  element: SvgShapeElement,
  limits: SvgImportLimits = SVG_IMPORT_LIMITS,
): FlatOutline[] {
  const d = elementPathData(element);
  const transform = element.transforms
    .map(checkTransform)
    .filter((t) => t !== "")
    .join(" ");
  let segments: ReturnType<typeof parseSvgPathData>;
  try {
    segments = parseSvgPathData(d);
  } catch (error) {
    if (error instanceof AnimlabInputError)
      throw new SvgImportError(t("studio:svgImport.pathData", { message: error.message }));
    throw error;
  }
  if (transform) segments = transformPathSegments(segments, parseSvgTransform(transform));
  for (const segment of segments) {
    for (const v of segment.values) {
      if (!Number.isFinite(v))
        throw new SvgImportError(t("studio:svgImport.coordinate", { command: segment.command, value: v }));
    }
  }
  if (!segments.some((s) => s.command !== "M")) throw new SvgImportError(t("studio:svgImport.noSegments"));
  // Tolerance: 1/1000 of the extent of every coordinate (end and control points).
  const [minX, minY, maxX, maxY] = pathControlBounds(segments);
  const tolerance = 1e-3 * Math.hypot(maxX - minX || 0, maxY - minY || 0);
  let flat: ReturnType<typeof flattenPathSegments>;
  try {
    flat = flattenPathSegments(segments, { tolerance, maxPoints: limits.maxPoints });
  } catch (error) {
    if (error instanceof AnimlabInputError && error.field === "maxPoints")
      throw new SvgImportError(t("studio:svgImport.tooManyPoints", { limit: limits.maxPoints }));
    throw error;
  }
  if (flat.length === 0) throw new SvgImportError(t("studio:svgImport.tooFewPoints"));
  return flat.map(({ xy, closed, corners }) => {
    const points: Point[] = [];
    for (let i = 0; i < xy.length; i += 2) points.push([xy[i]!, xy[i + 1]!]);
    return { points, closed, corners };
  });
}

/** |shoelace area| of a closed outline. */
export function outlineArea(points: readonly Point[]): number {
  let sum = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i]!;
    const [x1, y1] = points[(i + 1) % points.length]!;
    sum += x0 * y1 - x1 * y0;
  }
  return Math.abs(sum) / 2;
}

export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export function boundingBox(points: readonly (readonly number[])[]): Box {
  const box = {
    minX: Number.POSITIVE_INFINITY,
    minY: Number.POSITIVE_INFINITY,
    maxX: Number.NEGATIVE_INFINITY,
    maxY: Number.NEGATIVE_INFINITY,
  };
  for (const [x, y] of points) {
    box.minX = Math.min(box.minX, x!);
    box.maxX = Math.max(box.maxX, x!);
    box.minY = Math.min(box.minY, y!);
    box.maxY = Math.max(box.maxY, y!);
  }
  return box;
}

const extent = (box: Box) => Math.hypot(box.maxX - box.minX, box.maxY - box.minY);

/** An element's outline to import: its largest closed subpath (by area), else its longest-reaching open one. */
export function mainOutline(outlines: readonly FlatOutline[]): FlatOutline {
  const closed = outlines.filter((o) => o.closed && o.points.length >= 3);
  if (closed.length > 0)
    return closed.reduce((best, o) => (outlineArea(o.points) > outlineArea(best.points) ? o : best));
  return outlines.reduce((best, o) =>
    extent(boundingBox(o.points)) > extent(boundingBox(best.points)) ? o : best,
  );
}

/** One shape element of a file, reduced to the outline it would import. */
export interface ShapeCandidate {
  label: string;
  outline: FlatOutline;
  /** Subpaths of the element. */
  subpaths: number;
}

export interface ChosenShape extends ShapeCandidate {
  /** Shape elements in the file. */
  of: number;
  /** Every shape element of the file in document order (the user may pick another), and the chosen one's index. */
  candidates: ShapeCandidate[];
  index: number;
}

/**
 * The shape to import from a file's shape elements: the one with the largest extent (diagonal of
 * its bounding box); the first on a tie. A refusal of an element names it.
 */
export function chooseShape(
  elements: readonly SvgShapeElement[],
  limits: SvgImportLimits = SVG_IMPORT_LIMITS,
): ChosenShape {
  if (elements.length === 0) throw new SvgImportError(t("studio:svgImport.noShapes"));
  const candidates: ShapeCandidate[] = [];
  let index = 0;
  let bestExtent = -1;
  for (const element of elements) {
    let outlines: FlatOutline[];
    try {
      outlines = elementOutlines(element, limits);
    } catch (error) {
      if (error instanceof SvgImportError)
        throw new SvgImportError(
          t("studio:svgImport.inElement", { label: element.label, message: error.message }),
        );
      throw error;
    }
    const outline = mainOutline(outlines);
    const size = extent(boundingBox(outline.points));
    if (size > bestExtent) {
      bestExtent = size;
      index = candidates.length;
    }
    candidates.push({ label: element.label, outline, subpaths: outlines.length });
  }
  return { ...candidates[index]!, of: elements.length, candidates, index };
}

/**
 * The outline in the lab's coordinates (y up), fitted into `box` (the edited keyframe's bounding
 * box): uniformly scaled to fit, centred on the box's centre, and mirrored in y, since SVG's y
 * points down: x' = c'x + s (x - cx), y' = c'y - s (y - cy), s = min(box width / width,
 * box height / height) over the sides that are not zero (1 when the box is a point).
 */
export function fitIntoBox(points: readonly Point[], box: Box): Point[] {
  const own = boundingBox(points);
  const w = own.maxX - own.minX;
  const h = own.maxY - own.minY;
  const bw = box.maxX - box.minX;
  const bh = box.maxY - box.minY;
  const ratios = [
    w > 0 && bw > 0 ? bw / w : Number.POSITIVE_INFINITY,
    h > 0 && bh > 0 ? bh / h : Number.POSITIVE_INFINITY,
  ];
  let s = Math.min(...ratios);
  if (!Number.isFinite(s)) s = 1;
  const cx = (own.minX + own.maxX) / 2;
  const cy = (own.minY + own.maxY) / 2;
  const bx = (box.minX + box.maxX) / 2;
  const by = (box.minY + box.maxY) / 2;
  return points.map(([x, y]) => [bx + s * (x - cx), by - s * (y - cy)]);
}
