import type { CurveSpec, PathDisplay, PathSpec } from "@animlab/core";
import type { EditableScene } from "./editableScene.js";

/**
 * Edits of a scene's path and its path display, for every scene that has a path (a path
 * scene, a motion scene's path). Each returns a new scene object of the same kind (a candidate:
 * the store validates it with core before it becomes the current scene) and never mutates its
 * input. Per-key Kochanek-Bartels values, when present, are kept one per control point.
 */

type Point = number[];

export function withPath<S extends EditableScene>(scene: S, changes: Partial<PathSpec>): S {
  return { ...scene, path: { ...scene.path, ...changes } };
}

export function withDisplay<S extends EditableScene>(scene: S, changes: Partial<PathDisplay>): S {
  return { ...scene, display: { ...scene.display, ...changes } };
}

export function withCurve<S extends EditableScene>(scene: S, curve: CurveSpec): S {
  return withPath(scene, { curve });
}

export function withTitle<S extends EditableScene>(scene: S, title: string): S {
  return { ...scene, title };
}

/** Compare tensions on (the given tau values) or off (the field removed). */
export function withCompareTensions<S extends EditableScene>(scene: S, taus: number[] | null): S {
  const { compareTensions: _removed, ...display } = scene.display;
  return { ...scene, display: taus ? { ...display, compareTensions: [...taus] } : display };
}

export function withPointMoved<S extends EditableScene>(scene: S, index: number, point: Point): S {
  const points = scene.path.points.map((p, i) => (i === index ? [...point] : p));
  return withPath(scene, { points });
}

/** Inserts a control point before position `index` (index = count appends). */
export function withPointInserted<S extends EditableScene>(scene: S, index: number, point: Point): S {
  const points = [...scene.path.points];
  points.splice(index, 0, [...point]);
  return withPath(scene, { points, curve: keysSpliced(scene.path.curve, index, 0, true) });
}

export function withPointDeleted<S extends EditableScene>(scene: S, index: number): S {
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
