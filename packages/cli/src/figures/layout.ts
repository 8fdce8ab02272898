import type { Drawing, Shape } from "@animlab/core";

/** A picture with a caption over it, for a multi-panel figure. */
export interface Panel {
  drawing: Drawing;
  caption: string;
}

const CAPTION_HEIGHT = 26;

/** The shape moved by (dx, dy) pixels. */
function translate(shape: Shape, dx: number, dy: number): Shape {
  switch (shape.type) {
    case "polyline":
      return { ...shape, points: shape.points.map((v, i) => (i % 2 === 0 ? v + dx : v + dy)) };
    case "circle":
      return { ...shape, cx: shape.cx + dx, cy: shape.cy + dy };
    case "text":
      return { ...shape, x: shape.x + dx, y: shape.y + dy };
  }
}

/**
 * Panels in a grid of `columns` (left to right, then down), each with its caption above it and a
 * thin frame: "linear | vector | intrinsic", "grain 2 | 4 | 8 | 16", "before | after". Every
 * panel keeps its own pixels (no scaling), so a panel is the picture its builder drew.
 */
export function panelGrid(panels: Panel[], columns = panels.length, background = "#ffffff"): Drawing {
  const cellWidth = Math.max(...panels.map((p) => p.drawing.width));
  const cellHeight = Math.max(...panels.map((p) => p.drawing.height)) + CAPTION_HEIGHT;
  const rows = Math.ceil(panels.length / columns);
  const shapes: Shape[] = [];
  panels.forEach((panel, index) => {
    const x = (index % columns) * cellWidth;
    const y = Math.floor(index / columns) * cellHeight;
    const { width, height } = panel.drawing;
    // The panel's own background, then its shapes, under its caption.
    shapes.push({
      type: "polyline",
      role: "legend",
      points: [
        x,
        y + CAPTION_HEIGHT,
        x + width,
        y + CAPTION_HEIGHT,
        x + width,
        y + CAPTION_HEIGHT + height,
        x,
        y + CAPTION_HEIGHT + height,
      ],
      closed: true,
      stroke: "#cccccc",
      strokeWidth: 1,
      fill: panel.drawing.background,
      tag: "panel",
    });
    for (const shape of panel.drawing.shapes) shapes.push(translate(shape, x, y + CAPTION_HEIGHT));
    shapes.push({
      type: "text",
      role: "label",
      x: x + width / 2,
      y: y + 18,
      text: panel.caption,
      size: 14,
      fill: "#222222",
      anchor: "middle",
    });
  });
  return { width: cellWidth * columns, height: cellHeight * rows, background, shapes };
}
