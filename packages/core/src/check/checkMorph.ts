import { buildSceneMorph, morphFrameTimes } from "../build/morphBuild.js";
import type { MorphScene } from "../scene/schema.js";
import {
  type CheckOptions,
  type CheckReport,
  DEFAULT_CHECK_TOLERANCE,
  type Diagnosis,
  type Mismatch,
} from "./checkReport.js";
import { comparePoints, pointDistance, samePoints } from "./pointComparison.js";
import { type AngleHandling, vectorInbetween } from "./vectorInbetween.js";

/** One in-between the check expects: its time, keyframe pair and local t in [0, 1]. */
interface FrameTime {
  time: number;
  pair: number;
  t: number;
}

/** A set of in-betweens the student may have computed, and what it means. */
interface MorphCandidate {
  frames: Float64Array[];
  causes: Diagnosis[];
}

const ANGLE_CAUSES: Record<AngleHandling, Diagnosis> = {
  atan2: {
    code: "angle-not-unwrapped",
    message:
      "θ is interpolated as atan2 gives it, in (−π, π]: an edge whose angle crosses the ±π cut (e.g. from 170° to −170°) turns 340° the long way instead of 20°; interpolate θ0 + t·Δθ with Δθ taken into [−π, π] (or unwrapped by the shape's rotation)",
  },
  "degrees-as-radians": {
    code: "degrees-radians",
    message:
      "the edge angles are in degrees (atan2 · 180/π) but cos and sin take radians: convert back (θ · π/180) before chaining the edges",
  },
  "radians-as-degrees": {
    code: "degrees-radians",
    message:
      "the edge angles from atan2 are already in radians but were converted again with θ · π/180 before cos and sin, as if they were degrees",
  },
};

/**
 * Checks a student's in-betweens of a morph scene: `got` holds one flat xy outline per frame, the
 * in-betweens in time order (a first frame equal to the start keyframe and a last equal to the end
 * keyframe are allowed and noted: the guide's vector loop runs j = 1 … M). The reference is the
 * scene's own frames (morphFrameTimes: t = j/M, j = 1 … M − 1 between each pair of keyframes).
 *
 * Diagnosis: for two-keyframe scenes with index correspondence, frames at t = j/(M + 1) and, for
 * the vector method, the course's polar interpolation with the angle mistakes of
 * {@link AngleHandling}, each also with the last point of every frame missing (the guide's loop
 * `for (i = 1; i < N; i++)`), are compared with the student's frames.
 */
