import { buildPathCurve, type PathSpec, type PiecewiseCubic } from "@animlab/core";

const curves = new WeakMap<PathSpec, PiecewiseCubic>();

/**
 * core's buildPathCurve of a scene's path, built once per path object (scenes are immutable: an
 * edit makes a new path), so the hover search, the Explain readout and the tooltip of one
 * pointer move share one curve.
 */
export function curveOfPath(path: PathSpec): PiecewiseCubic {
  let curve = curves.get(path);
  if (!curve) {
    curve = buildPathCurve(path);
    curves.set(path, curve);
  }
  return curve;
}
