import {
  buildPathCurve,
  type PathScene,
  type PiecewiseCubic,
  pathSceneCurves,
  sampleCurve,
  tangentHandles,
  tessellateCurve,
} from "@animlab/core";
import {
  BufferGeometry,
  Color,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Points,
  PointsMaterial,
  type Vector2,
} from "three";
import { Line2 } from "three/addons/lines/Line2.js";
import { LineGeometry } from "three/addons/lines/LineGeometry.js";
import { LineMaterial } from "three/addons/lines/LineMaterial.js";
import { THEME_3D } from "./theme.js";

const STEPS_PER_SEGMENT = 48;

/** What the 3D view draws besides the control points, rebuilt on every scene change. */
export interface PathObjects {
  group: Group;
  /** The main curve (hover picking), and its core curve. */
  mainLine: Line2;
  mainCurve: PiecewiseCubic;
  legend: { label: string; color: string }[];
  materials: LineMaterial[];
}

function fatLine(points: ArrayLike<number>, color: string, width: number, resolution: Vector2): Line2 {
  const geometry = new LineGeometry();
  geometry.setPositions(Float32Array.from(points));
  const material = new LineMaterial({ color: new Color(color), linewidth: width, resolution });
  return new Line2(geometry, material);
}

/**
 * three.js objects for a 3D path scene: each curve core draws (the scene's own, or one per
 * compared tension) as a wide line from core's tessellateCurve, the grain points from core's
 * sampleCurve, the control polygon, the tangent handles and the hovered segment.
 */
export function buildPathObjects(
  scene: PathScene,
  resolution: Vector2,
  highlightSegment: number | null,
  /** A length that fits the scene (its bounding radius), for dash sizes. */
  size: number,
): PathObjects {
  const { path, display } = scene;
  const group = new Group();
  const materials: LineMaterial[] = [];
  const curves = pathSceneCurves(scene);
  const mainIndex = curves.length > 1 ? Math.floor(curves.length / 2) : 0;
  let mainLine: Line2 | undefined;
  curves.forEach((entry, index) => {
    const line = fatLine(tessellateCurve(entry.curve, STEPS_PER_SEGMENT).coords, entry.color, 3, resolution);
    line.name = curves.length > 1 ? "compare-curve" : "curve";
    materials.push(line.material);
    group.add(line);
    if (index === mainIndex) mainLine = line;
  });
  const mainCurve = curves.length > 1 ? buildPathCurve(path) : curves[0]!.curve;

  if (highlightSegment !== null && highlightSegment < mainCurve.segmentCount) {
    const points: number[] = [];
    const p = new Float64Array(3);
    for (let j = 0; j <= STEPS_PER_SEGMENT; j++) {
      mainCurve.pointAt(highlightSegment, j / STEPS_PER_SEGMENT, p);
      points.push(p[0]!, p[1]!, p[2]!);
    }
    const highlight = fatLine(points, THEME_3D.highlight, 7, resolution);
    highlight.name = "highlight";
    highlight.renderOrder = 1;
    materials.push(highlight.material);
    group.add(highlight);
  }

  if (display.showSamples) {
    curves.forEach((entry) => {
      const geometry = new BufferGeometry();
      geometry.setAttribute(
        "position",
        new Float32BufferAttribute(Float32Array.from(sampleCurve(entry.curve, path.grain).coords), 3),
      );
      const color = curves.length > 1 ? entry.color : THEME_3D.sample;
      const points = new Points(geometry, new PointsMaterial({ color, size: 5, sizeAttenuation: false }));
      points.name = "samples";
      group.add(points);
    });
  }

  if (display.showControlPolygon) {
    const coords = path.points.flat();
    if (path.closed) coords.push(...path.points[0]!);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new Float32BufferAttribute(coords, 3));
    const polygon = new Line(
      geometry,
      new LineDashedMaterial({ color: THEME_3D.guide, dashSize: size * 0.04, gapSize: size * 0.03 }),
    );
    polygon.computeLineDistances();
    polygon.name = "control-polygon";
    group.add(polygon);
  }

  if (display.showTangents) {
    // Core's tangent handles P ± P'/3 at every control point, as in the 2D drawing.
    const coords = tangentHandles(mainCurve);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new Float32BufferAttribute(coords, 3));
    const tangents = new LineSegments(geometry, new LineBasicMaterial({ color: THEME_3D.tangent }));
    tangents.name = "tangents";
    group.add(tangents);
  }

  return {
    group,
    mainLine: mainLine!,
    mainCurve,
    legend: curves.length > 1 ? curves.map(({ label, color }) => ({ label, color })) : [],
    materials,
  };
}
