import type { Drawing, Shape } from "./drawing.js";

/** Escapes text for an XML text node or attribute value. */
export function escapeXml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** Coordinates are written with at most 3 decimals (a thousandth of a pixel). */
function num(value: number): string {
  const rounded = Math.round(value * 1000) / 1000;
  return Object.is(rounded, -0) ? "0" : String(rounded);
}

function pointsAttribute(points: number[]): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < points.length; i += 2) parts.push(`${num(points[i]!)},${num(points[i + 1]!)}`);
  return parts.join(" ");
}

export function shapeToSvg(shape: Shape): string {
  switch (shape.type) {
    case "polyline": {
      const tag = shape.closed ? "polygon" : "polyline";
      const dash = shape.dash ? ` stroke-dasharray="${escapeXml(shape.dash)}"` : "";
      const data = shape.tag !== undefined ? ` data-tag="${escapeXml(shape.tag)}"` : "";
      return `<${tag} class="${shape.role}"${data} points="${pointsAttribute(shape.points)}" fill="none" stroke="${escapeXml(shape.stroke)}" stroke-width="${num(shape.strokeWidth)}" stroke-linejoin="round" stroke-linecap="round"${dash}/>`;
    }
    case "circle": {
      const stroke = shape.stroke
        ? ` stroke="${escapeXml(shape.stroke)}" stroke-width="${num(shape.strokeWidth ?? 1)}"`
        : "";
      const index = shape.index !== undefined ? ` data-index="${shape.index}"` : "";
      return `<circle class="${shape.role}"${index} cx="${num(shape.cx)}" cy="${num(shape.cy)}" r="${num(shape.r)}" fill="${escapeXml(shape.fill)}"${stroke}/>`;
    }
    case "text": {
      const anchor = shape.anchor ? ` text-anchor="${shape.anchor}"` : "";
      return `<text class="${shape.role}" x="${num(shape.x)}" y="${num(shape.y)}" font-size="${num(shape.size)}" font-family="DejaVu Sans, Arial, Helvetica, sans-serif" fill="${escapeXml(shape.fill)}"${anchor}>${escapeXml(shape.text)}</text>`;
    }
  }
}

/** A standalone SVG document of the drawing. */
export function drawingToSvg(drawing: Drawing, title?: string): string {
  const lines = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${drawing.width}" height="${drawing.height}" viewBox="0 0 ${drawing.width} ${drawing.height}">`,
  ];
  if (title) lines.push(`<title>${escapeXml(title)}</title>`);
  lines.push(
    `<rect class="background" x="0" y="0" width="${drawing.width}" height="${drawing.height}" fill="${escapeXml(drawing.background)}"/>`,
  );
  for (const shape of drawing.shapes) lines.push(shapeToSvg(shape));
  lines.push("</svg>");
  return `${lines.join("\n")}\n`;
}
