import { gridLines, svgNumber, toScene, toView, type ViewTransform } from "@animlab/core";
import { formatNumber } from "../ui/format.js";
import { SVG_NS } from "../ui/svg.js";
import type { GridSetting } from "./gridPreference.js";
import { drawingUnitsPerPixel } from "./pointerMapping.js";

/** Labels sit this far (CSS px on screen) from their axis. */
const LABEL_GAP_PX = 4;
/** The labels' size on screen (CSS px), whatever the drawing's scale (a phone shows 800 units in 350 px). */
const LABEL_SIZE_PX = 11;

function svgElement<K extends keyof SVGElementTagNameMap>(
  tag: K,
  className: string,
  attributes: Record<string, string | number>,
): SVGElementTagNameMap[K] {
  const element = document.createElementNS(SVG_NS, tag);
  element.setAttribute("class", className);
  // Numbers written as core writes its shapes' (svgNumber), so a line and a point on it agree.
  for (const [name, value] of Object.entries(attributes))
    element.setAttribute(name, typeof value === "number" ? svgNumber(value) : value);
  return element;
}

/**
 * The 2D view's grid and axes: a light line at every multiple of the grid step over the visible
 * range (core's gridLines), the x and y axes through the scene's origin in a darker line with
 * "x" and "y" at their ends, and the values of the labelled multiples along them (along the
 * drawing's bottom and left edges when an axis is out of view). It is one <g> of the view's own,
 * under core's drawing (the renderer's underlay), and never part of an export.
 */
export class GridLayer {
  readonly element: SVGGElement = document.createElementNS(SVG_NS, "g");
  private drawnFor = "";
  /** The last render's arguments, to draw again when the view's size on screen changes. */
  private last: [GridSetting, ViewTransform, number, number] | null = null;
  private resize: ResizeObserver | null = null;

  constructor() {
    this.element.setAttribute("class", "view-grid");
    this.element.dataset.testid = "view-grid";
  }

  /** Draws the grid of `setting` over the width × height drawing seen through `view`. */
  render(setting: GridSetting, view: ViewTransform, width: number, height: number): void {
    this.last = [setting, view, width, height];
    // Drawing units per CSS px: labels and their gaps keep their size on screen.
    const svg = this.element.ownerSVGElement;
    const unitsPerPx = svg && setting.enabled ? drawingUnitsPerPixel(svg) : 1;
    if (svg && !this.resize && typeof ResizeObserver !== "undefined") {
      this.resize = new ResizeObserver(() => {
        if (this.last) this.render(...this.last);
      });
      this.resize.observe(svg);
    }
    const key = setting.enabled
      ? `${setting.step}|${view.scale}|${view.offsetX}|${view.offsetY}|${width}|${height}|${unitsPerPx.toFixed(3)}`
      : "off";
    if (key === this.drawnFor) return;
    this.drawnFor = key;
    this.element.replaceChildren();
    this.element.style.display = setting.enabled ? "" : "none";
    if (!setting.enabled) return;
    const labelGap = LABEL_GAP_PX * unitsPerPx;
    this.element.style.setProperty("--grid-label-size", `${svgNumber(LABEL_SIZE_PX * unitsPerPx)}px`);
    const [minX, minY] = toScene(view, 0, height);
    const [maxX, maxY] = toScene(view, width, 0);
    const grid = gridLines({ minX: minX!, maxX: maxX!, minY: minY!, maxY: maxY! }, setting.step);
    const originX = toView(view, 0, 0)[0]!;
    const originY = toView(view, 0, 0)[1]!;
    const xAxisShown = originY >= 0 && originY <= height;
    const yAxisShown = originX >= 0 && originX <= width;
    const labelled = (value: number) =>
      Math.abs(value / grid.labelStep - Math.round(value / grid.labelStep)) < 1e-9;
    const lines = svgElement("g", "grid-lines", {});
    const labels = svgElement("g", "grid-labels", {});
    for (const x of grid.xs) {
      const vx = toView(view, x, 0)[0]!;
      const axis = x === 0;
      lines.append(
        svgElement("line", axis ? "grid-axis" : "grid-line", {
          x1: vx,
          y1: 0,
          x2: vx,
          y2: height,
          "data-x": x,
        }),
      );
      if (labelled(x) && !(axis && xAxisShown)) {
        const y = xAxisShown ? originY + labelGap : height - labelGap;
        const label = svgElement("text", "grid-value", {
          x: vx + labelGap / 2,
          y,
          "dominant-baseline": xAxisShown ? "hanging" : "auto",
        });
        label.textContent = formatNumber(x);
        labels.append(label);
      }
    }
    for (const y of grid.ys) {
      const vy = toView(view, 0, y)[1]!;
      const axis = y === 0;
      lines.append(
        svgElement("line", axis ? "grid-axis" : "grid-line", {
          x1: 0,
          y1: vy,
          x2: width,
          y2: vy,
          "data-y": y,
        }),
      );
      if (labelled(y) && !axis) {
        const x = yAxisShown ? originX + labelGap : labelGap;
        const label = svgElement("text", "grid-value", { x, y: vy - labelGap / 2 });
        label.textContent = formatNumber(y);
        labels.append(label);
      }
    }
    if (xAxisShown) {
      const name = svgElement("text", "grid-axis-name", {
        x: width - labelGap,
        y: originY - labelGap,
        "text-anchor": "end",
        "data-testid": "grid-axis-x",
      });
      name.textContent = "x";
      labels.append(name);
    }
    if (yAxisShown) {
      const name = svgElement("text", "grid-axis-name", {
        x: originX + labelGap,
        y: labelGap,
        "dominant-baseline": "hanging",
        "data-testid": "grid-axis-y",
      });
      name.textContent = "y";
      labels.append(name);
    }
    if (xAxisShown && yAxisShown) {
      const origin = svgElement("text", "grid-value", {
        x: originX + labelGap / 2,
        y: originY + labelGap,
        "dominant-baseline": "hanging",
      });
      origin.textContent = "0";
      labels.append(origin);
    }
    this.element.append(lines, labels);
  }
}
