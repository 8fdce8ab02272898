import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  axisTicks,
  type CircleShape,
  cylinderMesh,
  ffdDrawing,
  ffdFitView,
  initialControlPoints,
  meshWireTrails,
  niceRange,
  niceStep,
  type PolylineShape,
  plotDrawing,
  tickLabel,
} from "../src/index.js";
import { expectClose } from "./helpers.js";

// A unit lattice 1 × 1 × 1 (8 control points) at the origin.
const unitLattice = {
  origin: [0, 0, 0] as [number, number, number],
  s: [1, 0, 0] as [number, number, number],
  t: [0, 1, 0] as [number, number, number],
  u: [0, 0, 1] as [number, number, number],
  l: 1,
  m: 1,
  n: 1,
};
const view = { scale: 10, offsetX: 100, offsetY: 200 };
const circles = (shapes: { type: string }[]) => shapes.filter((s) => s.type === "circle") as CircleShape[];

function drawPoint(point: [number, number, number], camera: { azimuth: number; elevation: number }) {
  const drawing = ffdDrawing({
    divisions: [1, 1, 1],
    controlPoints: Array.from({ length: 8 }, () => point).flat(),
    positions: point,
    wire: [Uint32Array.of(0, 0)],
    camera,
    width: 400,
    height: 300,
    view,
  });
  const c = circles(drawing.shapes)[0]!;
  const wire = drawing.shapes.find((s) => s.type === "polyline" && s.tag === "mesh") as PolylineShape;
  return { control: [c.cx, c.cy], mesh: wire.points.slice(0, 2) };
}

describe("ffdDrawing: orthographic projection into the picture", () => {
  it("projects known points exactly: px = offsetX + scale X·right, py = offsetY − scale X·up", () => {
    const p: [number, number, number] = [1, 2, 3];
    // Front view (θ = φ = 0): right = x, up = y.
    const front = drawPoint(p, { azimuth: 0, elevation: 0 });
    expectClose(front.control, [110, 180], 1e-12);
    expectClose(front.mesh, [110, 180], 1e-12);
    // Side view (θ = 90°): right = (0, 0, −1), so screen x = −z.
    expectClose(drawPoint(p, { azimuth: 90, elevation: 0 }).control, [100 - 30, 180], 1e-12);
    // From above (φ = 90°, θ = 0): up = (0, 0, −1), screen y = −z.
    expectClose(drawPoint(p, { azimuth: 0, elevation: 90 }).control, [110, 200 + 30], 1e-12);
    // θ = 45°, φ = 0: right = (√½, 0, −√½).
    const h = Math.SQRT1_2;
    expectClose(drawPoint(p, { azimuth: 45, elevation: 0 }).control, [100 + 10 * (h - 3 * h), 180], 1e-12);
  });

  it("the projection is linear: the midpoint of two points lands at the midpoint of their images", () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -100, max: 100, noNaN: true }),
          fc.double({ min: -100, max: 100, noNaN: true }),
        ),
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 6, maxLength: 6 }),
        ([azimuth, elevation], xyz) => {
          const camera = { azimuth, elevation: Math.max(-89, Math.min(89, elevation)) };
          const a = xyz.slice(0, 3) as [number, number, number];
          const b = xyz.slice(3) as [number, number, number];
          const mid = a.map((v, i) => (v + b[i]!) / 2) as [number, number, number];
          const pa = drawPoint(a, camera).control;
          const pb = drawPoint(b, camera).control;
          expectClose(drawPoint(mid, camera).control, [(pa[0]! + pb[0]!) / 2, (pa[1]! + pb[1]!) / 2], 1e-9);
        },
      ),
    );
  });

  it("draws every control point and 3 (l+1)(m+1)(n+1)-ish lattice lines of the right lengths", () => {
    const lattice = { ...unitLattice, l: 2, m: 4, n: 2 };
    const controlPoints = initialControlPoints(lattice);
    const drawing = ffdDrawing({
      divisions: [2, 4, 2],
      controlPoints,
      positions: [0.5, 0.5, 0.5],
      wire: [],
      camera: { azimuth: 35, elevation: 20 },
      width: 300,
      height: 200,
    });
    expect(circles(drawing.shapes)).toHaveLength(3 * 5 * 3);
    const lines = drawing.shapes.filter(
      (s) => s.type === "polyline" && s.tag === "lattice",
    ) as PolylineShape[];
    // Lines along S: (m+1)(n+1) of l+1 points; along T: (l+1)(n+1) of m+1; along U: (l+1)(m+1) of n+1.
    expect(lines.map((line) => line.points.length / 2).sort()).toEqual(
      [...Array(15).fill(3), ...Array(9).fill(5), ...Array(15).fill(3)].sort(),
    );
    // The fitted view keeps every control point inside the picture (30 px padding).
    for (const c of circles(drawing.shapes)) {
      expect(c.cx).toBeGreaterThanOrEqual(30 - 1e-9);
      expect(c.cx).toBeLessThanOrEqual(270 + 1e-9);
      expect(c.cy).toBeGreaterThanOrEqual(30 - 1e-9);
      expect(c.cy).toBeLessThanOrEqual(170 + 1e-9);
    }
  });

  it("refuses control points that do not match the divisions, naming the field", () => {
    expect(() =>
      ffdDrawing({
        divisions: [2, 2, 2],
        controlPoints: new Float64Array(8 * 3),
        positions: [],
        wire: [],
        camera: { azimuth: 0, elevation: 0 },
        width: 100,
        height: 100,
      }),
    ).toThrow(/controlPoints.*81 numbers/);
  });

  it("ffdFitView of one point centres it; of a box fits it in the padding", () => {
    const single = ffdFitView([[1, 2, 3]], { azimuth: 0, elevation: 0 }, 200, 100);
    expectClose([single.offsetX + single.scale * 1, single.offsetY - single.scale * 2], [100, 50], 1e-12);
    const box = ffdFitView([initialControlPoints(unitLattice)], { azimuth: 0, elevation: 0 }, 200, 100, 10);
    // Front view of the unit cube: a unit square, height-limited to 80 px.
    expect(box.scale).toBeCloseTo(80, 12);
  });
});

