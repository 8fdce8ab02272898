import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { type CircleShape, type PolylineShape, parseSceneOfKind, pathSceneDrawing } from "../src/index.js";
import { legendPlacement } from "../src/render/legendPlacement.js";
import { fadedColor } from "../src/render/palette.js";

const root = join(__dirname, "../../..");
const reference = JSON.parse(readFileSync(join(root, "examples/path-reference.json"), "utf8"));

describe("fadedColor", () => {
  it("mixes a colour with white: c + (255 − c) · amount per channel", () => {
    expect(fadedColor("#0072b2", 0)).toBe("#0072b2");
    expect(fadedColor("#0072b2", 1)).toBe("#ffffff");
    expect(fadedColor("#000000", 0.5)).toBe("#808080"); // 127.5 rounds to 128
    expect(fadedColor("#d55e00", 0.55)).toBe("#ecb78c"); // 213 + 42·0.55, 94 + 161·0.55, 0 + 255·0.55
  });
});

describe("legendPlacement", () => {
  it("takes the corner that holds the fewest drawn points, top-left first among equals", () => {
    const empty = legendPlacement([], 50, 30, 400, 300);
    expect(empty).toEqual({ x: 8, y: 8, width: 50, height: 30 });
    // Points in the top-left and top-right corners: the bottom-left one is free.
    const points = [20, 20, 380, 20, 390, 290];
    expect(legendPlacement(points, 50, 30, 400, 300)).toEqual({ x: 8, y: 262, width: 50, height: 30 });
  });
});

describe("pathSceneDrawing with currentOnTop", () => {
  const scene = parseSceneOfKind(
    {
      ...reference,
      path: { ...reference.path, curve: { type: "cardinal", tension: 0.8 } },
      display: { ...reference.display, compareTensions: [0, 0.25, 0.5, 0.75, 1] },
    },
    "path",
  );
  const drawing = pathSceneDrawing(scene, { currentOnTop: true });
  const roles = drawing.shapes.map((shape) => shape.role);

  it("draws the scene's own τ bold over the five faded references", () => {
    const compared = drawing.shapes.filter((s) => s.role === "compare-curve") as PolylineShape[];
    const current = drawing.shapes.filter((s) => s.role === "current-curve") as PolylineShape[];
    expect(compared.map((c) => c.tag)).toEqual(["τ = 0", "τ = 0.25", "τ = 0.5", "τ = 0.75", "τ = 1"]);
    expect(current).toHaveLength(1);
    expect(current[0]!.tag).toBe("τ = 0.8");
    expect(current[0]!.strokeWidth).toBeGreaterThan(compared[0]!.strokeWidth);
    expect(current[0]!.stroke).toBe(scene.display.curveColor);
    expect(roles.indexOf("current-curve")).toBeGreaterThan(roles.lastIndexOf("compare-curve"));
    // Faded: every reference colour is lighter than the palette's.
    const plain = pathSceneDrawing(scene).shapes.filter((s) => s.role === "compare-curve") as PolylineShape[];
    for (const [i, c] of compared.entries()) expect(c.stroke).toBe(fadedColor(plain[i]!.stroke, 0.55));
  });

  it("puts the grain points on the current curve only", () => {
    const samples = drawing.shapes.filter((s) => s.role === "sample") as CircleShape[];
    expect(samples).toHaveLength(7 * scene.path.grain + 1);
    const current = drawing.shapes.find((s) => s.role === "current-curve") as PolylineShape;
    for (const sample of samples) {
      let nearest = Number.POSITIVE_INFINITY;
      const p = current.points;
      for (let i = 0; i + 3 < p.length; i += 2) {
        const [ax, ay, bx, by] = [p[i]!, p[i + 1]!, p[i + 2]!, p[i + 3]!];
        const t = Math.max(
          0,
          Math.min(
            1,
            ((sample.cx - ax) * (bx - ax) + (sample.cy - ay) * (by - ay)) /
              ((bx - ax) ** 2 + (by - ay) ** 2 || 1),
          ),
        );
        nearest = Math.min(
          nearest,
          Math.hypot(ax + t * (bx - ax) - sample.cx, ay + t * (by - ay) - sample.cy),
        );
      }
      expect(nearest).toBeLessThan(0.5);
    }
  });

  it("has a legend, current entry first, whose box covers no curve vertex or control point", () => {
    const box = drawing.shapes.find(
      (s) => s.role === "legend" && s.type === "polyline" && s.closed,
    ) as PolylineShape;
    const [x0, y0, x1, , , y1] = box.points as [number, number, number, number, number, number];
    const texts = drawing.shapes.filter(
      (s) => s.type === "text" && (s.role === "legend" || s.role === "legend-current"),
    );
    expect(texts.map((t) => (t.type === "text" ? t.text : ""))).toEqual([
      "τ = 0.8 (current)",
      "τ = 0",
      "τ = 0.25",
      "τ = 0.5",
      "τ = 0.75",
      "τ = 1",
    ]);
    for (const shape of drawing.shapes) {
      const points =
        shape.type === "polyline" && (shape.role === "compare-curve" || shape.role === "current-curve")
          ? shape.points
          : shape.type === "circle"
            ? [shape.cx, shape.cy]
            : [];
      for (let i = 0; i + 1 < points.length; i += 2) {
        const inside = points[i]! >= x0 && points[i]! <= x1 && points[i + 1]! >= y0 && points[i + 1]! <= y1;
        expect(inside).toBe(false);
      }
    }
  });

  it("without currentOnTop the compared curves are drawn alone, as the CLI's figures show them", () => {
    const plain = pathSceneDrawing(scene);
    expect(plain.shapes.filter((s) => s.role === "current-curve")).toHaveLength(0);
    expect(plain.shapes.filter((s) => s.role === "compare-curve")).toHaveLength(5);
  });
});
