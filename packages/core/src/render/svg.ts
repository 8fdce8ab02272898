import type { Drawing, Shape } from "./drawing.js";

/** Escapes text for an XML text node or attribute value. */
export function escapeXml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** Coordinates are written with at most 3 decimals (a thousandth of a pixel). */
export function svgNumber(value: number): string {
  const rounded = Math.round(value * 1000) / 1000;
  return Object.is(rounded, -0) ? "0" : String(rounded);
}

/** Flat view coordinates as an SVG `points` attribute: "x0,y0 x1,y1 ...". */
export function svgPoints(points: ArrayLike<number>): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < points.length; i += 2)
    parts.push(`${svgNumber(points[i]!)},${svgNumber(points[i + 1]!)}`);
  return parts.join(" ");
}

/**
 * The font-family of every text element: DejaVu Sans, the font the CLI's rasteriser bundles
 * (dejavu-fonts-ttf, the same glyphs, τ included, on every machine), then common fallbacks.
 */
export const SVG_FONT_FAMILY = "DejaVu Sans, Arial, Helvetica, sans-serif";

/**
 * The SVG element of one shape: its tag, attributes (unescaped, in document order) and text.
 * The class is the shape's role; `data-index` and `data-tag` carry the control point index and
 * the compared curve's label. The studio builds its live elements from this and
 * {@link shapeToSvg} serialises it, so the picture on screen is the exported picture.
 */
export interface SvgElementSpec {
  tag: "polyline" | "polygon" | "circle" | "text";
  attributes: [string, string][];
  text?: string;
}

/**
 * The SVG element of `shape` (see SvgElementSpec): a polyline, or a polygon when closed; a circle;
 * a text.
 */
export function shapeSvgSpec(shape: Shape): SvgElementSpec {
  switch (shape.type) {
    case "polyline": {
      const attributes: [string, string][] = [["class", shape.role]];
      if (shape.tag !== undefined) attributes.push(["data-tag", shape.tag]);
      attributes.push(
        ["points", svgPoints(shape.points)],
        ["fill", shape.fill ?? "none"],
        ["stroke", shape.stroke],
        ["stroke-width", svgNumber(shape.strokeWidth)],
        ["stroke-linejoin", "round"],
        ["stroke-linecap", "round"],
      );
      if (shape.dash) attributes.push(["stroke-dasharray", shape.dash]);
      return { tag: shape.closed ? "polygon" : "polyline", attributes };
    }
    case "circle": {
      const attributes: [string, string][] = [["class", shape.role]];
      if (shape.index !== undefined) attributes.push(["data-index", String(shape.index)]);
      attributes.push(
        ["cx", svgNumber(shape.cx)],
        ["cy", svgNumber(shape.cy)],
        ["r", svgNumber(shape.r)],
        ["fill", shape.fill],
      );
      if (shape.stroke)
        attributes.push(["stroke", shape.stroke], ["stroke-width", svgNumber(shape.strokeWidth ?? 1)]);
      return { tag: "circle", attributes };
    }
    case "text": {
      const attributes: [string, string][] = [
        ["class", shape.role],
        ["x", svgNumber(shape.x)],
        ["y", svgNumber(shape.y)],
        ["font-size", svgNumber(shape.size)],
        ["font-family", SVG_FONT_FAMILY],
        ["fill", shape.fill],
      ];
      if (shape.anchor) attributes.push(["text-anchor", shape.anchor]);
      return { tag: "text", attributes, text: shape.text };
    }
  }
}

/** `shape` serialised as one SVG element, its attribute values and text XML-escaped. */
export function shapeToSvg(shape: Shape): string {
  const { tag, attributes, text } = shapeSvgSpec(shape);
  const attributeText = attributes.map(([name, value]) => ` ${name}="${escapeXml(value)}"`).join("");
  return text === undefined
    ? `<${tag}${attributeText}/>`
    : `<${tag}${attributeText}>${escapeXml(text)}</${tag}>`;
}

/**
 * A standalone SVG document of the drawing, with `role="img"` and its title as the
 * accessible name.
 */
export function drawingToSvg(drawing: Drawing, title?: string): string {
  const label = title ? ' role="img" aria-labelledby="animlab-title"' : ' role="img"';
  const lines = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${drawing.width}" height="${drawing.height}" viewBox="0 0 ${drawing.width} ${drawing.height}"${label}>`,
  ];
  if (title) lines.push(`<title id="animlab-title">${escapeXml(title)}</title>`);
  lines.push(
    `<rect class="background" x="0" y="0" width="${drawing.width}" height="${drawing.height}" fill="${escapeXml(drawing.background)}"/>`,
  );
  for (const shape of drawing.shapes) lines.push(shapeToSvg(shape));
  lines.push("</svg>");
  return `${lines.join("\n")}\n`;
}
