import {
  type PlotFrame,
  type PlotMargin,
  type PlotSpec,
  plotDataX,
  plotPixelX,
  plotPixelY,
  plotShapes,
} from "@animlab/core";
import { SvgDrawingRenderer } from "../render/svgDrawingRenderer.js";
import { el } from "../ui/dom.js";
import { setSvgAttributes, svgEl, svgText } from "../ui/svg.js";

/** Margins of a studio plot: the title on the first line, tick labels left and below. */
const MARGIN: PlotMargin = { left: 54, right: 14, top: 28, bottom: 24 };
/** Pixels the pointer may stray outside the data rectangle and still hover or seek. */
const SLACK = 12;

export interface InteractivePlotOptions {
  /** data-testid of the plot's <svg>. */
  testId: string;
  /** Its accessible name. */
  label: string;
  /** The pointer is over data x (clamped to the domain), or left the plot (null). */
  hover?(x: number | null): void;
  /** A press at data x, then every move of the drag (clamped to the domain). */
  seek?(x: number): void;
}

/**
 * One live plot of the Motion lab: core's plotShapes drawn at the plot's own size on screen
 * (redrawn when it is resized, so text stays at its pixel size), and a thin overlay on top: the
 * current-time cursor, the hover crosshair with its value label, and whatever markers the
 * owner adds to `overlay`. Pointer positions become data values through core's plot frame
 * (plotDataX), the same map the drawing used, so the crosshair sits on the pointer exactly.
 */
export class InteractivePlot {
  readonly element: HTMLElement;
  readonly svg: SVGSVGElement;
  /** The owner's own overlay shapes (markers), drawn above the plot and below the crosshair. */
  readonly overlay: SVGGElement;
  /** The plot's frame on screen (null until it has a size). */
  frame: PlotFrame | null = null;
  private readonly drawing: SVGSVGElement;
  private readonly renderer: SvgDrawingRenderer;
  private readonly cursor: SVGLineElement;
  private readonly crosshair: SVGGElement;
  private readonly crossX: SVGLineElement;
  private readonly crossY: SVGLineElement;
  private readonly dot: SVGCircleElement;
  private readonly tag: SVGGElement;
  private readonly tagBox: SVGRectElement;
  private readonly tagText: SVGTextElement;
  private spec: PlotSpec | null = null;
  private domain: [number, number] = [0, 1];
  private size = { width: 0, height: 0 };
  private cursorX: number | null = null;
  private hovered: { x: number; y: number; text: string } | null = null;
  private dragging: number | null = null;
  private readonly layoutListeners: (() => void)[] = [];

  constructor(private readonly options: InteractivePlotOptions) {
    this.drawing = svgEl("svg", { class: "plot-drawing" });
    this.renderer = new SvgDrawingRenderer(this.drawing);
    this.overlay = svgEl("g", { class: "plot-overlay" });
    this.cursor = svgEl("line", { class: "plot-time-cursor", "data-testid": `${options.testId}-cursor` });
    this.crossX = svgEl("line", { class: "crosshair-line" });
    this.crossY = svgEl("line", { class: "crosshair-line" });
    this.dot = svgEl("circle", { class: "crosshair-dot", r: 3.5 });
    this.tagBox = svgEl("rect", { class: "crosshair-tag-box", rx: 3 });
    this.tagText = svgText("", { class: "crosshair-tag-text" });
    this.tag = svgEl("g", { class: "crosshair-tag" }, [this.tagBox, this.tagText]);
    this.crosshair = svgEl(
      "g",
      { class: "plot-crosshair", "data-testid": `${options.testId}-crosshair`, visibility: "hidden" },
      [this.crossX, this.crossY, this.dot, this.tag],
    );
    this.svg = svgEl(
      "svg",
      {
        class: `motion-plot-svg${options.seek ? " seekable" : ""}`,
        role: "img",
        "aria-label": options.label,
        "data-testid": options.testId,
      },
      [this.drawing, this.overlay, this.cursor, this.crosshair],
    );
    this.element = el("div", { className: "motion-plot" }, [this.svg]);
    this.listen();
    if (typeof ResizeObserver !== "undefined") new ResizeObserver(() => this.draw()).observe(this.element);
  }

  /** Calls `listener` after every redraw (a new spec or a new size): overlays re-place themselves. */
  onLayout(listener: () => void): void {
    this.layoutListeners.push(listener);
  }

  /** Shows `spec`; pointer values are clamped to `domain` (the data's x extent). */
  setSpec(spec: PlotSpec, domain: [number, number], label?: string): void {
    this.spec = spec;
    this.domain = domain;
    if (label) this.svg.setAttribute("aria-label", label);
    this.draw(true);
  }

  /** The current-time cursor at data x (null: none). */
  setCursor(x: number | null): void {
    this.cursorX = x;
    this.placeCursor();
  }

  /** The crosshair at data (x, y) with a value label, or hidden (null). */
  setHover(hover: { x: number; y: number; text: string } | null): void {
    this.hovered = hover;
    this.placeCrosshair();
  }

