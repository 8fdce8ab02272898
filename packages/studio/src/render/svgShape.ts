import type { Shape } from "@animlab/core";

/**
 * The SVG element for one shape of a core drawing: the same tag, class (= role), data-index,
 * data-tag and presentation attributes that core's `shapeToSvg` writes, with the same
 * coordinate rounding, so the live view and the exported SVG are the same picture.
 */
export interface SvgShapeSpec {
  tag: "polyline" | "polygon" | "circle" | "text";
  attributes: Record<string, string>;
  text?: string;
}

const FONT_FAMILY = "DejaVu Sans, Arial, Helvetica, sans-serif";

/** At most 3 decimals (a thousandth of a pixel), as core's SVG writer. */
export function svgNumber(value: number): string {
  const rounded = Math.round(value * 1000) / 1000;
  return Object.is(rounded, -0) ? "0" : String(rounded);
}

export function svgPoints(points: readonly number[]): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < points.length; i += 2)
    parts.push(`${svgNumber(points[i]!)},${svgNumber(points[i + 1]!)}`);
  return parts.join(" ");
}

export function svgShapeSpec(shape: Shape): SvgShapeSpec {
  switch (shape.type) {
    case "polyline": {
      const attributes: Record<string, string> = { class: shape.role };
      if (shape.tag !== undefined) attributes["data-tag"] = shape.tag;
      Object.assign(attributes, {
        points: svgPoints(shape.points),
        fill: "none",
        stroke: shape.stroke,
        "stroke-width": svgNumber(shape.strokeWidth),
        "stroke-linejoin": "round",
        "stroke-linecap": "round",
      });
      if (shape.dash) attributes["stroke-dasharray"] = shape.dash;
      return { tag: shape.closed ? "polygon" : "polyline", attributes };
    }
    case "circle": {
      const attributes: Record<string, string> = { class: shape.role };
      if (shape.index !== undefined) attributes["data-index"] = String(shape.index);
      Object.assign(attributes, {
        cx: svgNumber(shape.cx),
        cy: svgNumber(shape.cy),
        r: svgNumber(shape.r),
        fill: shape.fill,
      });
      if (shape.stroke) {
        attributes.stroke = shape.stroke;
        attributes["stroke-width"] = svgNumber(shape.strokeWidth ?? 1);
      }
      return { tag: "circle", attributes };
    }
    case "text": {
      const attributes: Record<string, string> = {
        class: shape.role,
        x: svgNumber(shape.x),
        y: svgNumber(shape.y),
        "font-size": svgNumber(shape.size),
        "font-family": FONT_FAMILY,
        fill: shape.fill,
      };
      if (shape.anchor) attributes["text-anchor"] = shape.anchor;
      return { tag: "text", attributes, text: shape.text };
    }
  }
}
