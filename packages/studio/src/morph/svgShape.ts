import svgpath from "svgpath";

/**
 * The DOM-free part of importing a shape from an SVG file into a Morph keyframe: the caps, the
 * outline of one shape element (path data normalised by svgpath: transforms applied, arcs made
 * cubic Béziers, shorthand curves made explicit, everything absolute), Bézier flattening, the
 * choice among several shapes, and the map into the keyframe's coordinates. The DOM walk that
 * feeds it is svgShapeImport.ts.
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

/** A refusal, with a one-line reason (the caller prefixes the file name). */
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
    throw new SvgImportError(`the file is ${bytes} bytes, more than the ${limits.maxBytes} allowed`);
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
      if (elements > limits.maxElements) throw new SvgImportError(`more than ${limits.maxElements} elements`);
      if (match[2] !== "/") {
        depth++;
        if (depth > limits.maxDepth)
          throw new SvgImportError(`elements nested deeper than ${limits.maxDepth} levels`);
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
  if (/^(?:[\w.-]+:)?script$/i.test(name))
    throw new SvgImportError("it contains a <script> element (active content is not imported)");
  const outsideQuotes = tag.replace(/"[^"]*"|'[^']*'/g, '""');
  const handler = /[\s"']((?:[\w.-]+:)?on[a-z]+)\s*=/i.exec(outsideQuotes);
  if (handler)
    throw new SvgImportError(
      `<${name.slice(0, 40)}> has an event handler (${handler[1]}); active content is not imported`,
    );
}

const number = (attributes: SvgShapeElement["attributes"], name: string, fallback?: number): number => {
  const raw = attributes[name];
  if (raw === null || raw === undefined || raw.trim() === "") {
    if (fallback !== undefined) return fallback;
    throw new SvgImportError(`missing ${name}`);
  }
  const value = Number(raw.trim().replace(/px$/, ""));
  if (!Number.isFinite(value)) throw new SvgImportError(`${name}="${clip(raw)}" is not a finite number`);
  return value;
};

function clip(text: string): string {
  return text.length > 40 ? `${text.slice(0, 37)}...` : text;
}

/** The numbers of a points attribute (polygon, polyline), in pairs. */
export function parsePointList(raw: string | null | undefined): Point[] {
  const text = (raw ?? "").trim();
  if (text === "") throw new SvgImportError("empty points");
  const parts = text.split(/[\s,]+/);
  const values = parts.map(Number);
  const bad = values.findIndex((v) => !Number.isFinite(v));
  if (bad >= 0) throw new SvgImportError(`points: "${clip(parts[bad]!)}" is not a finite number`);
  if (values.length % 2 !== 0) throw new SvgImportError(`points: an odd count of numbers (${values.length})`);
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
      if (d === "") throw new SvgImportError("empty path (no d)");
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
      if (!(w > 0 && h > 0)) throw new SvgImportError(`a rect of width ${w} and height ${h}`);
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
      if (!(rx > 0 && ry > 0)) throw new SvgImportError(`a ${element.tag} of radius ${rx} × ${ry}`);
      return `M${cx + rx} ${cy} A${rx} ${ry} 0 0 1 ${cx} ${cy + ry} A${rx} ${ry} 0 0 1 ${cx - rx} ${cy} A${rx} ${ry} 0 0 1 ${cx} ${cy - ry} A${rx} ${ry} 0 0 1 ${cx + rx} ${cy} Z`;
    }
    default:
      throw new SvgImportError(`<${element.tag}> is not a shape`);
  }
}

const TRANSFORM_ARGS: Record<string, readonly number[]> = {
  matrix: [6],
  translate: [1, 2],
  scale: [1, 2],
  rotate: [1, 3],
  skewX: [1],
  skewY: [1],
};

/** Checks a transform attribute (svgpath ignores what it cannot read; we refuse it). */
export function checkTransform(raw: string): string {
  const text = raw.trim();
  const item = /\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*,?/y;
  let at = 0;
  while (at < text.length) {
    item.lastIndex = at;
    const match = item.exec(text);
    if (!match) throw new SvgImportError(`transform="${clip(raw)}" cannot be read`);
    const args =
      match[2]!.trim() === ""
        ? []
        : match[2]!
            .trim()
            .split(/[\s,]+/)
            .map(Number);
    if (!TRANSFORM_ARGS[match[1]!]!.includes(args.length) || args.some((v) => !Number.isFinite(v)))
      throw new SvgImportError(`transform="${clip(raw)}": ${match[1]}(${match[2]!.trim()}) is not valid`);
    at = item.lastIndex;
  }
  return text;
}

/**
 * Subdivisions of a Bézier of degree n so that its uniform flattening deviates at most `tolerance`
 * from it (Wang's formula, see e.g. Sederberg, "Computer Aided Geometric Design", 2012, 10.6):
 * N = ceil(sqrt(n (n - 1) M / (8 tolerance))), M = max_i |P_i - 2 P_(i+1) + P_(i+2)|.
 */
export function bezierSubdivisions(control: readonly number[], tolerance: number): number {
  const degree = control.length / 2 - 1;
  let m = 0;
  for (let i = 0; i + 2 <= degree; i++) {
    const dx = control[2 * i]! - 2 * control[2 * i + 2]! + control[2 * i + 4]!;
    const dy = control[2 * i + 1]! - 2 * control[2 * i + 3]! + control[2 * i + 5]!;
    m = Math.max(m, Math.hypot(dx, dy));
  }
  if (!(tolerance > 0) || m === 0) return 1;
  return Math.min(64, Math.max(1, Math.ceil(Math.sqrt((degree * (degree - 1) * m) / (8 * tolerance)))));
}

