import { cardinalSpline } from "../curves/cardinal.js";
import { catmullRomSpline } from "../curves/catmullRom.js";
import { kochanekBartelsSpline } from "../curves/kochanekBartels.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import type { CurveSpec, PathSpec } from "../scene/schema.js";

/** Builds the curve a path scene describes. */
export function buildPathCurve(path: PathSpec, curveOverride?: CurveSpec): PiecewiseCubic {
  const curve = curveOverride ?? path.curve;
  const common = { closed: path.closed, endpoints: path.endpoints };
  switch (curve.type) {
    case "cardinal":
      return cardinalSpline(path.points, { ...common, tension: curve.tension });
    case "catmull-rom":
      return catmullRomSpline(path.points, { ...common, alpha: curve.alpha });
    case "kochanek-bartels": {
      const keys = curve.keys ?? { tension: curve.tension, continuity: curve.continuity, bias: curve.bias };
      return kochanekBartelsSpline(path.points, { ...common, keys });
    }
  }
}