describe("meshWireTrails", () => {
  const edgeSet = (indices: ArrayLike<number>) => {
    const set = new Set<string>();
    for (let t = 0; t < indices.length; t += 3)
      for (let e = 0; e < 3; e++) {
        const a = indices[t + e]!;
        const b = indices[t + ((e + 1) % 3)]!;
        if (a !== b) set.add(`${Math.min(a, b)}-${Math.max(a, b)}`);
      }
    return set;
  };
  const trailEdges = (trails: Uint32Array[]) => {
    const list: string[] = [];
    for (const trail of trails)
      for (let i = 0; i + 1 < trail.length; i++) {
        const a = trail[i]!;
        const b = trail[i + 1]!;
        list.push(`${Math.min(a, b)}-${Math.max(a, b)}`);
      }
    return list;
  };

  it("two triangles sharing an edge: 5 edges, each exactly once", () => {
    const indices = [0, 1, 2, 2, 1, 3];
    const edges = trailEdges(meshWireTrails(indices, 4));
    expect(edges.sort()).toEqual(["0-1", "0-2", "1-2", "1-3", "2-3"]);
  });

  it("a cylinder: every unique edge exactly once, in few trails", () => {
    const mesh = cylinderMesh(0.5, 4, 12, 6);
    const trails = meshWireTrails(mesh.indices, mesh.positions.length / 3);
    const edges = trailEdges(trails);
    const unique = edgeSet(mesh.indices);
    expect(edges.length).toBe(unique.size);
    expect(new Set(edges)).toEqual(unique);
    expect(trails.length).toBeLessThan(unique.size / 4);
  });

  it("property: any triangle soup — every unique edge appears in exactly one trail, once", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 12 }).chain((vertices) =>
          fc.tuple(
            fc.constant(vertices),
            fc
              .array(fc.integer({ min: 0, max: vertices - 1 }), { maxLength: 60 })
              .map((a) => a.slice(0, a.length - (a.length % 3))),
          ),
        ),
        ([vertices, indices]) => {
          const edges = trailEdges(meshWireTrails(indices, vertices));
          const unique = edgeSet(indices);
          expect(edges.length).toBe(unique.size);
          expect(new Set(edges)).toEqual(unique);
        },
      ),
    );
  });

  it("degenerate input: no triangles gives no trails; collapsed triangles give no edges; bad indices are refused", () => {
    expect(meshWireTrails([], 0)).toEqual([]);
    expect(meshWireTrails([1, 1, 1], 2)).toEqual([]);
    expect(() => meshWireTrails([0, 1], 2)).toThrow(AnimlabInputError);
    expect(() => meshWireTrails([0, 1, 5], 3)).toThrow(/indices\[2\].*below 3/);
  });
});

