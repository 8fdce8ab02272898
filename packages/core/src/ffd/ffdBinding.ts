import { AnimlabInputError } from "../errors.js";
import { type BasisKind, basisWeights } from "./basis.js";
import { type Lattice, type LocalFrame, localCoordinates } from "./lattice.js";

/**
 * What happens to a point outside the lattice (local coordinates outside [0, 1]):
 * - `unchanged` (Sederberg-Parry, the default): it is not deformed;
 * - `clamp` (as Blender): it moves with the displacement of the nearest point of the lattice's
 *   boundary (its local coordinates clamped to [0, 1]);
 * - `falloff`: the clamped displacement fades smoothly to 0 over `falloff` (in local units)
 *   outside the lattice: weight = smoothstep(1 - d / falloff), d the largest overshoot.
 * Points on the faces (coordinates within 1e-9 of 0 or 1) are inside and deform (PyGeM#272
 * skips some of them because a least-squares solve returns s = 1 + 9e-16).
 */
export type OutsidePolicy = "unchanged" | "clamp" | "falloff";

/**
 * Per-vertex data computed once per mesh and reused every frame: the local coordinates, the
 * per-axis basis weights at the (clamped) coordinates, and the outside weight w (1 inside).
 * Memory: 3 + (l + 1) + (m + 1) + (n + 1) + 1 doubles per vertex.
 */
export interface FfdBinding {
  readonly count: number;
  readonly rest: Float64Array;
  readonly local: Float64Array;
  readonly weightsS: Float64Array;
  readonly weightsT: Float64Array;
  readonly weightsU: Float64Array;
  readonly influence: Float64Array;
}

/** Local coordinates within this of [0, 1] count as inside (on a face). */
const FACE_TOLERANCE = 1e-9;

/**
 * The binding of a point set (flat xyz) to a lattice: each point's local coordinates (s, t, u)
 * in the parallelepiped X0 + sS + tT + uU (lattice.ts, localCoordinates: the course's Cramer
 * formulas), its per-axis basis weights at the coordinates clamped to [0, 1], and its outside
 * weight w by the outside policy (1 inside). Computed once per mesh; FreeFormDeformation.bind.
 */
export function bindPoints(
  lattice: Lattice,
  frame: LocalFrame,
  basis: BasisKind,
  outside: OutsidePolicy,
  falloff: number,
  positions: ArrayLike<number>,
): FfdBinding {
  const count = Math.floor(positions.length / 3);
  if (positions.length !== count * 3)
    throw new AnimlabInputError("positions", positions, "flat [x, y, z, ...] coordinates");
  const { l, m, n } = lattice;
  const rest = new Float64Array(count * 3);
  const local = new Float64Array(count * 3);
  const weightsS = new Float64Array(count * (l + 1));
  const weightsT = new Float64Array(count * (m + 1));
  const weightsU = new Float64Array(count * (n + 1));
  const influence = new Float64Array(count);
  const stu = new Float64Array(3);
  for (let v = 0; v < count; v++) {
    const x = positions[3 * v]!;
    const y = positions[3 * v + 1]!;
    const z = positions[3 * v + 2]!;
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
      throw new AnimlabInputError(`positions[${3 * v}..${3 * v + 2}]`, [x, y, z], "finite coordinates");
    }
    rest[3 * v] = x;
    rest[3 * v + 1] = y;
    rest[3 * v + 2] = z;
    localCoordinates(frame, x, y, z, stu);
    let overshoot = 0;
    for (let a = 0; a < 3; a++) {
      const c = stu[a]!;
      local[3 * v + a] = c;
      const over = c < -FACE_TOLERANCE ? -c : c > 1 + FACE_TOLERANCE ? c - 1 : 0;
      if (over > overshoot) overshoot = over;
      stu[a] = c < 0 ? 0 : c > 1 ? 1 : c;
    }
    influence[v] =
      overshoot === 0
        ? 1
        : outside === "clamp"
          ? 1
          : outside === "falloff"
            ? smoothFalloff(overshoot / falloff)
            : 0;
    basisWeights(basis, l, stu[0]!, weightsS, v * (l + 1));
    basisWeights(basis, m, stu[1]!, weightsT, v * (m + 1));
    basisWeights(basis, n, stu[2]!, weightsU, v * (n + 1));
  }
  return { count, rest, local, weightsS, weightsT, weightsU, influence };
}

/** smoothstep(1 - x) = 1 - 3x^2 + 2x^3 for x in [0, 1], 0 beyond. */
function smoothFalloff(x: number): number {
  if (x >= 1) return 0;
  return 1 - x * x * (3 - 2 * x);
}
