import { buildSceneMotion, type SceneMotion } from "../build/motionBuild.js";
import { uniformParameterPositions } from "../build/sampleMotion.js";
import type { MotionSample } from "../motion/motion.js";
import type { MotionScene, PathScene } from "../scene/schema.js";
import type { Shape } from "./drawing.js";
import { type PathDrawing, type PathDrawingOptions, pathSceneDrawing } from "./pathDrawing.js";
import { projectPoints, toView } from "./viewTransform.js";

/**
 * Fill of the markers at equal time steps along the motion (role `arc-length-marker`): blue,
 * Okabe-Ito #0072b2.
 */
export const ARC_LENGTH_MARKER_COLOR = "#0072b2";
/**
 * Stroke of the rings at equal steps of the curve parameter u (role `uniform-marker`): vermilion,
 * Okabe-Ito #d55e00.
 */
export const UNIFORM_MARKER_COLOR = "#d55e00";
/** Fill of the moving object's body (role `object`). */
export const OBJECT_COLOR = "#cc3311";

/**
 * Options of motionSceneDrawing: the path drawing's options, the time the object is drawn at and a
 * motion to reuse.
 */
export interface MotionDrawingOptions extends PathDrawingOptions {
  /** The time at which the object is drawn; default the end (the whole motion has happened). */
  time?: number;
  /** Reuse a built motion (the studio keeps one while playing). */
  built?: SceneMotion;
}

/**
 * A car seen from above, nose along +x, length 1, width 0.5, centred on the origin: body,
 * then windscreen (a second closed outline).
 */
const CAR_BODY = [-0.5, -0.22, 0.38, -0.25, 0.5, -0.14, 0.5, 0.14, 0.38, 0.25, -0.5, 0.22];
const CAR_WINDSCREEN = [0.08, -0.18, 0.24, -0.16, 0.24, 0.16, 0.08, 0.18];
const ARROW = [-0.5, -0.25, 0.5, 0, -0.5, 0.25, -0.3, 0];

/**
 * The picture of a motion scene: the path (as the Path lab draws it), markers at the object's
 * position at `markerCount` equal time steps (equal arc-length steps at constant speed) and,
 * for comparison, at equal steps of the curve parameter u, and the object at `time`.
 */
export function motionSceneDrawing(scene: MotionScene, options: MotionDrawingOptions = {}): PathDrawing {
  const pathScene: PathScene = {
    version: scene.version,
    kind: "path",
    title: scene.title,
    path: scene.path,
    display: scene.display,
  };
  const drawing = pathSceneDrawing(pathScene, options);
  const { view } = drawing;
  const { display } = scene;
  const dim = scene.path.dimension;
  const built = options.built ?? buildSceneMotion(scene);
  const { motion, curve } = built;
  const xy = [0, 0];
  const toViewPoint = (point: ArrayLike<number>): [number, number] => {
    const projected = projectPoints(point, dim, display.view);
    toView(view, projected[0]!, projected[1]!, xy);
    return [xy[0]!, xy[1]!];
  };
  const shapes: Shape[] = [];
  const markers = display.markerCount;
  if (display.showUniformMarkers) {
    uniformParameterPositions(curve, markers).forEach((p, index) => {
      const [cx, cy] = toViewPoint(p);
      shapes.push({
        type: "circle",
        role: "uniform-marker",
        cx,
        cy,
        r: 5,
        fill: "none",
        stroke: UNIFORM_MARKER_COLOR,
        strokeWidth: 1.5,
        index,
      });
    });
  }
  if (display.showArcLengthMarkers) {
    for (let i = 0; i < markers; i++) {
      const sample = motion.sampleAt((i / (markers - 1)) * motion.duration);
      const [cx, cy] = toViewPoint(sample.position);
      shapes.push({
        type: "circle",
        role: "arc-length-marker",
        cx,
        cy,
        r: 3,
        fill: ARC_LENGTH_MARKER_COLOR,
        index: i,
      });
    }
  }
  // The object at `time`, scaled to the scene (6% of the control points' extent by default).
  const time = options.time ?? motion.duration;
  const defaultSize = 0.06 * extent(scene.path.points);
  // The first object's outlines come first (its body is the drawing's first object shape).
  shapes.push(...objectShapes(scene.motion.object, motion.sampleAt(time), defaultSize, dim, toViewPoint));
  for (const follower of scene.motion.followers ?? [])
    shapes.push(
      ...objectShapes(follower, motion.sampleAt(time - follower.offset), defaultSize, dim, toViewPoint),
    );
  const legend: Shape[] = [];
  let row = 0;
  const addLegend = (marker: Shape, text: string) => {
    const y = drawing.height - 14 - row * 20;
    legend.push({ ...marker, ...(marker.type === "circle" ? { cx: 24, cy: y - 4 } : {}) } as Shape);
    legend.push({ type: "text", role: "legend", x: 38, y, text, size: 13, fill: "#222222" });
    row++;
  };
  if (display.showUniformMarkers) {
    addLegend(
      {
        type: "circle",
        role: "legend",
        cx: 0,
        cy: 0,
        r: 5,
        fill: "none",
        stroke: UNIFORM_MARKER_COLOR,
        strokeWidth: 1.5,
      },
      "equal steps of u (naive)",
    );
  }
  if (display.showArcLengthMarkers) {
    addLegend(
      { type: "circle", role: "legend", cx: 0, cy: 0, r: 3, fill: ARC_LENGTH_MARKER_COLOR },
      "the object at equal time steps (arc length)",
    );
  }
  drawing.shapes.push(...shapes, ...legend);
  return drawing;
}

