import { type CurveSpec, cardinalTensionFromTau, tauFromCardinalTension } from "@animlab/core";

export type CurveType = CurveSpec["type"];

/** The curve types, in the order the Parameters panel offers them (their names: path:parameters.curveTypes). */
export const CURVE_TYPES: readonly { type: CurveType }[] = [
  { type: "cardinal" },
  { type: "catmull-rom" },
  { type: "kochanek-bartels" },
];

/**
 * The curve of another type that keeps the shape where an exact equivalent exists:
 * Cardinal tau <-> Kochanek-Bartels T = 1 - 2 tau (C = B = 0); uniform Catmull-Rom (alpha = 0)
 * is Cardinal tau = 0.5. Otherwise the new type's defaults.
 */
export function convertCurve(curve: CurveSpec, type: CurveType): CurveSpec {
  if (curve.type === type) return curve;
  switch (type) {
    case "cardinal": {
      const tau = cardinalEquivalentTau(curve) ?? 0.5;
      return { type: "cardinal", tension: tau };
    }
    case "catmull-rom":
      return { type: "catmull-rom", alpha: cardinalEquivalentTau(curve) === 0.5 ? 0 : 0.5 };
    case "kochanek-bartels": {
      const tau = cardinalEquivalentTau(curve);
      const tension = tau === undefined ? 0 : cardinalTensionFromTau(tau);
      return { type: "kochanek-bartels", tension, continuity: 0, bias: 0 };
    }
  }
}

/**
 * The Cardinal tau that draws exactly this curve, if there is one: the curve's own tau; 0.5 for
 * uniform Catmull-Rom; (1 - T) / 2 for Kochanek-Bartels with C = B = 0 and one T for all keys.
 */
export function cardinalEquivalentTau(curve: CurveSpec): number | undefined {
  switch (curve.type) {
    case "cardinal":
      return curve.tension;
    case "catmull-rom":
      return curve.alpha === 0 ? 0.5 : undefined;
    case "kochanek-bartels": {
      if (curve.keys) {
        const first = curve.keys[0];
        const uniform =
          first !== undefined &&
          curve.keys.every((k) => k.tension === first.tension && k.continuity === 0 && k.bias === 0);
        return uniform ? tauFromCardinalTension(first.tension) : undefined;
      }
      return curve.continuity === 0 && curve.bias === 0 ? tauFromCardinalTension(curve.tension) : undefined;
    }
  }
}