  /** Page pixel of data (x, y) in this plot (for overlays), or null before the first layout. */
  pixel(x: number, y: number): [number, number] | null {
    const { frame } = this;
    return frame ? [plotPixelX(frame, x), plotPixelY(frame, y)] : null;
  }

  private draw(force = false): void {
    const width = Math.round(this.element.clientWidth);
    const height = Math.round(this.element.clientHeight);
    if (!this.spec || width <= 0 || height <= 0) return;
    if (!force && width === this.size.width && height === this.size.height) return;
    this.size = { width, height };
    const layout = plotShapes(this.spec, { left: 0, top: 0, width, height }, { margin: MARGIN });
    this.frame = { plot: layout.plot, xRange: layout.xRange, yRange: layout.yRange };
    this.renderer.render({ width, height, background: "#ffffff", shapes: layout.shapes });
    setSvgAttributes(this.svg, { viewBox: `0 0 ${width} ${height}` });
    const { plot } = layout;
    this.svg.dataset.plotLeft = String(plot.left);
    this.svg.dataset.plotRight = String(plot.right);
    this.svg.dataset.plotTop = String(plot.top);
    this.svg.dataset.plotBottom = String(plot.bottom);
    this.svg.dataset.xMin = String(layout.xRange.min);
    this.svg.dataset.xMax = String(layout.xRange.max);
    this.svg.dataset.yMin = String(layout.yRange.min);
    this.svg.dataset.yMax = String(layout.yRange.max);
    for (const listener of this.layoutListeners) listener();
    this.placeCursor();
    this.placeCrosshair();
  }

  private placeCursor(): void {
    const { frame, cursorX } = this;
    if (!frame || cursorX === null) {
      this.cursor.setAttribute("visibility", "hidden");
      return;
    }
    const px = round(plotPixelX(frame, cursorX));
    setSvgAttributes(this.cursor, {
      visibility: "visible",
      x1: px,
      x2: px,
      y1: frame.plot.top,
      y2: frame.plot.bottom,
      "data-x": cursorX,
    });
  }

  private placeCrosshair(): void {
    const { frame, hovered } = this;
    if (!frame || !hovered) {
      this.crosshair.setAttribute("visibility", "hidden");
      return;
    }
    const { plot } = frame;
    const px = round(plotPixelX(frame, hovered.x));
    const py = round(Math.min(plot.bottom, Math.max(plot.top, plotPixelY(frame, hovered.y))));
    setSvgAttributes(this.crosshair, { visibility: "visible", "data-x": hovered.x, "data-y": hovered.y });
    setSvgAttributes(this.crossX, { x1: px, x2: px, y1: plot.top, y2: plot.bottom });
    setSvgAttributes(this.crossY, { x1: plot.left, x2: plot.right, y1: py, y2: py });
    setSvgAttributes(this.dot, { cx: px, cy: py });
    if (this.tagText.textContent !== hovered.text) this.tagText.textContent = hovered.text;
    // The label sits beside the dot, on the side with room, inside the data rectangle.
    const width = 7 * hovered.text.length + 10;
    const right = px + 8 + width <= plot.right;
    const x = right ? px + 8 : px - 8 - width;
    const y = Math.max(plot.top + 2, Math.min(plot.bottom - 20, py - 24));
    setSvgAttributes(this.tagBox, { x: round(x), y: round(y), width, height: 18 });
    setSvgAttributes(this.tagText, { x: round(x + 5), y: round(y + 13) });
  }

  /** The data x under a pointer event, clamped to the domain; null when it is far outside. */
  private dataX(event: PointerEvent): number | null {
    const { frame } = this;
    if (!frame) return null;
    const box = this.svg.getBoundingClientRect();
    const px = event.clientX - box.left;
    const py = event.clientY - box.top;
    const { plot } = frame;
    if (
      px < plot.left - SLACK ||
      px > plot.right + SLACK ||
      py < plot.top - SLACK ||
      py > plot.bottom + SLACK
    )
      return null;
    const x = plotDataX(frame, px);
    return Math.min(this.domain[1], Math.max(this.domain[0], x));
  }

  private listen(): void {
    const { svg, options } = this;
    svg.addEventListener("pointermove", (event) => {
      const x = this.dataX(event);
      if (this.dragging === event.pointerId && x !== null) options.seek?.(x);
      options.hover?.(x);
    });
    svg.addEventListener("pointerleave", () => {
      if (this.dragging === null) options.hover?.(null);
    });
    svg.addEventListener("pointerdown", (event) => {
      if (!options.seek || event.button !== 0) return;
      const x = this.dataX(event);
      if (x === null) return;
      event.preventDefault();
      svg.setPointerCapture(event.pointerId);
      this.dragging = event.pointerId;
      svg.classList.add("seeking");
      options.seek(x);
    });
    const end = (event: PointerEvent) => {
      if (this.dragging !== event.pointerId) return;
      this.dragging = null;
      svg.classList.remove("seeking");
    };
    svg.addEventListener("pointerup", end);
    svg.addEventListener("pointercancel", end);
  }
}

function round(value: number): number {
  return Math.round(value * 100) / 100;
}
