import { AnimlabInputError } from "../errors.js";
import type { Drawing, Shape } from "./drawing.js";
import { fitView, type OrthographicView, projectPoints, type ViewTransform } from "./viewTransform.js";

/**
 * A vector line drawing of a free-form deformation: the lattice (its control points and the
 * edges between neighbours along S, T and U) over the mesh's wire edges, seen by a fixed
 * orthographic camera. This is a figure for print (SVG, then PNG by resvg), not a renderer:
 * edges are not hidden and nothing is shaded.
 *
 * Projection (see viewTransform.ts): a camera at azimuth θ about the y (up) axis and elevation
 * φ above the x-z plane, looking at the origin, has the screen axes
 *   right = (cos θ, 0, −sin θ),   up = (−sin φ sin θ, cos φ, −sin φ cos θ),
 * so a point X projects to (X · right, X · up); the picture then maps that to pixels with
 *   px = offsetX + scale · (X · right),   py = offsetY − scale · (X · up).
 */

export interface FfdDrawingInput {
  /** Divisions l, m, n: (l + 1)(m + 1)(n + 1) control points, index (i (m + 1) + j)(n + 1) + k. */
  divisions: readonly [number, number, number];
  /** Control points, flat xyz. */
  controlPoints: ArrayLike<number>;
  /** Mesh vertices, flat xyz (deformed or at rest). */
  positions: ArrayLike<number>;
  /** Wire edges of the mesh as vertex-index trails (see {@link meshWireTrails}). */
  wire: readonly Uint32Array[];
  camera: OrthographicView;
  width: number;
  height: number;
  background?: string;
  meshColor?: string;
  latticeColor?: string;
  /** Keep this transform (a before/after pair or an animation in one view); default fitted. */
  view?: ViewTransform;
  padding?: number;
  /** A caption drawn at the top left. */
  caption?: string;
}

/**
 * The picture of an FFD scene (ffdDrawing), with the view transform it was drawn with, so the next
 * frame or an overlay can reuse it.
 */
export interface FfdDrawing extends Drawing {
  view: ViewTransform;
}

/**
 * The unique edges of a triangle mesh, chained into trails (walks that use each edge once) so
 * that the wire is a few long polylines instead of one element per edge. Greedy: from each
 * vertex with unused edges, walk along unused edges until stuck. Every edge appears in exactly
 * one trail, between consecutive entries.
 */
export function meshWireTrails(indices: ArrayLike<number>, vertexCount: number): Uint32Array[] {
  if (indices.length % 3 !== 0) {
    throw new AnimlabInputError("indices", indices.length, "a multiple of 3 (triangles)");
  }
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i]!;
    if (!Number.isInteger(v) || v < 0 || v >= vertexCount) {
      throw new AnimlabInputError(`indices[${i}]`, v, `a vertex index from 0 to below ${vertexCount}`);
    }
  }
  // Unique undirected edges (a < b), sorted, then adjacency in CSR form.
  const keys: number[] = [];
  for (let t = 0; t < indices.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const a = indices[t + e]!;
      const b = indices[t + ((e + 1) % 3)]!;
      if (a !== b) keys.push(Math.min(a, b) * vertexCount + Math.max(a, b));
    }
  }
  keys.sort((x, y) => x - y);
  const edgesA: number[] = [];
  const edgesB: number[] = [];
  for (let i = 0; i < keys.length; i++) {
    if (i > 0 && keys[i] === keys[i - 1]) continue;
    edgesA.push(Math.floor(keys[i]! / vertexCount));
    edgesB.push(keys[i]! % vertexCount);
  }
  const edgeCount = edgesA.length;
  const start = new Uint32Array(vertexCount + 1);
  for (let e = 0; e < edgeCount; e++) {
    start[edgesA[e]! + 1] = start[edgesA[e]! + 1]! + 1;
    start[edgesB[e]! + 1] = start[edgesB[e]! + 1]! + 1;
  }
  for (let v = 0; v < vertexCount; v++) start[v + 1] = start[v + 1]! + start[v]!;
  const fill = start.slice(0, vertexCount);
  const neighbourEdge = new Uint32Array(2 * edgeCount);
  for (let e = 0; e < edgeCount; e++) {
    for (const v of [edgesA[e]!, edgesB[e]!]) {
      neighbourEdge[fill[v]!] = e;
      fill[v] = fill[v]! + 1;
    }
  }
  const used = new Uint8Array(edgeCount);
  const cursor = start.slice(0, vertexCount);
  const nextEdge = (v: number): number => {
    while (cursor[v]! < start[v + 1]!) {
      const e = neighbourEdge[cursor[v]!]!;
      if (!used[e]) return e;
      cursor[v] = cursor[v]! + 1;
    }
    return -1;
  };
  const trails: Uint32Array[] = [];
  for (let v0 = 0; v0 < vertexCount; v0++) {
    while (nextEdge(v0) >= 0) {
      const trail = [v0];
      let v = v0;
      for (let e = nextEdge(v); e >= 0; e = nextEdge(v)) {
        used[e] = 1;
        v = edgesA[e] === v ? edgesB[e]! : edgesA[e]!;
        trail.push(v);
      }
      trails.push(Uint32Array.from(trail));
    }
  }
  return trails;
}

