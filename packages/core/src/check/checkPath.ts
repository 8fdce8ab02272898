import { buildPathCurve } from "../build/pathCurve.js";
import { sampleCurve, tessellateCurve } from "../curves/sampling.js";
import type { PathScene } from "../scene/schema.js";
import {
  type CheckOptions,
  type CheckReport,
  DEFAULT_CHECK_TOLERANCE,
  type Diagnosis,
  type Mismatch,
} from "./checkReport.js";
import { comparePoints, samePoints } from "./pointComparison.js";
import { nestedPoints } from "./pointRows.js";
import { tensionDiagnosis } from "./tensionDiagnosis.js";

/** A curve the student may have computed instead of the reference, and what it means. */
interface PathCandidate {
  samples: Float64Array;
  causes: Diagnosis[];
}

const LAST_POINT_MISSING: Diagnosis = {
  code: "last-point-missing",
  message:
    "the last point (the last control point, u = 1 of the last segment) is missing: emitting u = j/grain for j < grain on every segment never reaches it; print P(n−1) after the loop",
};

function readPastArray(grain: number): Diagnosis {
  return {
    code: "read-past-array",
    message: `${grain} points where the last control point alone should be: the loop runs one segment more than there are (for (i = 1; i < n − 1; i++) over the n = np + 2 padded points is np segments, not np − 1), and that segment reads knots[np + 2], past the points (uninitialised memory); loop i < n − 2 and print the last control point after it`,
  };
}

const PHANTOM_REFLECTED: Diagnosis = {
  code: "phantom-reflected",
  message:
    "the phantom end points are reflected (P(−1) = 2P(0) − P(1), P(n) = 2P(n−1) − P(n−2)); the course duplicates them (jd[0] = P(0), jd[np+1] = P(n−1)), so the end tangents are half as long",
};

/**
 * Checks a student's grain points of a path scene (flat coordinates, the scene's dimension per
 * point) against `sampleCurve(buildPathCurve(scene.path), grain)`.
 *
 * Diagnosis: every candidate curve (the reference; with phantom points reflected; a Cardinal
 * spline with the τ fitted to the student's points, which is exact because M(τ) is affine in τ,
 * so P(u; τ) = P(u; 0) + τ (P(u; 1) − P(u; 0))) is compared under every layout of the course's
 * sample code (all points; the last one missing; one extra segment after the last control point),
 * and the first pair that reproduces the student's numbers within the tolerance names the causes.
 */
export function checkPath(scene: PathScene, got: Float64Array, options: CheckOptions = {}): CheckReport {
  const tolerance = options.tolerance ?? DEFAULT_CHECK_TOLERANCE;
  const { path } = scene;
  const dim = path.dimension;
  const grain = path.grain;
  const curve = buildPathCurve(path);
  const reference = sampleCurve(curve, grain).coords;
  const count = reference.length / dim;
  const open = !path.closed;
  // Points every layout holds: the grain points of every segment before the final control point.
  const inner = curve.segmentCount * grain;

  const candidates: PathCandidate[] = [{ samples: reference, causes: [] }];
  const endpointModes: ("duplicate" | "reflect")[] =
    open && path.endpoints === "duplicate" ? ["duplicate", "reflect"] : [path.endpoints];
  for (const endpoints of endpointModes) {
    const variant = { ...path, endpoints };
    const causes = endpoints === path.endpoints ? [] : [PHANTOM_REFLECTED];
    if (endpoints !== path.endpoints) {
      candidates.push({ samples: sampleCurve(buildPathCurve(variant), grain).coords, causes });
    }
    if (path.curve.type !== "cardinal") continue;
    const at0 = sampleCurve(buildPathCurve(variant, { type: "cardinal", tension: 0 }), grain).coords;
    const at1 = sampleCurve(buildPathCurve(variant, { type: "cardinal", tension: 1 }), grain).coords;
    const usable = Math.min(inner, got.length / dim) * dim;
    let num = 0;
    let den = 0;
    for (let c = 0; c < usable; c++) {
      const slope = at1[c]! - at0[c]!;
      num += (got[c]! - at0[c]!) * slope;
      den += slope * slope;
    }
    if (!(den > 0)) continue;
    const tau = num / den;
    if (!Number.isFinite(tau) || Math.abs(tau - path.curve.tension) < 1e-9) continue;
    const samples = new Float64Array(at0.length);
    for (let c = 0; c < samples.length; c++) samples[c] = at0[c]! + tau * (at1[c]! - at0[c]!);
    candidates.push({ samples, causes: [...causes, tensionDiagnosis(tau, path.curve.tension)] });
  }

  let diagnoses: Diagnosis[] = [];
  let explained = false;
  for (const candidate of candidates) {
    const { samples } = candidate;
    if (samePoints(samples, got, dim, tolerance)) {
      diagnoses = candidate.causes;
      explained = true;
      break;
    }
    if (!open) continue;
    if (samePoints(samples.subarray(0, (count - 1) * dim), got, dim, tolerance)) {
      diagnoses = [...candidate.causes, LAST_POINT_MISSING];
      explained = true;
      break;
    }
    if (
      got.length === (count - 1 + grain) * dim &&
      samePoints(samples.subarray(0, (count - 1) * dim), got.subarray(0, (count - 1) * dim), dim, tolerance)
    ) {
      diagnoses = [...candidate.causes, readPastArray(grain)];
      explained = true;
      break;
    }
  }

  const { maxError, firstMismatch } = comparePoints(reference, got, dim, tolerance);
  const pass = firstMismatch < 0;
  const mismatch: Mismatch | null = pass
    ? null
    : {
        index: firstMismatch,
        label: pathPointLabel(firstMismatch, grain, count, open),
        expected:
          firstMismatch < count
            ? Array.from(reference.subarray(firstMismatch * dim, (firstMismatch + 1) * dim))
            : null,
        got:
          firstMismatch < got.length / dim
            ? Array.from(got.subarray(firstMismatch * dim, (firstMismatch + 1) * dim))
            : null,
        error:
          firstMismatch < count && firstMismatch < got.length / dim
            ? Math.hypot(
                ...Array.from(
                  { length: dim },
                  (_, a) => reference[firstMismatch * dim + a]! - got[firstMismatch * dim + a]!,
                ),
              )
            : Number.POSITIVE_INFINITY,
      };
  return {
    kind: "path",
    pass,
    tolerance,
    expectedCount: count,
    gotCount: got.length / dim,
    maxError,
    firstMismatch: mismatch,
    diagnoses: pass || !explained ? [] : diagnoses,
    notes: [],
    overlay: {
      dim,
      expected: Array.from(reference),
      got: Array.from(got),
      reference: [nestedPoints(tessellateCurve(curve, 32).coords, dim).flat()],
      closed: false,
    },
  };
}

/** "point 12 (segment 1, u = 2/10)" or "point 70 (the last control point)". */
export function pathPointLabel(index: number, grain: number, count: number, open: boolean): string {
  if (open && index === count - 1) return `point ${index} (the last control point)`;
  if (index >= count) return `point ${index} (past the last of the ${count} points)`;
  const segment = Math.floor(index / grain);
  const j = index - segment * grain;
  return `point ${index} (segment ${segment}, u = ${j}/${grain})`;
}
