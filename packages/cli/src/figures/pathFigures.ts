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
import { type FiguresMessages, sceneTitle } from "./locales/index.js";

/** The grains of the coarse-to-fine figure (points emitted per segment). */
export const GRAINS = [1, 3, 6, 12] as const;
/** The knot exponents of the Catmull–Rom figure, with their legend labels. */
function alphas(m: FiguresMessages) {
  return [
    { alpha: 0, label: m("path.alphaUniform") },
    { alpha: 0.5, label: m("path.alphaCentripetal") },
    { alpha: 1, label: m("path.alphaChordal") },
  ] as const;
}

/** Lab 1, path curves: the reference curve, the tension sweep, Catmull–Rom α, grain. */
export function pathSection(examples: string, m: FiguresMessages): FigureSection {
  const reference = readExample(examples, "path-reference.json", "path");
  const sweep = readExample(examples, "path-tension-sweep.json", "path");
  const uneven = readExample(examples, "path-uneven-centripetal.json", "path");
  const points = reference.path.points.length;
  return {
    id: "path",
    title: m("path.title"),
    reportTitle: m("path.reportTitle"),
    discuss: m("path.discuss", { returnObjects: true }),
    figures: [
      {
        kind: "picture",
        name: "path/reference",
        title: sceneTitle(m, reference.title),
        caption: m("path.referenceCaption", {
          tau: tauOf(reference),
          points: String(points),
          grain: String(reference.path.grain),
        }),
        draw: () => pathSceneDrawing(reference),
      },
      {
        kind: "picture",
        name: "path/tension-sweep",
        title: sceneTitle(m, sweep.title),
        caption: m("path.sweepCaption", { taus: (sweep.display.compareTensions ?? []).join(", ") }),
        draw: () => pathSceneDrawing(sweep),
      },
      {
        kind: "picture",
        name: "path/catmull-rom-alpha",
        title: m("path.catmullRomTitle"),
        caption: m("path.catmullRomCaption"),
        draw: () => catmullRomComparison(uneven, m),
      },
      {
        kind: "picture",
        name: "path/grain",
        title: m("path.grainTitle"),
        caption: m("path.grainCaption", { grains: GRAINS.join(", ") }),
        draw: () => grainFigure(reference, m),
      },
    ],
    tables: [],
  };
}

function tauOf(scene: PathScene): string {
  return scene.path.curve.type === "cardinal" ? String(scene.path.curve.tension) : scene.path.curve.type;
}

/** The three Catmull–Rom parameterizations overlaid in one view, with a legend. */
function catmullRomComparison(scene: PathScene, m: FiguresMessages) {
  const ALPHAS = alphas(m);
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
function grainFigure(scene: PathScene, m: FiguresMessages) {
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
      caption: m("path.grainPanel", { grain: String(grain) }),
    })),
    2,
  );
}
