import { ArcLengthParameterization } from "../arclength/arcLengthParameterization.js";
import { AnimlabInputError } from "../errors.js";
import type { PathSpec } from "../scene/schema.js";
import { buildPathCurve } from "./pathCurve.js";

/** A point of a path asked for by a program: where it is on the curve and which way it goes. */
export interface PathQueryPoint {
  /** The global parameter t = i + u, t ∈ [0, segmentCount]. */
  t: number;
  /** The arc length from the start, s = A(i, u). */
  s: number;
  segment: number;
  u: number;
  position: number[];
  /** The unit tangent P′(u) / |P′(u)| (analytic). */
  tangent: number[];
}

/** What `samplePathQueries` answers. */
export interface PathQueries {
  /** L, the path's length (adaptive Gauss–Legendre, within `lengthError`). */
  totalLength: number;
  /** The estimated absolute error of L. */
  lengthError: number;
  /** The length of each segment. */
  segmentLengths: number[];
  /** The points at the asked global parameters t, in the order asked. */
  atParameter: PathQueryPoint[];
  /** The points at the asked arc lengths s (u = A⁻¹(s), Newton–bisection), in the order asked. */
  atLength: PathQueryPoint[];
}

/**
 * A path's lengths, and its points at chosen global parameters t ∈ [0, n] (n segments; t = i + u)
 * and at chosen arc lengths s ∈ [0, L], each with its segment, u, s, position and unit tangent:
 * what a program checking its own spline asks for (`animlab sample --at-t / --at-s`). Lengths are
 * exact to the parameterization's tolerance (1e-9 of L). A t or s outside its range is refused
 * with the field named (`t[k]`, `s[k]`), not clamped.
 */
export function samplePathQueries(
  path: PathSpec,
  parameters: readonly number[] = [],
  lengths: readonly number[] = [],
): PathQueries {
  const curve = buildPathCurve(path);
  const arc = new ArcLengthParameterization(curve);
  const n = curve.segmentCount;
  const L = arc.totalLength;
  const location = { segment: 0, u: 0 };
  const pointAt = (segment: number, u: number, t: number, s: number): PathQueryPoint => ({
    t,
    s,
    segment,
    u,
    position: Array.from(curve.pointAt(segment, u, new Array<number>(curve.dim))),
    tangent: Array.from(curve.unitTangentAt(segment, u, new Array<number>(curve.dim))),
  });
  const atParameter = parameters.map((t, k) => {
    if (!(Number.isFinite(t) && t >= 0 && t <= n))
      throw new AnimlabInputError(`t[${k}]`, t, `a number in [0, ${n}]`);
    curve.locate(t, location);
    return pointAt(location.segment, location.u, t, arc.arcLengthAt(location.segment, location.u));
  });
  const atLength = lengths.map((s, k) => {
    if (!(Number.isFinite(s) && s >= 0 && s <= L))
      throw new AnimlabInputError(`s[${k}]`, s, `a length in [0, ${L}]`);
    arc.parameterAtLength(s, location, "newton", "reject");
    return pointAt(location.segment, location.u, location.segment + location.u, s);
  });
  return {
    totalLength: L,
    lengthError: arc.lengthError,
    segmentLengths: Array.from(arc.segmentLengths),
    atParameter,
    atLength,
  };
}
