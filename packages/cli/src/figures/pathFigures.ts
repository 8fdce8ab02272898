import {
  buildPathCurve,
  fitView,
  type PathScene,
  pathSceneDrawing,
  type Shape,
  seriesColor,
  tessellateCurve,
  toViewFlat,
} from "@animlab/core";
import { readExample } from "./examples.js";
import type { FigureSection } from "./figureSet.js";
import { panelGrid } from "./layout.js";

/** The grains of the coarse-to-fine figure (points emitted per segment). */
export const GRAINS = [1, 3, 6, 12] as const;
/** The knot exponents of the Catmull–Rom figure. */
const ALPHAS = [
  { alpha: 0, label: "uniform (α = 0)" },
  { alpha: 0.5, label: "centripetal (α = 0.5)" },
  { alpha: 1, label: "chordal (α = 1)" },
] as const;

/** Lab 1, path curves: the reference curve, the tension sweep, Catmull–Rom α, grain. */
export function pathSection(examples: string): FigureSection {
  const reference = readExample(examples, "path-reference.json", "path");
  const sweep = readExample(examples, "path-tension-sweep.json", "path");
  const uneven = readExample(examples, "path-uneven-centripetal.json", "path");
  const points = reference.path.points.length;
  return {
    id: "path",
    title: "Path curves: Cardinal splines",
    reportTitle: "路径控制曲线 Path curves (Cardinal splines)",
    discuss: [
      "How the matrix M(τ) of the Cardinal spline maps to the code (which entry multiplies which control point).",
      "What τ does to the shape: τ = 0 gives straight segments, larger τ rounder curves and longer tangents.",
      "Why the first and last control points are duplicated (the phantom points) and what the grain changes.",
    ],
    figures: [
      {
        kind: "picture",
        name: "path/reference",
        title: reference.title,
        caption: `The reference curve: a Cardinal spline at τ = ${tauOf(reference)} through ${points} control points (red, numbered), the grain = ${reference.path.grain} points the algorithm emits per segment (black dots) and the control polygon (dashed).`,
        draw: () => pathSceneDrawing(reference),
      },
      {
        kind: "picture",
        name: "path/tension-sweep",
        title: sweep.title,
        caption: `The tension sweep: the same control points with the Cardinal spline at τ = ${(sweep.display.compareTensions ?? []).join(", ")} overlaid. τ = 0 joins the points with straight segments; the tangents, and the roundness, grow with τ.`,
        draw: () => pathSceneDrawing(sweep),
      },
      {
        kind: "picture",
        name: "path/catmull-rom-alpha",
        title: "Uniform, centripetal and chordal Catmull–Rom on unevenly spaced points",
        caption:
          "Catmull–Rom splines through unevenly spaced control points with knot exponent α = 0 (uniform: overshoots and loops where the points crowd), α = 0.5 (centripetal: no cusps or self-intersections) and α = 1 (chordal).",
        draw: () => catmullRomComparison(uneven),
      },
      {
        kind: "picture",
        name: "path/grain",
        title: "Grain from coarse to fine",
        caption: `The reference curve emitted with grain = ${GRAINS.join(", ")} points per segment: the same spline, sampled more finely; a coarse grain shows the polyline a program would draw.`,
        draw: () => grainFigure(reference),
      },
    ],
    tables: [],
  };
}

function tauOf(scene: PathScene): string {
  return scene.path.curve.type === "cardinal" ? String(scene.path.curve.tension) : scene.path.curve.type;
}

/** The three Catmull–Rom parameterizations overlaid in one view, with a legend. */
function catmullRomComparison(scene: PathScene) {
  const { width, height } = scene.display;
  const curves = ALPHAS.map(
    ({ alpha }) =>
      tessellateCurve(buildPathCurve({ ...scene.path, curve: { type: "catmull-rom", alpha } }), 64).coords,
  );
  const all: number[] = scene.path.points.flat();
  for (const c of curves) for (let i = 0; i < c.length; i++) all.push(c[i]!);
  const legendSpace = ALPHAS.length * 20;
  const fitted = fitView(all, width, height - legendSpace, 40);
  const view = { ...fitted, offsetY: fitted.offsetY + legendSpace };
  // The control points and polygon as the Path lab draws them, in the shared view; the curves on top.
  const base = pathSceneDrawing(
    { ...scene, display: { ...scene.display, showSamples: false, showControlPolygon: true } },
    { view },
  );
  const shapes: Shape[] = base.shapes.filter((shape) => shape.role !== "curve");
  const legend: Shape[] = [];
  ALPHAS.forEach(({ label }, index) => {
    const color = seriesColor(index);
    shapes.splice(1 + index, 0, {
      type: "polyline",
      role: "compare-curve",
      points: toViewFlat(view, curves[index]!),
      closed: false,
      stroke: color,
      strokeWidth: 2,
      tag: label,
    });
    const y = 18 + index * 20;
    legend.push(
      {
        type: "polyline",
        role: "legend",
        points: [14, y, 44, y],
        closed: false,
        stroke: color,
        strokeWidth: 3,
        tag: label,
      },
      { type: "text", role: "legend", x: 52, y: y + 4, text: label, size: 13, fill: "#222222" },
    );
  });
  return { ...base, shapes: [...shapes, ...legend] };
}

/** The reference curve at each grain, 2 × 2 panels of half the scene's size in one view. */
function grainFigure(scene: PathScene) {
  const width = Math.round(scene.display.width / 2);
  const height = Math.round(scene.display.height / 2);
  const small = (grain: number): PathScene => ({
    ...scene,
    path: { ...scene.path, grain },
    display: { ...scene.display, width, height, showLabels: false },
  });
  const view = pathSceneDrawing(small(GRAINS[0]), { padding: 24 }).view;
  return panelGrid(
    GRAINS.map((grain) => ({
      drawing: pathSceneDrawing(small(grain), { view }),
      caption: `grain = ${grain}`,
    })),
    2,
  );
}
