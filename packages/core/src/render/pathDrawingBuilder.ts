import { buildPathCurve } from "../build/pathCurve.js";
import { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { sampleCurve, tessellateCurve } from "../curves/sampling.js";
import type { PathScene } from "../scene/schema.js";
import type { CircleShape, PolylineShape, Shape, TextShape } from "./drawing.js";
import { GUIDE_COLOR, SAMPLE_COLOR } from "./palette.js";
import {
  controlLabelShape,
  controlPointShape,
  type PathDrawing,
  type PathDrawingOptions,
  pathSceneDrawing,
  pushGuideShapes,
} from "./pathDrawing.js";
import { toViewFlat as mapToView, projectPoints, type ViewTransform } from "./viewTransform.js";

/** What the last drawing was built from, and its pieces that a later drawing may keep. */
interface BuiltPath {
  readonly scene: PathScene;
  readonly view: ViewTransform;
  readonly steps: number;
  readonly curve: PiecewiseCubic;
  /** The curve's polyline (view coordinates, `steps` chords per segment). */
  readonly curveView: number[];
  /** The grain points' circles (display.showSamples), `grain` per segment (+1 if open). */
  readonly samples: CircleShape[];
  /** Control point circles and labels by point index, with the selection they were drawn with. */
  readonly controls: CircleShape[];
  readonly labels: TextShape[];
  readonly selectedPoint: number | undefined;
}

/**
 * Builds pathSceneDrawing's picture again and again while points move, redoing only what moved.
 * The drawing of `draw(scene, options)` equals `pathSceneDrawing(scene, options)` value for value
 * (test/pathDrawingBuilder.test.ts), whatever was drawn before.
 *
 * When the scene differs from the last one drawn only in control point coordinates (the same
 * display, curve kind, grain, closedness and point count), and the view transform is given and
 * unchanged, the curve is built again (O(n), power-form coefficients) and compared segment by
 * segment with the last one: only the segments whose coefficients or end point changed are
 * tessellated and sampled again (for a Cardinal, Catmull-Rom or Kochanek-Bartels spline a
 * moved point changes the up to 4 segments that read it; phantom end points can add one).
 * Every other shape object is the last drawing's own (control points and labels that did not
 * move, grain points of unchanged segments), so a renderer comparing the two drawings skips them
 * by identity. A 1,000-point path (48,000 curve vertices, 9,991 grain points) is thus redrawn
 * in O(n) cheap work plus 4 segments instead of all 999 (docs/performance.md, "Studio: editing
 * cost"). Anything else (compared tensions, a fitted view, another scene shape) is drawn by
 * pathSceneDrawing itself.
 *
 * The drawings returned are never changed afterwards (a renderer may keep the last one).
 */
export class PathDrawingBuilder {
  private built: BuiltPath | null = null;

  /**
   * The picture of `scene`; `given`, if given, must be `buildPathCurve(scene.path)` (a caller
   * that already built it for the same path, e.g. for hover queries, saves building it twice).
   */
  draw(scene: PathScene, options: PathDrawingOptions = {}, given?: PiecewiseCubic): PathDrawing {
    const { view } = options;
    const compared = (scene.display.compareTensions?.length ?? 0) > 0;
    if (!view || compared) {
      this.built = null;
      return pathSceneDrawing(scene, options);
    }
    const steps = options.stepsPerSegment ?? 48;
    const last = this.built;
    const curve = given ?? buildPathCurve(scene.path);
    const reuse = last !== null && sameExceptPoints(last, scene, view, steps) ? last : null;
    const dirty = reuse ? changedSegments(reuse.curve, curve) : null;
    const curveView =
      dirty && reuse
        ? patchedCurve(reuse, curve, dirty, scene, view, steps)
        : fullCurve(curve, scene, view, steps);
    const samples = scene.display.showSamples
      ? dirty && reuse && reuse.samples.length > 0
        ? patchedSamples(reuse.samples, curve, dirty, scene, view)
        : fullSamples(curve, scene, view)
      : [];

    const dim = scene.path.dimension;
    const controlView = mapToView(view, projectPoints(flatPoints(scene), dim, scene.display.view));
    const shapes: Shape[] = [];
    const { display, path } = scene;
    if (display.showControlPolygon) {
      shapes.push({
        type: "polyline",
        role: "control-polygon",
        points: controlView,
        closed: path.closed,
        stroke: GUIDE_COLOR,
        strokeWidth: 1,
        dash: "4 4",
      } satisfies PolylineShape);
    }
    shapes.push({
      type: "polyline",
      role: "curve",
      points: curveView,
      closed: false,
      stroke: display.curveColor,
      strokeWidth: 2,
    });
    pushGuideShapes(shapes, curve, scene, view, options.highlightSegment, steps);
    for (const sample of samples) shapes.push(sample);
    const controls: CircleShape[] = [];
    const labels: TextShape[] = [];
    if (display.showControlPoints) {
      for (let i = 0; i < controlView.length; i += 2) {
        const index = i / 2;
        const x = controlView[i]!;
        const y = controlView[i + 1]!;
        const selected = options.selectedPoint === index;
        const before = reuse?.controls[index];
        const wasSelected = reuse?.selectedPoint === index;
        const control =
          before && before.cx === x && before.cy === y && wasSelected === selected
            ? before
            : controlPointShape(index, x, y, selected);
        controls.push(control);
        shapes.push(control);
        if (display.showLabels) {
          const beforeLabel = reuse?.labels[index];
          const label =
            beforeLabel && before?.cx === x && before.cy === y ? beforeLabel : controlLabelShape(index, x, y);
          labels.push(label);
          shapes.push(label);
        }
      }
    }
    this.built = {
      scene,
      view,
      steps,
      curve,
      curveView,
      samples,
      controls,
      labels,
      selectedPoint: options.selectedPoint,
    };
    return { width: display.width, height: display.height, background: display.background, shapes, view };
  }
}

/** Flat control point coordinates. */
function flatPoints(scene: PathScene): Float64Array {
  const { points, dimension } = scene.path;
  const out = new Float64Array(points.length * dimension);
  for (let i = 0; i < points.length; i++)
    for (let a = 0; a < dimension; a++) out[i * dimension + a] = points[i]![a]!;
  return out;
}

/** Whether `scene` is the last drawn one with only control point coordinates changed, in the same view. */
function sameExceptPoints(last: BuiltPath, scene: PathScene, view: ViewTransform, steps: number): boolean {
  const a = last.scene;
  if (a === scene) return last.steps === steps && sameView(last.view, view);
  return (
    last.steps === steps &&
    sameView(last.view, view) &&
    a.display === scene.display &&
    a.path.curve === scene.path.curve &&
    a.path.closed === scene.path.closed &&
    a.path.endpoints === scene.path.endpoints &&
    a.path.grain === scene.path.grain &&
    a.path.dimension === scene.path.dimension &&
    a.path.points.length === scene.path.points.length
  );
}

function sameView(a: ViewTransform, b: ViewTransform): boolean {
  return a === b || (a.scale === b.scale && a.offsetX === b.offsetX && a.offsetY === b.offsetY);
}

/** Per segment: whether its coefficients or its end point differ between the two curves (same shape). */
function changedSegments(before: PiecewiseCubic, after: PiecewiseCubic): Uint8Array {
  const { dim, segmentCount } = after;
  const dirty = new Uint8Array(segmentCount);
  const k0 = before.coefficients;
  const k1 = after.coefficients;
  const e0 = before.segmentEnds;
  const e1 = after.segmentEnds;
  const perSegment = dim * 4;
  for (let s = 0; s < segmentCount; s++) {
    let changed = false;
    for (let j = s * perSegment; j < (s + 1) * perSegment && !changed; j++) changed = k0[j] !== k1[j];
    for (let j = s * dim; j < (s + 1) * dim && !changed; j++) changed = e0[j] !== e1[j];
    dirty[s] = changed ? 1 : 0;
  }
  return dirty;
}

/** Segment `s` of `curve` alone, an open one-segment curve sharing its coefficients. */
function segmentCurve(curve: PiecewiseCubic, s: number): PiecewiseCubic {
  const { dim } = curve;
  return new PiecewiseCubic(
    dim,
    1,
    false,
    curve.coefficients.subarray(s * dim * 4, (s + 1) * dim * 4),
    curve.segmentEnds.subarray(s * dim, (s + 1) * dim),
  );
}

/** pathSceneDrawing's curve polyline: `steps` chords per segment, in view coordinates. */
function fullCurve(curve: PiecewiseCubic, scene: PathScene, view: ViewTransform, steps: number): number[] {
  const dim = scene.path.dimension;
  return mapToView(view, projectPoints(tessellateCurve(curve, steps).coords, dim, scene.display.view));
}

/**
 * The last curve polyline with the vertices of the dirty segments evaluated again. sampleCurve
 * of a segment alone evaluates u = j / steps by the same Horner expression as sampleCurve of the
 * whole curve, and its last point is the segment's exact end, so the vertices are the same
 * numbers as a full tessellation's. A closed polyline's last vertex repeats its first.
 */
function patchedCurve(
  last: BuiltPath,
  curve: PiecewiseCubic,
  dirty: Uint8Array,
  scene: PathScene,
  view: ViewTransform,
  steps: number,
): number[] {
  const out = last.curveView.slice();
  const dim = scene.path.dimension;
  const n = curve.segmentCount;
  for (let s = 0; s < n; s++) {
    if (!dirty[s]) continue;
    const local = mapToView(
      view,
      projectPoints(sampleCurve(segmentCurve(curve, s), steps).coords, dim, scene.display.view),
    );
    // steps vertices from u = 0; the segment's end too if it is the open polyline's last vertex.
    const count = !curve.closed && s === n - 1 ? steps + 1 : steps;
    for (let i = 0; i < 2 * count; i++) out[2 * s * steps + i] = local[i]!;
  }
  if (curve.closed && dirty[0]) {
    out[2 * n * steps] = out[0]!;
    out[2 * n * steps + 1] = out[1]!;
  }
  return out;
}

/** A grain point's circle, as pathSceneDrawing draws it for the scene's own curve. */
function sampleShape(cx: number, cy: number, index: number): CircleShape {
  return { type: "circle", role: "sample", cx, cy, r: 2.2, fill: SAMPLE_COLOR, index };
}

function fullSamples(curve: PiecewiseCubic, scene: PathScene, view: ViewTransform): CircleShape[] {
  const coords = mapToView(
    view,
    projectPoints(sampleCurve(curve, scene.path.grain).coords, scene.path.dimension, scene.display.view),
  );
  const out = new Array<CircleShape>(coords.length / 2);
  for (let i = 0; i < coords.length; i += 2) out[i / 2] = sampleShape(coords[i]!, coords[i + 1]!, i / 2);
  return out;
}

/** The last grain points, those of the dirty segments sampled again (as patchedCurve does). */
function patchedSamples(
  last: CircleShape[],
  curve: PiecewiseCubic,
  dirty: Uint8Array,
  scene: PathScene,
  view: ViewTransform,
): CircleShape[] {
  const out = last.slice();
  const { grain, dimension } = scene.path;
  const n = curve.segmentCount;
  for (let s = 0; s < n; s++) {
    if (!dirty[s]) continue;
    const local = mapToView(
      view,
      projectPoints(sampleCurve(segmentCurve(curve, s), grain).coords, dimension, scene.display.view),
    );
    const count = !curve.closed && s === n - 1 ? grain + 1 : grain;
    for (let j = 0; j < count; j++) {
      const index = s * grain + j;
      out[index] = sampleShape(local[2 * j]!, local[2 * j + 1]!, index);
    }
  }
  return out;
}