/** The Bézier of the given control points at t (de Casteljau). */
function bezierAt(control: readonly number[], t: number): Point {
  const c = [...control];
  for (let level = c.length / 2 - 1; level > 0; level--) {
    for (let i = 0; i < level; i++) {
      c[2 * i] = (1 - t) * c[2 * i]! + t * c[2 * i + 2]!;
      c[2 * i + 1] = (1 - t) * c[2 * i + 1]! + t * c[2 * i + 3]!;
    }
  }
  return [c[0]!, c[1]!];
}

/**
 * The subpaths of one shape element in the SVG's root user coordinates: the path data
 * normalised by svgpath (ancestors' and the element's transforms applied, then arcs to cubic
 * Béziers, S/T to C/Q, absolute), curves flattened to within 1/1000 of the element's size,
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
  const path = svgpath(d);
  if (path.err) throw new SvgImportError(`path data: ${path.err.replace(/^SvgPath: /, "")}`);
  if (transform) path.transform(transform);
  // iterate() applies the pending transforms; then arcs and shorthands are rewritten.
  path
    .iterate(() => {})
    .abs()
    .unshort()
    .unarc()
    .abs();
  const segments = path.segments as (string | number)[][];
  for (const segment of segments) {
    for (let i = 1; i < segment.length; i++) {
      const v = segment[i];
      if (typeof v !== "number" || !Number.isFinite(v))
        throw new SvgImportError(`a coordinate of the ${segment[0]} segment is not a finite number (${v})`);
    }
  }
  if (!segments.some((s) => s[0] !== "M" && s[0] !== "m"))
    throw new SvgImportError("empty path (no segments to draw)");
  // Tolerance: 1/1000 of the extent of every coordinate (end and control points).
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (const s of segments) {
    const numbers = s.slice(1) as number[];
    const xs = s[0] === "H" ? numbers : s[0] === "V" ? [] : numbers.filter((_, i) => i % 2 === 0);
    const ys = s[0] === "V" ? numbers : s[0] === "H" ? [] : numbers.filter((_, i) => i % 2 === 1);
    for (const x of xs) [minX, maxX] = [Math.min(minX, x), Math.max(maxX, x)];
    for (const y of ys) [minY, maxY] = [Math.min(minY, y), Math.max(maxY, y)];
  }
  const tolerance = 1e-3 * Math.hypot(maxX - minX || 0, maxY - minY || 0);
  const outlines: FlatOutline[] = [];
  let current: FlatOutline | null = null;
  let total = 0;
  let x = 0;
  let y = 0;
  const add = (p: Point, corner: boolean) => {
    const last = current!.points[current!.points.length - 1];
    if (last && last[0] === p[0] && last[1] === p[1]) {
      if (corner && current!.corners[current!.corners.length - 1] !== current!.points.length - 1)
        current!.corners.push(current!.points.length - 1);
      return;
    }
    total++;
    if (total > limits.maxPoints)
      throw new SvgImportError(`more than ${limits.maxPoints} points after flattening the curves`);
    if (corner) current!.corners.push(current!.points.length);
    current!.points.push(p);
  };
  const finish = () => {
    if (!current) return;
    const { points } = current;
    const first = points[0];
    const last = points[points.length - 1];
    if (points.length > 2 && first && last && first[0] === last[0] && first[1] === last[1]) {
      points.pop();
      current.corners = current.corners.filter((c) => c < points.length);
      current.closed = true;
    }
    if (points.length >= 2) outlines.push(current);
    current = null;
  };
  let start: Point = [0, 0];
  for (const s of segments) {
    const command = s[0] as string;
    const v = s.slice(1) as number[];
    if (command === "M") {
      finish();
      current = { points: [], closed: false, corners: [] };
      [x, y] = [v[0]!, v[1]!];
      start = [x, y];
      add([x, y], true);
      continue;
    }
    if (!current) {
      current = { points: [], closed: false, corners: [] };
      add([x, y], true);
    }
    if (command === "Z" || command === "z") {
      current.closed = true;
      [x, y] = start;
      finish();
      continue;
    }
    if (command === "L") [x, y] = [v[0]!, v[1]!];
    else if (command === "H") x = v[0]!;
    else if (command === "V") y = v[0]!;
    else if (command === "C" || command === "Q") {
      const control = [x, y, ...v];
      const n = bezierSubdivisions(control, tolerance);
      for (let j = 1; j < n; j++) add(bezierAt(control, j / n), false);
      [x, y] = [v[v.length - 2]!, v[v.length - 1]!];
    } else throw new SvgImportError(`unexpected path command ${command}`);
    add([x, y], true);
  }
  finish();
  if (outlines.length === 0) throw new SvgImportError("empty path (fewer than 2 distinct points)");
  return outlines;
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
  if (elements.length === 0)
    throw new SvgImportError("no <path>, <polygon>, <polyline>, <rect>, <circle>, <ellipse> or <line> in it");
  const candidates: ShapeCandidate[] = [];
  let index = 0;
  let bestExtent = -1;
  for (const element of elements) {
    let outlines: FlatOutline[];
    try {
      outlines = elementOutlines(element, limits);
    } catch (error) {
      if (error instanceof SvgImportError) throw new SvgImportError(`${element.label}: ${error.message}`);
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
