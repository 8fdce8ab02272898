import { AnimlabInputError, requireNumberInRange } from "../errors.js";
import type { PointsInput } from "../geometry/pointList.js";
import { resolveSplineInput, type SplineOptions } from "./curveOptions.js";
import { hermiteToPowerForm } from "./hermite.js";
import { localSpline } from "./localSpline.js";
import type { PiecewiseCubic } from "./piecewiseCubic.js";

/** Tension, continuity and bias of one key, each in [-1, 1]; 0, 0, 0 is Catmull-Rom. */
export interface KochanekBartelsKey {
  tension?: number;
  continuity?: number;
  bias?: number;
}

/**
 * Options of kochanekBartelsSpline: the shared spline options (closed, endpoints) and the tension,
 * continuity and bias of the keys.
 */
export interface KochanekBartelsOptions extends SplineOptions {
  /** One value for every key, or one per control point. */
  keys?: KochanekBartelsKey | readonly KochanekBartelsKey[];
}

/**
 * Kochanek-Bartels spline (Kochanek and Bartels, "Interpolating splines with local tension,
 * continuity, and bias control", SIGGRAPH 1984). At key i, with T, C, B its tension,
 * continuity and bias, the outgoing tangent (start of segment i) and incoming tangent (end of
 * segment i-1) are
 *
 *   out_i = (1-T)(1+B)(1+C)/2 (P(i) - P(i-1)) + (1-T)(1-B)(1-C)/2 (P(i+1) - P(i))
 *   in_i  = (1-T)(1+B)(1-C)/2 (P(i) - P(i-1)) + (1-T)(1-B)(1+C)/2 (P(i+1) - P(i))
 *
 * With C = B = 0 both equal (1-T)/2 (P(i+1) - P(i-1)): a Cardinal spline with tau = (1-T)/2.
 * Phantom end points are those of the `endpoints` option; keys of phantom points are not used.
 */
export function kochanekBartelsSpline(
  points: PointsInput,
  options: KochanekBartelsOptions = {},
): PiecewiseCubic {
  const resolved = resolveSplineInput(points, options);
  const { count } = resolved.points;
  const keyParameters = resolveKeys(options.keys, count);
  return localSpline(resolved, (quad, dim, segment, coefficients) => {
    const start = segment;
    const end = (segment + 1) % count;
    const ts = keyParameters[start * 3]!;
    const cs = keyParameters[start * 3 + 1]!;
    const bs = keyParameters[start * 3 + 2]!;
    const te = keyParameters[end * 3]!;
    const ce = keyParameters[end * 3 + 1]!;
    const be = keyParameters[end * 3 + 2]!;
    // Weights of the incoming chord (P(i) - P(i-1)) and outgoing chord (P(i+1) - P(i)).
    const outgoingBack = ((1 - ts) * (1 + bs) * (1 + cs)) / 2;
    const outgoingAhead = ((1 - ts) * (1 - bs) * (1 - cs)) / 2;
    const incomingBack = ((1 - te) * (1 + be) * (1 - ce)) / 2;
    const incomingAhead = ((1 - te) * (1 - be) * (1 + ce)) / 2;
    for (let axis = 0; axis < dim; axis++) {
      const p0 = quad[axis]!;
      const p1 = quad[dim + axis]!;
      const p2 = quad[2 * dim + axis]!;
      const p3 = quad[3 * dim + axis]!;
      const m1 = outgoingBack * (p1 - p0) + outgoingAhead * (p2 - p1);
      const m2 = incomingBack * (p2 - p1) + incomingAhead * (p3 - p2);
      hermiteToPowerForm(p1, p2, m1, m2, coefficients, (segment * dim + axis) * 4);
    }
  });
}

/** Flattens keys to (T, C, B) triples per control point, validating each. */
function resolveKeys(keys: KochanekBartelsOptions["keys"], count: number): Float64Array {
  const out = new Float64Array(count * 3);
  const list = keys === undefined ? [{}] : Array.isArray(keys) ? keys : [keys as KochanekBartelsKey];
  if (Array.isArray(keys) && keys.length !== count) {
    throw new AnimlabInputError("keys", keys, `one key per control point (${count}) or a single key`);
  }
  for (let i = 0; i < count; i++) {
    const key = (list.length === 1 ? list[0] : list[i]) as KochanekBartelsKey;
    const field = Array.isArray(keys) ? `keys[${i}]` : "keys";
    out[i * 3] = requireNumberInRange(`${field}.tension`, key.tension ?? 0, -1, 1);
    out[i * 3 + 1] = requireNumberInRange(`${field}.continuity`, key.continuity ?? 0, -1, 1);
    out[i * 3 + 2] = requireNumberInRange(`${field}.bias`, key.bias ?? 0, -1, 1);
  }
  return out;
}
