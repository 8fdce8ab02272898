import { cardinalSpline } from "../curves/cardinal.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { sampleCurve, tessellateCurve } from "../curves/sampling.js";
import { tangentHandles } from "../curves/tangentHandles.js";
import { buildPathCurve } from "../scene/pathCurve.js";
import type { PathScene } from "../scene/schema.js";
import type { Drawing, Shape } from "./drawing.js";
import {
  CONTROL_POINT_COLOR,
  GUIDE_COLOR,
  HIGHLIGHT_COLOR,
  SAMPLE_COLOR,
  SELECTED_POINT_FILL,
  seriesColor,
  TANGENT_COLOR,
} from "./palette.js";
import { fitView, toViewFlat as mapToView, projectPoints, type ViewTransform } from "./viewTransform.js";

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
}

export interface PathDrawing extends Drawing {
  view: ViewTransform;
}

const LEGEND_ROW = 20;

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
  const curves = pathSceneCurves(scene);
  const steps = options.stepsPerSegment ?? 48;
  const projectedCurves = curves.map((entry) => project(tessellateCurve(entry.curve, steps).coords));
  const controlCoords = new Float64Array(path.points.flat());
  const projectedControls = project(controlCoords);

  let view = options.view;
  if (!view) {
    const all: number[] = Array.from(projectedControls);
    for (const c of projectedCurves) for (let i = 0; i < c.length; i++) all.push(c[i]!);
    const legendSpace = curves.length > 1 ? curves.length * LEGEND_ROW : 0;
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
  curves.forEach((entry, index) => {
    shapes.push({
      type: "polyline",
      role: curves.length > 1 ? "compare-curve" : "curve",
      points: toViewFlat(projectedCurves[index]!),
      closed: false,
      stroke: entry.color,
      strokeWidth: 2,
      ...(entry.label ? { tag: entry.label } : {}),
    });
  });
  const main = curves[curves.length > 1 ? Math.floor(curves.length / 2) : 0]!.curve;
  if (
    options.highlightSegment !== undefined &&
    options.highlightSegment >= 0 &&
    options.highlightSegment < main.segmentCount
  ) {
    const segmentPoints: number[] = [];
    const p = new Float64Array(3);
    for (let j = 0; j <= steps; j++) {
      main.pointAt(options.highlightSegment, j / steps, p);
      segmentPoints.push(...Array.from(p.subarray(0, dim)));
    }
    shapes.push({
      type: "polyline",
      role: "highlight",
      points: toViewFlat(project(segmentPoints)),
      closed: false,
      stroke: HIGHLIGHT_COLOR,
      strokeWidth: 5,
    });
  }
  if (display.showTangents) {
    const handles = project(tangentHandles(main));
    for (let i = 0; i + 3 < handles.length; i += 4) {
      shapes.push({
        type: "polyline",
        role: "tangent",
        points: toViewFlat(handles.subarray(i, i + 4)),
        closed: false,
        stroke: TANGENT_COLOR,
        strokeWidth: 1.5,
      });
    }
  }
  if (display.showSamples) {
    curves.forEach((entry) => {
      const samples = toViewFlat(project(sampleCurve(entry.curve, path.grain).coords));
      for (let i = 0; i < samples.length; i += 2) {
        shapes.push({
          type: "circle",
          role: "sample",
          cx: samples[i]!,
          cy: samples[i + 1]!,
          r: 2.2,
          fill: curves.length > 1 ? entry.color : SAMPLE_COLOR,
          index: i / 2,
        });
      }
    });
  }
  if (display.showControlPoints) {
    for (let i = 0; i < controlView.length; i += 2) {
      const index = i / 2;
      const selected = options.selectedPoint === index;
      shapes.push({
        type: "circle",
        role: "control-point",
        cx: controlView[i]!,
        cy: controlView[i + 1]!,
        r: selected ? 7 : 5.5,
        fill: selected ? SELECTED_POINT_FILL : CONTROL_POINT_COLOR,
        stroke: CONTROL_POINT_COLOR,
        strokeWidth: 2,
        index,
      });
      if (display.showLabels) {
        shapes.push({
          type: "text",
          role: "label",
          x: controlView[i]! + 8,
          y: controlView[i + 1]! - 8,
          text: `P${index}`,
          size: 12,
          fill: "#444444",
        });
      }
    }
  }
  if (curves.length > 1) {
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
