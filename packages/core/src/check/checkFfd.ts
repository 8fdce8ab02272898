import { basisWeights } from "../ffd/basis.js";
import { controlIndex, type Lattice, localCoordinates, localFrame } from "../ffd/lattice.js";
import { LatticeAnimation } from "../ffd/latticeAnimation.js";
import type { FfdScene } from "../scene/schema.js";
import {
  type CheckOptions,
  type CheckReport,
  DEFAULT_CHECK_TOLERANCE,
  type Diagnosis,
  type Mismatch,
} from "./checkReport.js";
import { comparePoints, pointDistance, samePoints } from "./pointComparison.js";

/** Options of {@link checkFfd}: the time of the frame compared, besides the tolerance. */
export interface FfdCheckOptions extends CheckOptions {
  /** Time in seconds of the deformed lattice (default: the end of the animation). */
  time?: number;
}

/**
 * Checks a student's deformed vertices (flat xyz, the mesh's order) of an FFD scene at one time
 * against core's FreeFormDeformation (LatticeAnimation at that time).
 *
 * Diagnosis: the course's local coordinates are Cramer's rule,
 *   s = (T × U) · (X − X0) / ((T × U) · S), t = (S × U) · (X − X0) / ((S × U) · T),
 *   u = (S × T) · (X − X0) / ((S × T) · U);
 * a cross product written in the wrong order in the numerator or the denominator (U × T for T × U)
 * flips the sign of that coordinate. Each of the 7 sign patterns is evaluated as a student's
 * program would (the Bernstein sum at the coordinates, unclamped), and one that reproduces the
 * student's vertices names the coordinates; a missing last vertex is recognised too.
 */
export function checkFfd(
  scene: FfdScene,
  rest: ArrayLike<number>,
  got: Float64Array,
  options: FfdCheckOptions = {},
): CheckReport {
  const tolerance = options.tolerance ?? DEFAULT_CHECK_TOLERANCE;
  const time = options.time ?? scene.animation.duration;
  const animation = new LatticeAnimation(scene, rest);
  const { ffd, lattice } = animation;
  animation.setTime(time);
  const binding = ffd.bind(rest);
  const reference = new Float64Array(rest.length);
  ffd.deform(binding, reference);
  const count = reference.length / 3;

  const frame = localFrame(lattice);
  const local = new Float64Array(rest.length);
  const stu = new Float64Array(3);
  for (let v = 0; v < count; v++) {
    localCoordinates(frame, rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!, stu);
    local.set(stu, 3 * v);
  }
  const kind = scene.lattice.basis;
  const control = ffd.controlPoints;
  const names = ["s", "t", "u"];
  const candidates: { positions: Float64Array; causes: Diagnosis[] }[] = [
    { positions: reference, causes: [] },
  ];
  for (let signs = 1; signs < 8; signs++) {
    const flipped = names.filter((_, a) => (signs >> a) & 1);
    candidates.push({
      positions: bernsteinSum(lattice, kind, control, local, signs),
      causes: [
        {
          code: "cross-product-order",
          message: `${flipped.join(", ")} ${flipped.length === 1 ? "has" : "have"} the wrong sign: a cross product in the wrong order (e.g. U × T for T × U) in the numerator or the denominator of ${flipped.map((n) => formula(n)).join("; ")}`,
        },
      ],
    });
  }
  let diagnoses: Diagnosis[] = [];
  for (const candidate of candidates) {
    if (samePoints(candidate.positions, got, 3, tolerance)) {
      diagnoses = candidate.causes;
      break;
    }
    if (samePoints(candidate.positions.subarray(0, (count - 1) * 3), got, 3, tolerance)) {
      diagnoses = [
        ...candidate.causes,
        {
          code: "last-point-missing",
          message: `${count - 1} vertices where the mesh has ${count}: the last vertex is missing (a loop i < n − 1, or i from 1)`,
        },
      ];
      break;
    }
  }
  const { maxError, firstMismatch } = comparePoints(reference, got, 3, tolerance);
  const pass = firstMismatch < 0;
  const has = (a: Float64Array, i: number): boolean => i < a.length / 3;
  const mismatch: Mismatch | null = pass
    ? null
    : {
        index: firstMismatch,
        label: `vertex ${firstMismatch} (s, t, u = ${Array.from(local.subarray(3 * firstMismatch, 3 * firstMismatch + 3), (x) => Number(x.toPrecision(6))).join(", ")})`,
        expected: has(reference, firstMismatch)
          ? Array.from(reference.subarray(3 * firstMismatch, 3 * firstMismatch + 3))
          : null,
        got: has(got, firstMismatch)
          ? Array.from(got.subarray(3 * firstMismatch, 3 * firstMismatch + 3))
          : null,
        error:
          has(reference, firstMismatch) && has(got, firstMismatch)
            ? pointDistance(reference, firstMismatch, got, firstMismatch, 3)
            : Number.POSITIVE_INFINITY,
      };
  return {
    kind: "ffd",
    pass,
    tolerance,
    expectedCount: count,
    gotCount: got.length / 3,
    maxError,
    firstMismatch: mismatch,
    diagnoses: pass ? [] : diagnoses,
    notes: [`the lattice at time ${time} s`],
    overlay: { dim: 3, expected: Array.from(reference), got: Array.from(got) },
  };
}

function formula(name: string): string {
  if (name === "s") return "s = (T × U)·(X − X0) / ((T × U)·S)";
  if (name === "t") return "t = (S × U)·(X − X0) / ((S × U)·T)";
  return "u = (S × T)·(X − X0) / ((S × T)·U)";
}

/**
 * X_ffd = Σ_i Σ_j Σ_k B_i^l(s) B_j^m(t) B_k^n(u) P_ijk at the local coordinates with the sign of
 * coordinate a flipped where bit a of `signs` is set, unclamped (as a student's program sums it).
 */
function bernsteinSum(
  lattice: Lattice,
  kind: "bernstein" | "bspline",
  control: Float64Array,
  local: Float64Array,
  signs: number,
): Float64Array {
  const { l, m, n } = lattice;
  const ws = new Float64Array(l + 1);
  const wt = new Float64Array(m + 1);
  const wu = new Float64Array(n + 1);
  const out = new Float64Array(local.length);
  const sign = (a: number): number => ((signs >> a) & 1 ? -1 : 1);
  const s0 = sign(0);
  const s1 = sign(1);
  const s2 = sign(2);
  for (let v = 0; v < local.length / 3; v++) {
    basisWeights(kind, l, s0 * local[3 * v]!, ws);
    basisWeights(kind, m, s1 * local[3 * v + 1]!, wt);
    basisWeights(kind, n, s2 * local[3 * v + 2]!, wu);
    let x = 0;
    let y = 0;
    let z = 0;
    for (let i = 0; i <= l; i++) {
      for (let j = 0; j <= m; j++) {
        const wij = ws[i]! * wt[j]!;
        for (let k = 0; k <= n; k++) {
          const w = wij * wu[k]!;
          const c = 3 * controlIndex(lattice, i, j, k);
          x += w * control[c]!;
          y += w * control[c + 1]!;
          z += w * control[c + 2]!;
        }
      }
    }
    out[3 * v] = x;
    out[3 * v + 1] = y;
    out[3 * v + 2] = z;
  }
  return out;
}
