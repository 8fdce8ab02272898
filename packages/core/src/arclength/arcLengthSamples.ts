import { AnimlabInputError } from "../errors.js";
import type { ArcLengthParameterization } from "./arcLengthParameterization.js";

/**
 * The graph of A against the global curve parameter U = i + u ∈ [0, segmentCount]: `perSegment`
 * evenly spaced points per segment, as flat pairs [U0, A0, U1, A1, …] from the
 * parameterization's own A (arcLengthAt). At the knots U = i the value is exactly the cumulative
 * length of segments 0 … i−1; the last pair is (segmentCount, L). For the Motion lab's A(u) plot.
 */
export function arcLengthSamples(arc: ArcLengthParameterization, perSegment: number): Float64Array {
  if (!Number.isInteger(perSegment) || perSegment < 1 || perSegment > 10_000) {
    throw new AnimlabInputError("perSegment", perSegment, "an integer in [1, 10000]");
  }
  const n = arc.curve.segmentCount;
  const out = new Float64Array((n * perSegment + 1) * 2);
  let w = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < perSegment; j++) {
      out[w++] = i + j / perSegment;
      out[w++] = arc.arcLengthAt(i, j / perSegment);
    }
  }
  out[w++] = n;
  out[w] = arc.totalLength;
  return out;
}
