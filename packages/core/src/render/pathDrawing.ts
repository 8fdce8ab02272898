import { buildPathCurve } from "../build/pathCurve.js";
import { cardinalSpline } from "../curves/cardinal.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { sampleCurve, tessellateCurve } from "../curves/sampling.js";
import { tangentHandles } from "../curves/tangentHandles.js";
import type { PathScene } from "../scene/schema.js";
import type { CircleShape, Drawing, Shape, TextShape } from "./drawing.js";
import { legendPlacement } from "./legendPlacement.js";
import {
  CONTROL_POINT_COLOR,
  fadedColor,
  GUIDE_COLOR,
  HIGHLIGHT_COLOR,
  SAMPLE_COLOR,
  SELECTED_POINT_FILL,
  SELECTED_POINT_RING,
  seriesColor,
  TANGENT_COLOR,
} from "./palette.js";
import { fitView, toViewFlat as mapToView, projectPoints, type ViewTransform } from "./viewTransform.js";

/**
 * Options of pathSceneDrawing: the view, what is highlighted or selected, and how finely the curve
 * is drawn.
 */
export interface PathDrawingOptions {
  /** Keep this transform (the studio holds the view still while points are dragged). */
  view?: ViewTransform;
  /** Padding in pixels around the content when the view is fitted; default 40. */
  padding?: number;
  /** Draw this segment highlighted (the explain panel's segment under the cursor). */
  highlightSegment?: number;
  /** Draw this control point as selected. */
  selectedPoint?: number;
  /** Chords per segment of the drawn curve; default 48. */
  stepsPerSegment?: number;
  /**
   * With compared tensions: draw the scene's own curve (role "current-curve") bold on top, with
   * its grain points, the compared curves faded under it without grain points, and a compact
   * legend in the corner that covers the least (legendPlacement). The highlight and tangents
   * are the scene's curve's. Off (the CLI's figures): the compared curves alone, as before.
   */
  currentOnTop?: boolean;
}

/**
 * The picture of a path scene (pathSceneDrawing), with the view transform it was drawn with (to map
 * the pointer back to the scene: toScene).
 */
export interface PathDrawing extends Drawing {
  view: ViewTransform;
}

const LEGEND_ROW = 20;
/** The compact legend of currentOnTop: row height, font size, swatch length (px). */
const COMPACT_ROW = 16;
const COMPACT_FONT = 11;
const SWATCH = 22;
/** How far the compared curves fade toward white behind the current one (0: not at all). */
const REFERENCE_FADE = 0.55;

/** The legend label of the scene's own curve: its τ, or its kind. */
function currentLabel(scene: PathScene): string {
  const curve = scene.path.curve;
  switch (curve.type) {
    case "cardinal":
      return `τ = ${curve.tension} (current)`;
    case "catmull-rom":
      return `Catmull-Rom α = ${curve.alpha} (current)`;
    case "kochanek-bartels":
      return "Kochanek-Bartels (current)";
  }
}
/** Every curve the path scene shows: the scene's own, or one per compared tension. */
export function pathSceneCurves(scene: PathScene): { curve: PiecewiseCubic; label: string; color: string }[] {
  const { path, display } = scene;
  if (display.compareTensions && display.compareTensions.length > 0) {
    return display.compareTensions.map((tension, index) => ({
      curve: cardinalSpline(path.points, { tension, closed: path.closed, endpoints: path.endpoints }),
      label: `τ = ${tension}`,
      color: seriesColor(index),
    }));
  }
  return [{ curve: buildPathCurve(path), label: "", color: display.curveColor }];
}