describe("plotDrawing: axes from the data", () => {
  it("nice ranges round out to whole ticks and include 0", () => {
    expect(niceRange([0.3, 7.2])).toEqual({ min: 0, max: 8, step: 2 });
    expect(niceRange([-3.1, 2], 4)).toEqual({ min: -4, max: 2, step: 2 });
    // x axes need not include 0.
    expect(niceRange([2, 6], 4, false)).toEqual({ min: 2, max: 6, step: 1 });
    // A value within rounding of a tick does not open a new interval.
    expect(niceRange([0, 1.0000000000002], 4).max).toBe(1);
    // Degenerate: constant, empty, non-finite.
    expect(niceRange([0, 0])).toEqual({ min: 0, max: 1, step: 0.5 });
    expect(niceRange([], 4, false)).toEqual({ min: 0, max: 1, step: 0.5 });
    expect(niceRange([Number.NaN, 5, Number.POSITIVE_INFINITY])).toEqual({ min: 0, max: 6, step: 2 });
    expect(niceStep(0, 4)).toBe(1);
  });

  it("ticks have no rounding noise and labels use a real minus", () => {
    expect(axisTicks({ min: 0, max: 0.6, step: 0.1 })).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
    expect(tickLabel(-2)).toBe("−2");
    expect(tickLabel(0.3)).toBe("0.3");
  });

  it("property: the y range contains every value and 0, and is a whole number of steps", () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 1, maxLength: 50 }),
        (values) => {
          const r = niceRange(values);
          for (const v of [...values, 0]) {
            expect(v).toBeGreaterThanOrEqual(r.min - 1e-9 * r.step);
            expect(v).toBeLessThanOrEqual(r.max + 1e-9 * r.step);
          }
          const intervals = (r.max - r.min) / r.step;
          expect(Math.abs(intervals - Math.round(intervals))).toBeLessThan(1e-6);
          expect(Math.round(intervals)).toBeGreaterThanOrEqual(1);
        },
      ),
    );
  });

  it("s(t), v(t), a(t) stacked: each plot's axes span its data and the polyline hits the corners", () => {
    const t = Array.from({ length: 11 }, (_, i) => i / 2); // 0 … 5 s
    const s = t.map((x) => x * x); // 0 … 25
    const v = t.map((x) => 2 * x); // 0 … 10
    const a = t.map(() => -2); // constant −2
    const drawing = plotDrawing(
      [
        { title: "s(t)", xLabel: "t (s)", yLabel: "s", series: [{ x: t, y: s }] },
        { title: "v(t)", xLabel: "t (s)", yLabel: "v", series: [{ x: t, y: v }] },
        { title: "a(t)", xLabel: "t (s)", yLabel: "a", series: [{ x: t, y: a }] },
      ],
      { width: 600, panelHeight: 200 },
    );
    expect([drawing.width, drawing.height]).toEqual([600, 600]);
    expect(drawing.axes).toEqual([
      { x: { min: 0, max: 5, step: 1 }, y: { min: 0, max: 25, step: 5 } },
      { x: { min: 0, max: 5, step: 1 }, y: { min: 0, max: 10, step: 2 } },
      { x: { min: 0, max: 5, step: 1 }, y: { min: -2, max: 0, step: 0.5 } },
    ]);
    const lines = drawing.shapes.filter(
      (shape) => shape.type === "polyline" && shape.role === "curve",
    ) as PolylineShape[];
    expect(lines).toHaveLength(3);
    // Plot rectangle of panel 0: left 62, right 584, top 44, bottom 160. s(0) = 0 at the bottom left,
    // s(5) = 25 at the top right.
    expectClose(lines[0]!.points.slice(0, 2), [62, 160], 1e-12);
    expectClose(lines[0]!.points.slice(-2), [584, 44], 1e-12);
    // Panel 2 is offset by 400 px; a = −2 is the bottom of its range.
    expectClose(lines[2]!.points.slice(0, 2), [62, 560], 1e-12);
    const labels = drawing.shapes.filter((shape) => shape.type === "text").map((shape) => shape.text);
    expect(labels).toEqual(expect.arrayContaining(["s(t)", "v(t)", "a(t)", "25", "−2", "−0.5", "t (s)"]));
  });

  it("refuses a plot without series and a series with mismatched x and y", () => {
    expect(() => plotDrawing([])).toThrow(AnimlabInputError);
    expect(() => plotDrawing([{ title: "", xLabel: "", yLabel: "", series: [] }])).toThrow(/series/);
    expect(() =>
      plotDrawing([{ title: "", xLabel: "", yLabel: "", series: [{ x: [0, 1], y: [0] }] }]),
    ).toThrow(/series\[0\].*2 x, 1 y/);
  });
});
