import { AnimlabInputError } from "../errors.js";
import { type PointList, type PointsInput, toPointList } from "../geometry/pointList.js";
import { ENDPOINT_MODES, type EndpointMode } from "./endpoints.js";

/** Options shared by every interpolating spline. */
export interface SplineOptions {
  /** Join the last point back to the first with C1 continuity (needs at least 3 points). */
  closed?: boolean;
  /** Phantom end points of an open curve; default `duplicate` as in the course. */
  endpoints?: EndpointMode;
}

export interface ResolvedSplineInput {
  points: PointList;
  closed: boolean;
  endpoints: EndpointMode;
}

/** Validates the control points and the shared options of a spline. */
export function resolveSplineInput(pointsInput: PointsInput, options: SplineOptions): ResolvedSplineInput {
  const closed = options.closed ?? false;
  if (typeof closed !== "boolean") throw new AnimlabInputError("closed", closed, "true or false");
  const endpoints = options.endpoints ?? "duplicate";
  if (!ENDPOINT_MODES.includes(endpoints)) {
    throw new AnimlabInputError(
      "endpoints",
      endpoints,
      `one of ${ENDPOINT_MODES.map((m) => `"${m}"`).join(", ")}`,
    );
  }
  const points = toPointList(pointsInput, "points", closed ? 3 : 2);
  return { points, closed, endpoints };
}