/** Builds the picture of a path scene (curve, emitted grain points, control points, guides). */
export function pathSceneDrawing(scene: PathScene, options: PathDrawingOptions = {}): PathDrawing {
  const { path, display } = scene;
  const { width, height } = display;
  const dim = path.dimension;
  const project = (coords: ArrayLike<number>) => projectPoints(coords, dim, display.view);
  const references = pathSceneCurves(scene);
  const compared = references.length > 1 || (display.compareTensions?.length ?? 0) > 0;
  const currentOnTop = Boolean(options.currentOnTop) && compared;
  const own = currentOnTop ? buildPathCurve(path) : null;
  const curves = own
    ? [
        ...references.map((entry) => ({ ...entry, color: fadedColor(entry.color, REFERENCE_FADE) })),
        { curve: own, label: currentLabel(scene), color: display.curveColor },
      ]
    : references;
  const steps = options.stepsPerSegment ?? 48;
  const projectedCurves = curves.map((entry) => project(tessellateCurve(entry.curve, steps).coords));
  const controlCoords = new Float64Array(path.points.flat());
  const projectedControls = project(controlCoords);

  let view = options.view;
  if (!view) {
    const all: number[] = Array.from(projectedControls);
    for (const c of projectedCurves) for (let i = 0; i < c.length; i++) all.push(c[i]!);
    const legendSpace = own ? 0 : curves.length > 1 ? curves.length * LEGEND_ROW : 0;
    view = fitView(all, width, height - legendSpace, options.padding ?? 40);
    view = { ...view, offsetY: view.offsetY + legendSpace };
  }
  const fixedView = view;
  const toViewFlat = (points: ArrayLike<number>): number[] => mapToView(fixedView, points);

  const shapes: Shape[] = [];
  const controlView = toViewFlat(projectedControls);
  if (display.showControlPolygon) {
    shapes.push({
      type: "polyline",
      role: "control-polygon",
      points: controlView,
      closed: path.closed,
      stroke: GUIDE_COLOR,
      strokeWidth: 1,
      dash: "4 4",
    });
  }
  const curveViews = projectedCurves.map((coords) => toViewFlat(coords));
  curves.forEach((entry, index) => {
    const isOwn = own !== null && entry.curve === own;
    shapes.push({
      type: "polyline",
      role: isOwn ? "current-curve" : curves.length > 1 ? "compare-curve" : "curve",
      points: curveViews[index]!,
      closed: false,
      stroke: entry.color,
      strokeWidth: isOwn ? 3 : own ? 1.5 : 2,
      ...(entry.label ? { tag: isOwn ? entry.label.replace(" (current)", "") : entry.label } : {}),
    });
  });
  const main = own ?? curves[curves.length > 1 ? Math.floor(curves.length / 2) : 0]!.curve;
  pushGuideShapes(shapes, main, scene, fixedView, options.highlightSegment, steps);
  if (display.showSamples) {
    (own ? [{ curve: own, color: SAMPLE_COLOR }] : curves).forEach((entry) => {
      const samples = toViewFlat(project(sampleCurve(entry.curve, path.grain).coords));
      for (let i = 0; i < samples.length; i += 2) {
        shapes.push({
          type: "circle",
          role: "sample",
          cx: samples[i]!,
          cy: samples[i + 1]!,
          r: 2.2,
          fill: curves.length > 1 && !own ? entry.color : SAMPLE_COLOR,
          index: i / 2,
        });
      }
    });
  }
  if (display.showControlPoints) {
    for (let i = 0; i < controlView.length; i += 2) {
      const index = i / 2;
      shapes.push(
        controlPointShape(index, controlView[i]!, controlView[i + 1]!, options.selectedPoint === index),
      );
      if (display.showLabels) shapes.push(controlLabelShape(index, controlView[i]!, controlView[i + 1]!));
    }
  }
  if (own) {
    shapes.push(...compactLegend(curves, own, [...curveViews.flat(), ...controlView], width, height));
  } else if (curves.length > 1) {
    curves.forEach((entry, index) => {
      const y = 18 + index * LEGEND_ROW;
      shapes.push({
        type: "polyline",
        role: "legend",
        points: [14, y, 44, y],
        closed: false,
        stroke: entry.color,
        strokeWidth: 3,
        tag: entry.label,
      });
      shapes.push({
        type: "text",
        role: "legend",
        x: 52,
        y: y + 4,
        text: entry.label,
        size: 13,
        fill: "#222222",
      });
    });
  }
  return { width, height, background: display.background, shapes, view };
}

/**
 * The highlighted segment (`highlightSegment` of `main`, if it has one: `steps` chords) and, with
 * display.showTangents, the tangent handles at every control point, appended to `shapes` in view
 * coordinates. Shared by pathSceneDrawing and PathDrawingBuilder, so both draw them alike.
 */