export function checkMorph(scene: MorphScene, got: Float64Array[], options: CheckOptions = {}): CheckReport {
  const tolerance = options.tolerance ?? DEFAULT_CHECK_TOLERANCE;
  const morph = buildSceneMorph(scene);
  const all = morphFrameTimes(scene);
  const keyTimes = scene.keyframes.map((key) => key.time);
  const reference: FrameTime[] = [];
  for (const { time, keyframe } of all) {
    if (keyframe !== null) continue;
    const pair = keyTimes.findIndex((k, i) => i + 1 < keyTimes.length && time > k && time < keyTimes[i + 1]!);
    reference.push({ time, pair, t: (time - keyTimes[pair]!) / (keyTimes[pair + 1]! - keyTimes[pair]!) });
  }
  const perPair = reference.filter((f) => f.pair === 0).length;
  const steps = perPair + 1; // the course's M: in-betweens at j/M, j = 1 … M − 1
  const frameOf = (time: number): Float64Array => Float64Array.from(morph.frameAt(time).points);
  const expected = reference.map((f) => frameOf(f.time));
  const pointCount = expected[0] ? expected[0].length / 2 : morph.pointCount;

  // A leading start keyframe or a trailing end keyframe is the guide's own loop, not an error.
  const notes: string[] = [];
  let frames = got;
  const first = frameOf(keyTimes[0]!);
  const last = frameOf(keyTimes[keyTimes.length - 1]!);
  const isKey = (key: Float64Array, frame: Float64Array): boolean =>
    samePoints(key, frame, 2, tolerance) || samePoints(key.subarray(0, key.length - 2), frame, 2, tolerance);
  if (frames.length > expected.length && frames[0] && isKey(first, frames[0])) {
    frames = frames.slice(1);
    notes.push("the first frame is the start keyframe (t = 0); it is not compared");
  }
  const tail = frames[frames.length - 1];
  if (frames.length > expected.length && tail && isKey(last, tail)) {
    frames = frames.slice(0, -1);
    notes.push(
      "the last frame is the end keyframe (t = M/M = 1, as the guide's vector loop j ≤ M draws it); it is not compared",
    );
  }

  const candidates: MorphCandidate[] = [{ frames: expected, causes: [] }];
  const variantsApply = scene.keyframes.length === 2 && scene.morph.correspondence.mode === "index";
  if (variantsApply) {
    const start = Float64Array.from(scene.keyframes[0]!.shape.points.flat());
    const end = Float64Array.from(scene.keyframes[1]!.shape.points.flat());
    const timeSets: { ts: number[]; causes: Diagnosis[] }[] = [
      { ts: reference.map((f) => f.t), causes: [] },
      {
        ts: Array.from({ length: steps }, (_, j) => (j + 1) / (steps + 1)),
        causes: [
          {
            code: "frame-times",
            message: `the in-betweens are at t = j/(M + 1), j = 1 … M; the course's M = ${steps} pictures are at t = j/M (t = (float)j/M), j = 1 … M − 1 between the keyframes`,
          },
        ],
      },
    ];
    for (const { ts, causes } of timeSets) {
      if (causes.length > 0) {
        candidates.push({
          frames: ts.map((t) => frameOf(keyTimes[0]! + t * (keyTimes[1]! - keyTimes[0]!))),
          causes,
        });
      }
      if (scene.morph.method !== "vector") continue;
      for (const angles of ["atan2", "degrees-as-radians", "radians-as-degrees"] as const) {
        candidates.push({
          frames: ts.map((t) =>
            vectorInbetween(start, end, scene.closed, t, angles, new Float64Array(start.length)),
          ),
          causes: [...causes, ANGLE_CAUSES[angles]],
        });
      }
    }
  }

  const lastPointMissing: Diagnosis = {
    code: "last-point-missing",
    message: `every frame has ${pointCount - 1} points where the shapes have ${pointCount}: the last point is missing (the guide's loop for (i = 1; i < N; i++) visits N − 1 points; run i = 0 … N − 1)`,
  };
  let diagnoses: Diagnosis[] = [];
  for (const candidate of candidates) {
    if (sameFrames(candidate.frames, frames, tolerance, 0)) {
      diagnoses = candidate.causes;
      break;
    }
    if (sameFrames(candidate.frames, frames, tolerance, 1)) {
      diagnoses = [...candidate.causes, lastPointMissing];
      break;
    }
  }

  // The first mismatch, frame by frame in the reference's order.
  let mismatch: Mismatch | null = null;
  let maxError = 0;
  const count = Math.max(expected.length, frames.length);
  for (let f = 0; f < count && mismatch === null; f++) {
    const e = expected[f];
    const g = frames[f];
    if (!e || !g) {
      mismatch = {
        index: f,
        label: e
          ? `frame ${f + 1} (t = ${round(reference[f]!.t)}): missing`
          : `frame ${f + 1}: one frame more than the ${expected.length} in-betweens`,
        expected: e ? Array.from(e) : null,
        got: g ? Array.from(g) : null,
        error: Number.POSITIVE_INFINITY,
      };
      break;
    }
    const c = comparePoints(e, g, 2, tolerance);
    maxError = Math.max(maxError, c.maxError);
    if (c.firstMismatch >= 0) {
      const i = c.firstMismatch;
      const has = (a: Float64Array): boolean => i < a.length / 2;
      mismatch = {
        index: f,
        label: `frame ${f + 1} (t = ${round(reference[f]!.t)}) point ${i}`,
        expected: has(e) ? [e[2 * i]!, e[2 * i + 1]!] : null,
        got: has(g) ? [g[2 * i]!, g[2 * i + 1]!] : null,
        error: has(e) && has(g) ? pointDistance(e, i, g, i, 2) : Number.POSITIVE_INFINITY,
      };
    }
  }
  for (let f = 0; f < Math.min(expected.length, frames.length); f++) {
    maxError = Math.max(maxError, comparePoints(expected[f]!, frames[f]!, 2, tolerance).maxError);
  }
  const pass = mismatch === null;
  const keys = scene.keyframes.map((k) => k.shape.points.flat());
  return {
    kind: "morph",
    pass,
    tolerance,
    expectedCount: expected.length,
    gotCount: frames.length,
    maxError,
    firstMismatch: mismatch,
    diagnoses: pass ? [] : diagnoses,
    notes,
    overlay: {
      dim: 2,
      expected: expected.flatMap((e) => Array.from(e)),
      got: frames.flatMap((g) => Array.from(g)),
      reference: [...keys, ...expected.map((e) => Array.from(e))],
      theirs: frames.map((g) => Array.from(g)),
      closed: scene.closed,
    },
  };
}

/** Same frame count, and each student frame is the candidate's minus its last `dropped` points. */
function sameFrames(
  expected: Float64Array[],
  got: Float64Array[],
  tolerance: number,
  dropped: number,
): boolean {
  if (expected.length !== got.length || expected.length === 0) return false;
  return expected.every((e, f) => samePoints(e.subarray(0, e.length - 2 * dropped), got[f]!, 2, tolerance));
}

function round(x: number): string {
  return String(Number(x.toPrecision(6)));
}
