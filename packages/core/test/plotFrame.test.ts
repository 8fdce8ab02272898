import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  PLOT_MARGIN,
  type PlotFrame,
  type PolylineShape,
  plotDataX,
  plotDataY,
  plotDrawing,
  plotPixelX,
  plotPixelY,
  plotShapes,
} from "../src/index.js";
import { expectClose } from "./helpers.js";

const frame: PlotFrame = {
  plot: { left: 50, right: 450, top: 20, bottom: 220 },
  xRange: { min: 0, max: 6, step: 1 },
  yRange: { min: -100, max: 300, step: 100 },
};

describe("plot frame: data to pixels and back", () => {
  it("maps the ranges' ends onto the rectangle's edges, y up", () => {
    expect(plotPixelX(frame, 0)).toBe(50);
    expect(plotPixelX(frame, 6)).toBe(450);
    expect(plotPixelX(frame, 3)).toBe(250);
    expect(plotPixelY(frame, -100)).toBe(220);
    expect(plotPixelY(frame, 300)).toBe(20);
    expect(plotPixelY(frame, 0)).toBe(170);
    expect(plotDataX(frame, 250)).toBe(3);
    expect(plotDataY(frame, 170)).toBe(0);
    // Outside the rectangle the maps extrapolate (the caller clamps).
    expect(plotDataX(frame, 10)).toBeCloseTo(-0.6, 12);
  });

  it("property: the inverse maps undo the maps", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e3, max: 1e3, noNaN: true }),
        fc.double({ min: -1e3, max: 1e3, noNaN: true }),
        (x, y) => {
          expect(plotDataX(frame, plotPixelX(frame, x))).toBeCloseTo(x, 9);
          expect(plotDataY(frame, plotPixelY(frame, y))).toBeCloseTo(y, 9);
        },
      ),
    );
  });
});

describe("plotShapes with a frame and margins", () => {
  const spec = {
    title: "v(t)",
    xLabel: "",
    yLabel: "",
    series: [{ x: [0, 1, 2, 3], y: [0, 5, 5, 0] }],
  };

  it("the series polyline is drawn with the layout's own frame", () => {
    const layout = plotShapes(spec, { left: 0, top: 0, width: 300, height: 150 });
    const line = layout.shapes.find((s) => s.type === "polyline" && s.role === "curve") as PolylineShape;
    const expected: number[] = [];
    for (let i = 0; i < 4; i++)
      expected.push(plotPixelX(layout, spec.series[0]!.x[i]!), plotPixelY(layout, spec.series[0]!.y[i]!));
    expect(line.points).toEqual(expected);
    // The default margins are the report figures'.
    expect(layout.plot).toEqual({
      left: PLOT_MARGIN.left,
      right: 300 - PLOT_MARGIN.right,
      top: PLOT_MARGIN.top,
      bottom: 150 - PLOT_MARGIN.bottom,
    });
  });

  it("a compact margin moves the data rectangle; empty labels draw no text", () => {
    const margin = { left: 40, right: 8, top: 22, bottom: 20 };
    const layout = plotShapes(spec, { left: 10, top: 100, width: 300, height: 150 }, { margin });
    expect(layout.plot).toEqual({ left: 50, right: 302, top: 122, bottom: 230 });
    const texts = layout.shapes
      .filter((s) => s.type === "text")
      .map((s) => (s.type === "text" ? s.text : ""));
    expect(texts).not.toContain("");
    expect(texts).toContain("v(t)");
    const line = layout.shapes.find((s) => s.type === "polyline" && s.role === "curve") as PolylineShape;
    expectClose(line.points.slice(0, 2), [50, 230]);
  });

  it("plotDrawing gives each stacked plot's frame", () => {
    const drawing = plotDrawing([spec, spec], { width: 400, panelHeight: 100, margin: PLOT_MARGIN });
    expect(drawing.frames).toHaveLength(2);
    expect(drawing.frames[1]!.plot.top).toBe(100 + PLOT_MARGIN.top);
    expect(drawing.frames[0]!.xRange).toEqual(drawing.axes[0]!.x);
    expect(drawing.frames[0]!.yRange).toEqual(drawing.axes[0]!.y);
  });
});