export function pushGuideShapes(
  shapes: Shape[],
  main: PiecewiseCubic,
  scene: PathScene,
  view: ViewTransform,
  highlightSegment: number | undefined,
  steps: number,
): void {
  const dim = scene.path.dimension;
  const project = (coords: ArrayLike<number>) => projectPoints(coords, dim, scene.display.view);
  if (highlightSegment !== undefined && highlightSegment >= 0 && highlightSegment < main.segmentCount) {
    const segmentPoints: number[] = [];
    const p = new Float64Array(3);
    for (let j = 0; j <= steps; j++) {
      main.pointAt(highlightSegment, j / steps, p);
      segmentPoints.push(...Array.from(p.subarray(0, dim)));
    }
    shapes.push({
      type: "polyline",
      role: "highlight",
      points: mapToView(view, project(segmentPoints)),
      closed: false,
      stroke: HIGHLIGHT_COLOR,
      strokeWidth: 5,
    });
  }
  if (scene.display.showTangents) {
    const handles = project(tangentHandles(main));
    for (let i = 0; i + 3 < handles.length; i += 4) {
      shapes.push({
        type: "polyline",
        role: "tangent",
        points: mapToView(view, handles.subarray(i, i + 4)),
        closed: false,
        stroke: TANGENT_COLOR,
        strokeWidth: 1.5,
      });
    }
  }
}

/** Control point `index` at view position (x, y), drawn larger and orange when selected. */
export function controlPointShape(index: number, x: number, y: number, selected: boolean): CircleShape {
  return {
    type: "circle",
    role: "control-point",
    cx: x,
    cy: y,
    r: selected ? 7.5 : 5.5,
    fill: selected ? SELECTED_POINT_FILL : CONTROL_POINT_COLOR,
    stroke: selected ? SELECTED_POINT_RING : CONTROL_POINT_COLOR,
    strokeWidth: selected ? 2.5 : 2,
    index,
  };
}

/** The label "P<index>" of the control point at view position (x, y). */
export function controlLabelShape(index: number, x: number, y: number): TextShape {
  return { type: "text", role: "label", x: x + 8, y: y - 8, text: `P${index}`, size: 12, fill: "#444444" };
}

/**
 * The legend of currentOnTop: the current curve first (bold swatch), then the references, in a
 * white box at the corner that covers the fewest of the drawn points (`drawn`, view coordinates).
 */
function compactLegend(
  curves: { curve: PiecewiseCubic; label: string; color: string }[],
  own: PiecewiseCubic,
  drawn: number[],
  width: number,
  height: number,
): Shape[] {
  // The current curve first (it is last in drawing order), then the references in their order.
  const entries = [curves.at(-1)!, ...curves.slice(0, -1)];
  const longest = Math.max(...entries.map((entry) => entry.label.length));
  // A width estimate for the font (0.6 em per character), not a measurement.
  const box = legendPlacement(
    drawn,
    SWATCH + 18 + Math.ceil(longest * COMPACT_FONT * 0.6),
    entries.length * COMPACT_ROW + 8,
    width,
    height,
  );
  const shapes: Shape[] = [
    {
      type: "polyline",
      role: "legend",
      points: [
        box.x,
        box.y,
        box.x + box.width,
        box.y,
        box.x + box.width,
        box.y + box.height,
        box.x,
        box.y + box.height,
      ],
      closed: true,
      fill: "#ffffff",
      stroke: GUIDE_COLOR,
      strokeWidth: 1,
    },
  ];
  entries.forEach((entry, index) => {
    const isOwn = entry.curve === own;
    const role = isOwn ? "legend-current" : "legend";
    const y = box.y + 4 + COMPACT_ROW * (index + 0.5);
    shapes.push(
      {
        type: "polyline",
        role,
        points: [box.x + 6, y, box.x + 6 + SWATCH, y],
        closed: false,
        stroke: entry.color,
        strokeWidth: isOwn ? 3 : 2,
        tag: entry.label,
      },
      {
        type: "text",
        role,
        x: box.x + SWATCH + 12,
        y: y + 4,
        text: entry.label,
        size: COMPACT_FONT,
        fill: "#222222",
      },
    );
  });
  return shapes;
}
