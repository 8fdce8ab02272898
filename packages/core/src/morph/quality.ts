import { edgeCount, edgePolar, perimeter, signedArea } from "./polygon.js";
import { countSelfIntersections } from "./selfIntersections.js";

/** How faithful one in-between is. */
export interface MorphQuality {
  /** How far the chain of interpolated edges misses its start, as a fraction of the perimeter (closed outlines). */
  closureGap: number;
  /** Largest |L_i(frame) - ((1 - x) L_Ai + x L_Bi)|, as a fraction of the mean interpolated edge length. */
  edgeLengthDeviation: number;
  /** Signed area of the in-between and the interpolated area (1 - x) area_A + x area_B. */
  area: number;
  interpolatedArea: number;
  /** Proper crossings between non-adjacent edges. */
  selfIntersections: number;
}

/** The quality figures of an in-between at local time x between keyframes A and B. */
export function morphQuality(
  frame: Float64Array,
  keyA: Float64Array,
  keyB: Float64Array,
  x: number,
  closed: boolean,
  chainGap: number,
): MorphQuality {
  const n = frame.length / 2;
  const m = edgeCount(n, closed);
  const lf = new Float64Array(m);
  const la = new Float64Array(m);
  const lb = new Float64Array(m);
  const angles = new Float64Array(m);
  edgePolar(frame, closed, lf, angles);
  edgePolar(keyA, closed, la, angles);
  edgePolar(keyB, closed, lb, angles);
  let worst = 0;
  let mean = 0;
  for (let i = 0; i < m; i++) {
    const target = (1 - x) * la[i]! + x * lb[i]!;
    mean += target;
    worst = Math.max(worst, Math.abs(lf[i]! - target));
  }
  mean /= m;
  const length = perimeter(frame, closed);
  return {
    closureGap: closed && length > 0 ? chainGap / length : 0,
    edgeLengthDeviation: mean > 0 ? worst / mean : 0,
    area: signedArea(frame, closed),
    interpolatedArea: (1 - x) * signedArea(keyA, closed) + x * signedArea(keyB, closed),
    selfIntersections: countSelfIntersections(frame, closed),
  };
}
