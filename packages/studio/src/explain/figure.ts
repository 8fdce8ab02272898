import { fitView, toView, type ViewTransform } from "@animlab/core";
import { type SvgAttributes, svgEl, svgText } from "../ui/svg.js";

/** Data attributes of a figure element (`data-<name>`), for tests and copy-paste. */
export type FigureData = Record<string, string | number>;

/**
 * A small SVG figure for the Explain panels, in scene coordinates (x right, y up) fitted into
 * the figure by core's fitView. Each update redraws it from scratch (`begin`); the elements
 * carry their scene values as data attributes. Class names start with `fig-` so that they
 * never mix with the lab view's shapes.
 */
export class ExplainFigure {
  readonly element: SVGSVGElement;
  private view: ViewTransform = { scale: 1, offsetX: 0, offsetY: 0 };
  private readonly scratch = [0, 0];

  constructor(
    testId: string,
    label: string,
    readonly width = 280,
    readonly height = 180,
  ) {
    this.element = svgEl("svg", {
      class: "explain-figure",
      viewBox: `0 0 ${width} ${height}`,
      width,
      height,
      role: "img",
      "aria-label": label,
      "data-testid": testId,
    });
  }

  /** Clears the figure and fits the view to `fit` (flat 2D scene coordinates). */
  begin(fit: ArrayLike<number>, padding = 18): void {
    this.element.replaceChildren();
    this.view = fitView(fit, this.width, this.height, padding);
    this.element.dataset.scale = String(this.view.scale);
    this.element.dataset.offsetX = String(this.view.offsetX);
    this.element.dataset.offsetY = String(this.view.offsetY);
  }

  /** Scene point to figure pixel. */
  map(x: number, y: number): [number, number] {
    const p = toView(this.view, x, y, this.scratch);
    return [p[0]!, p[1]!];
  }

  polyline(xy: ArrayLike<number>, className: string, data: FigureData = {}, attrs: SvgAttributes = {}) {
    const parts: string[] = [];
    for (let i = 0; i + 1 < xy.length; i += 2) {
      const [x, y] = this.map(xy[i]!, xy[i + 1]!);
      parts.push(`${round(x)},${round(y)}`);
    }
    return this.add(
      svgEl("polyline", { class: className, points: parts.join(" "), fill: "none", ...attrs }),
      data,
    );
  }

  circle(x: number, y: number, r: number, className: string, data: FigureData = {}) {
    const [cx, cy] = this.map(x, y);
    return this.add(svgEl("circle", { class: className, cx: round(cx), cy: round(cy), r }), data);
  }

  text(x: number, y: number, text: string, className: string, dx = 6, dy = -6) {
    const [px, py] = this.map(x, y);
    return this.add(svgText(text, { class: className, x: round(px + dx), y: round(py + dy) }), {});
  }

  /** A diamond (a square on its corner) of half-diagonal `r`: the phantom-point marker. */
  diamond(x: number, y: number, r: number, className: string, data: FigureData = {}) {
    const [cx, cy] = this.map(x, y);
    const points = [
      [cx, cy - r],
      [cx + r, cy],
      [cx, cy + r],
      [cx - r, cy],
    ]
      .map(([px, py]) => `${round(px!)},${round(py!)}`)
      .join(" ");
    const node = this.add(svgEl("polygon", { class: className, points }), data);
    node.dataset.cx = String(round(cx));
    node.dataset.cy = String(round(cy));
    return node;
  }

  /** A line from (x0, y0) to (x1, y1) with an arrowhead at its end (omitted if it is a dot). */
  arrow(x0: number, y0: number, x1: number, y1: number, className: string, data: FigureData = {}) {
    const [ax, ay] = this.map(x0, y0);
    const [bx, by] = this.map(x1, y1);
    const group = svgEl("g", { class: className });
    group.append(svgEl("line", { x1: round(ax), y1: round(ay), x2: round(bx), y2: round(by) }));
    const length = Math.hypot(bx - ax, by - ay);
    if (length > 1) {
      const ux = (bx - ax) / length;
      const uy = (by - ay) / length;
      const head = Math.min(7, length / 2);
      const left = `${round(bx - head * ux + 0.5 * head * uy)},${round(by - head * uy - 0.5 * head * ux)}`;
      const right = `${round(bx - head * ux - 0.5 * head * uy)},${round(by - head * uy + 0.5 * head * ux)}`;
      group.append(svgEl("polygon", { points: `${round(bx)},${round(by)} ${left} ${right}` }));
    }
    return this.add(group, data);
  }

  private add<T extends SVGElement>(node: T, data: FigureData): T {
    for (const [name, value] of Object.entries(data)) node.dataset[name] = String(value);
    this.element.append(node);
    return node;
  }
}

function round(value: number): number {
  return Math.round(value * 100) / 100;
}