/**
 * The view that fits every given set of 3D points (flat xyz: the lattice and mesh of several
 * frames) into the picture, so that they are all drawn at one scale and position.
 */
export function ffdFitView(
  pointSets: readonly ArrayLike<number>[],
  camera: OrthographicView,
  width: number,
  height: number,
  padding = 30,
): ViewTransform {
  const all: number[] = [];
  for (const set of pointSets) {
    const projected = projectPoints(set, 3, camera);
    for (let i = 0; i < projected.length; i++) all.push(projected[i]!);
  }
  return fitView(all, width, height, padding);
}

/** The picture of an FFD state: mesh wire (thin), lattice edges and control points on top. */
export function ffdDrawing(input: FfdDrawingInput): FfdDrawing {
  const [l, m, n] = input.divisions;
  const count = (l + 1) * (m + 1) * (n + 1);
  if (input.controlPoints.length !== 3 * count) {
    throw new AnimlabInputError(
      "controlPoints",
      input.controlPoints.length,
      `${3 * count} numbers (${l + 1} × ${m + 1} × ${n + 1} points, xyz)`,
    );
  }
  const view =
    input.view ??
    ffdFitView(
      [input.controlPoints, input.positions],
      input.camera,
      input.width,
      input.height,
      input.padding,
    );
  const control = projectPoints(input.controlPoints, 3, input.camera);
  const mesh = projectPoints(input.positions, 3, input.camera);
  const px = (p: Float64Array, i: number) => view.offsetX + view.scale * p[2 * i]!;
  const py = (p: Float64Array, i: number) => view.offsetY - view.scale * p[2 * i + 1]!;
  const shapes: Shape[] = [];
  const meshColor = input.meshColor ?? "#4a78a8";
  for (const trail of input.wire) {
    const points = new Array<number>(2 * trail.length);
    for (let i = 0; i < trail.length; i++) {
      points[2 * i] = px(mesh, trail[i]!);
      points[2 * i + 1] = py(mesh, trail[i]!);
    }
    shapes.push({
      type: "polyline",
      role: "curve",
      points,
      closed: false,
      stroke: meshColor,
      strokeWidth: 0.6,
      tag: "mesh",
    });
  }
  const latticeColor = input.latticeColor ?? "#d62728";
  const index = (i: number, j: number, k: number) => (i * (m + 1) + j) * (n + 1) + k;
  // One polyline per lattice line: along S (fixed j, k), along T (fixed i, k), along U (fixed i, j).
  const lines: number[][] = [];
  for (let j = 0; j <= m; j++) for (let k = 0; k <= n; k++) lines.push(range(l + 1, (i) => index(i, j, k)));
  for (let i = 0; i <= l; i++) for (let k = 0; k <= n; k++) lines.push(range(m + 1, (j) => index(i, j, k)));
  for (let i = 0; i <= l; i++) for (let j = 0; j <= m; j++) lines.push(range(n + 1, (k) => index(i, j, k)));
  for (const line of lines) {
    shapes.push({
      type: "polyline",
      role: "control-polygon",
      points: line.flatMap((c) => [px(control, c), py(control, c)]),
      closed: false,
      stroke: latticeColor,
      strokeWidth: 1.2,
      tag: "lattice",
    });
  }
  for (let c = 0; c < count; c++) {
    shapes.push({
      type: "circle",
      role: "control-point",
      cx: px(control, c),
      cy: py(control, c),
      r: 3.5,
      fill: latticeColor,
      index: c,
    });
  }
  if (input.caption) {
    shapes.push({
      type: "text",
      role: "label",
      x: 12,
      y: 22,
      text: input.caption,
      size: 14,
      fill: "#222222",
    });
  }
  return {
    width: input.width,
    height: input.height,
    background: input.background ?? "#ffffff",
    shapes,
    view,
  };
}

function range(length: number, at: (i: number) => number): number[] {
  return Array.from({ length }, (_, i) => at(i));
}
