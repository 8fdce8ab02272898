import type { CurveSpec, PathDisplay, PathScene, PathSpec } from "@animlab/core";

/**
 * Scene edits. Each returns a new scene object (a candidate: the store validates it with core's
 * parseScene before it becomes the current scene) and never mutates its input. Per-key
 * Kochanek-Bartels values, when present, are kept one per control point.
 */

type Point = number[];

export function withPath(scene: PathScene, changes: Partial<PathSpec>): PathScene {
  return { ...scene, path: { ...scene.path, ...changes } };
}

export function withDisplay(scene: PathScene, changes: Partial<PathDisplay>): PathScene {
  return { ...scene, display: { ...scene.display, ...changes } };
}

export function withCurve(scene: PathScene, curve: CurveSpec): PathScene {
  return withPath(scene, { curve });
}

export function withTitle(scene: PathScene, title: string): PathScene {
  return { ...scene, title };
}

/** Compare tensions on (the given tau values) or off (the field removed). */
export function withCompareTensions(scene: PathScene, taus: number[] | null): PathScene {
  const { compareTensions: _removed, ...display } = scene.display;
  return { ...scene, display: taus ? { ...display, compareTensions: [...taus] } : display };
}

export function withPointMoved(scene: PathScene, index: number, point: Point): PathScene {
  const points = scene.path.points.map((p, i) => (i === index ? [...point] : p));
  return withPath(scene, { points });
}

/** Inserts a control point before position `index` (index = count appends). */
export function withPointInserted(scene: PathScene, index: number, point: Point): PathScene {
  const points = [...scene.path.points];
  points.splice(index, 0, [...point]);
  return withPath(scene, { points, curve: keysSpliced(scene.path.curve, index, 0, true) });
}

export function withPointDeleted(scene: PathScene, index: number): PathScene {
  const points = scene.path.points.filter((_, i) => i !== index);
  return withPath(scene, { points, curve: keysSpliced(scene.path.curve, index, 1, false) });
}

/** The fewest control points the path may have: 2 open, 3 closed (core's scene rule). */
export function minimumPointCount(path: PathSpec): number {
  return path.closed ? 3 : 2;
}

function keysSpliced(curve: CurveSpec, index: number, remove: number, insert: boolean): CurveSpec {
  if (curve.type !== "kochanek-bartels" || !curve.keys) return curve;
  const keys = [...curve.keys];
  const { tension, continuity, bias } = curve;
  if (insert) keys.splice(index, remove, { tension, continuity, bias });
  else keys.splice(index, remove);
  return { ...curve, keys };
}