type MovingObject = MotionScene["motion"]["object"];

/**
 * A custom outline in the object's frame, centred on its bounding box and scaled so that its
 * x extent (its length along the path) is 1, as the car's and the arrow's are.
 */
export function normalisedOutline(outline: readonly (readonly number[])[]): number[] {
  let xMin = Number.POSITIVE_INFINITY;
  let xMax = Number.NEGATIVE_INFINITY;
  let yMin = Number.POSITIVE_INFINITY;
  let yMax = Number.NEGATIVE_INFINITY;
  for (const [x, y] of outline) {
    xMin = Math.min(xMin, x!);
    xMax = Math.max(xMax, x!);
    yMin = Math.min(yMin, y!);
    yMax = Math.max(yMax, y!);
  }
  const length = xMax - xMin || yMax - yMin || 1;
  const cx = (xMin + xMax) / 2;
  const cy = (yMin + yMax) / 2;
  return outline.flatMap(([x, y]) => [(x! - cx) / length, (y! - cy) / length]);
}

/**
 * The outlines of a moving object in its own frame, unit length, nose along +x: the user's own
 * outline, or the car's body and windscreen, or the arrow. motionSceneDrawing draws them in this
 * order for the first object, then for each follower, so the drawing's `object` shapes come
 * in runs of objectOutlines(o).length, one run per object.
 */
export function objectOutlines(object: MovingObject): number[][] {
  return object.outline
    ? [normalisedOutline(object.outline)]
    : object.model === "car"
      ? [CAR_BODY, CAR_WINDSCREEN]
      : [ARROW];
}

/**
 * The object's outlines at a sample: each outline point (u, v) of the unit-length model goes
 * to position + size (u T + v N), T the direction of travel and N its left normal (2D) or the
 * frame's binormal (3D).
 */
function objectShapes(
  object: MovingObject,
  sample: MotionSample,
  defaultSize: number,
  dim: number,
  toViewPoint: (point: ArrayLike<number>) => [number, number],
): Shape[] {
  const size = object.size > 0 ? object.size : defaultSize;
  const outlines = objectOutlines(object);
  const forward = sample.tangent;
  const side = dim === 2 ? [-forward[1]!, forward[0]!] : sample.binormal!;
  return outlines.map((outline, k): Shape => {
    const points: number[] = [];
    for (let i = 0; i < outline.length; i += 2) {
      const local = [outline[i]! * size, outline[i + 1]! * size];
      const world = sample.position.map(
        (c, axis) => c + local[0]! * forward[axis]! + local[1]! * side[axis]!,
      );
      points.push(...toViewPoint(world));
    }
    return {
      type: "polyline",
      role: "object",
      points,
      closed: true,
      stroke: "#222222",
      strokeWidth: 1.2,
      fill: k === 0 ? OBJECT_COLOR : "#cfe3f2",
    };
  });
}

function extent(points: number[][]): number {
  const dim = points[0]!.length;
  let sum = 0;
  for (let axis = 0; axis < dim; axis++) {
    let lo = Number.POSITIVE_INFINITY;
    let hi = Number.NEGATIVE_INFINITY;
    for (const p of points) {
      lo = Math.min(lo, p[axis]!);
      hi = Math.max(hi, p[axis]!);
    }
    sum += (hi - lo) ** 2;
  }
  return Math.sqrt(sum) || 1;
}
