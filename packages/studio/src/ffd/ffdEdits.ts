import {
  applyMat3,
  controlPointsBeforeDeformers,
  deformersAt,
  type FfdScene,
  fitLattice,
  frameLinearMap,
  LatticeAnimation,
  type LatticeFrame,
  type Mat3,
  transformPointsAbout,
} from "@animlab/core";
import { t } from "../i18n/index.js";
import { formatNumber } from "../ui/format.js";

// The FFD lab's edits that need core's FFD math (LatticeAnimation, the deformers' inverse). The
// lab loads this module with its 3D view, so the 2D labs' first load carries no FFD kernel; the
// edits that are plain scene changes are in ffdSceneEdits.ts (re-exported here).
export * from "./ffdSceneEdits.js";

/** Keyframe times closer than this are the same keyframe (seconds). */
const SAME_TIME = 1e-6;

type Move = FfdScene["animation"]["keyframes"][number]["moves"][number];

/** Control point [i, j, k] moved by `delta` (scene units). */
export interface LatticeChange {
  readonly point: readonly [number, number, number];
  readonly delta: readonly [number, number, number];
}

/**
 * Where a control-point drag is stored (the FFD lab's rule):
 * - a scene without keyframes gets one keyframe at t = 0 holding the offset (a single keyframe
 *   holds its state at all times: a static deformation); a scene with a single keyframe adds the
 *   offset to it, whatever the current time (it stays static);
 * - otherwise, at a keyframe's time (within 1e-6 s) the offset is added to that keyframe's move of
 *   the point; between keyframes a new keyframe is inserted at the current time holding the
 *   interpolated offsets of every control point there (so the rest of the animation is kept),
 *   plus the offset.
 * Offsets are applied before the scene's deformers (core's LatticeAnimation), so where a deformer
 * is not the identity the point moves with it.
 */
export function withControlPointMoved(
  scene: FfdScene,
  positions: ArrayLike<number>,
  time: number,
  point: readonly [number, number, number],
  delta: readonly [number, number, number],
): FfdScene {
  const keys = scene.animation.keyframes;
  const add = (moves: readonly Move[]): Move[] => {
    const found = moves.findIndex((m) => m.point.every((c, a) => c === point[a]));
    if (found < 0) return [...moves, { point: [...point], offset: [...delta] }];
    return moves.map((m, i) =>
      i === found
        ? { point: m.point, offset: m.offset.map((c, a) => round(c + delta[a]!)) as Move["offset"] }
        : m,
    );
  };
  let keyframes: FfdScene["animation"]["keyframes"];
  if (keys.length === 0) keyframes = [{ time: 0, moves: add([]) }];
  else if (keys.length === 1) keyframes = [{ ...keys[0]!, moves: add(keys[0]!.moves) }];
  else {
    const at = keys.findIndex((k) => Math.abs(k.time - time) < SAME_TIME);
    if (at >= 0) keyframes = keys.map((k, i) => (i === at ? { ...k, moves: add(k.moves) } : k));
    else {
      const state = interpolatedMoves(scene, positions, time);
      // The interval it splits keeps its ease on both halves.
      const ease = keys.filter((k) => k.time < time).at(-1)?.ease;
      const inserted = { time, moves: add(state), ...(ease ? { ease } : {}) };
      keyframes = [...keys.filter((k) => k.time < time), inserted, ...keys.filter((k) => k.time > time)];
    }
  }
  return { ...scene, animation: { ...scene.animation, keyframes } };
}

/**
 * A change of several control points in one edit (a direct-manipulation drag: core's
 * ΔP = B⁺ΔX), each stored by withControlPointMoved's rule; between keyframes the first move
 * inserts the keyframe and the others add to it.
 */
export function withLatticeChange(
  scene: FfdScene,
  positions: ArrayLike<number>,
  time: number,
  changes: readonly LatticeChange[],
): FfdScene {
  return changes.reduce(
    (next, { point, delta }) => withControlPointMoved(next, positions, time, point, delta),
    scene,
  );
}

/**
 * A change made on the lattice as shown at `time` (after the scene's deformers: a gizmo drag,
 * a direct-manipulation solve), stored so that the scene shows exactly that lattice there:
 * where deformers act at `time`, each moved point's offset before the deformers is solved by
 * core (controlPointsBeforeDeformers: D_t(rest + offset) = the dragged point), then stored by
 * withLatticeChange. Without deformers this is withLatticeChange itself.
 */
export function withShownLatticeChange(
  scene: FfdScene,
  positions: ArrayLike<number>,
  time: number,
  changes: readonly LatticeChange[],
): FfdScene {
  // Deformers at their identity amount (twist and bend 0, taper and squash 1: at t = 0 in the
  // examples) leave the shown lattice as it is: the change is stored as it was made.
  const deformers = deformersAt(scene.animation, time).filter((d) =>
    d.type === "twist" || d.type === "bend" ? d.amount !== 0 : d.amount !== 1,
  );
  if (deformers.length === 0 || changes.length === 0)
    return withLatticeChange(scene, positions, time, changes);
  const bare = new LatticeAnimation(
    { ...scene, animation: { ...scene.animation, deformers: [] } },
    positions,
  );
  const before = Float64Array.from(bare.setTime(time));
  const shown = Float64Array.from(new LatticeAnimation(scene, positions).setTime(time));
  const index = (point: readonly [number, number, number]) =>
    bare.ffd.index(point[0], point[1], point[2]) * 3;
  const target = Float64Array.from(shown);
  for (const { point, delta } of changes) {
    const c = index(point);
    for (let a = 0; a < 3; a++) target[c + a] = target[c + a]! + delta[a]!;
  }
  // Only the moved points are solved; the others keep their offsets.
  const moved = changes.map(({ point }) => index(point));
  const solved = controlPointsBeforeDeformers(
    bare.lattice,
    deformers,
    moved.flatMap((c) => [target[c]!, target[c + 1]!, target[c + 2]!]),
    moved.flatMap((c) => [before[c]!, before[c + 1]!, before[c + 2]!]),
  );
  const preChanges = changes.map(({ point }, r) => ({
    point,
    delta: [0, 1, 2].map((a) => solved[3 * r + a]! - before[moved[r]! + a]!) as [number, number, number],
  }));
  return withLatticeChange(scene, positions, time, preChanges);
}

/**
 * Add key: a lattice keyframe at `time` holding the keyframed lattice there (every control
 * point's interpolated offset, before the deformers: the key reproduces the lattice shown at
 * `time`); the interval it splits keeps its ease on both halves. Throws AnimlabInputError when a
 * keyframe is already at `time` (within 1e-6 s).
 */
export function withKeyAdded(scene: FfdScene, positions: ArrayLike<number>, time: number): FfdScene {
  const keys = scene.animation.keyframes;
  const at = keys.findIndex((k) => Math.abs(k.time - time) < SAME_TIME);
  if (at >= 0)
    throw new Error(t("ffd:edits.keyExists", { time: formatNumber(keys[at]!.time, 6), index: at }));
  const ease = keys.filter((k) => k.time < time).at(-1)?.ease;
  const inserted = {
    time: roundTime(time),
    moves: interpolatedMoves(scene, positions, time),
    ...(ease ? { ease } : {}),
  };
  const keyframes = [...keys.filter((k) => k.time < time), inserted, ...keys.filter((k) => k.time > time)];
  return { ...scene, animation: { ...scene.animation, keyframes } };
}

/** Key times as the panel writes them: to the microsecond (the same rule as the offsets' 1e-6). */
function roundTime(time: number): number {
  return Math.round(time * 1e6) / 1e6;
}

/** Every control point's keyframed offset at `time` (core's interpolation, without the deformers). */
function interpolatedMoves(scene: FfdScene, positions: ArrayLike<number>, time: number): Move[] {
  const bare = new LatticeAnimation(
    { ...scene, animation: { ...scene.animation, deformers: [] } },
    positions,
  );
  const points = bare.setTime(time);
  const rest = bare.ffd.restControlPoints;
  const { l, m, n } = bare.lattice;
  const moves: Move[] = [];
  for (let i = 0; i <= l; i++)
    for (let j = 0; j <= m; j++)
      for (let k = 0; k <= n; k++) {
        const c = bare.ffd.index(i, j, k) * 3;
        const offset = [0, 1, 2].map((a) => round(points[c + a]! - rest[c + a]!)) as Move["offset"];
        if (offset.some((v) => v !== 0)) moves.push({ point: [i, j, k], offset });
      }
  return moves;
}

function round(value: number): number {
  return Math.round(value * 1e6) / 1e6;
}

/**
 * Throws (AnimlabInputError) unless `scene` with its lattice fitted around `positions` is a
 * valid FFD animation: what Open mesh… checks before it keeps a file.
 */
export function checkMeshScene(scene: FfdScene, positions: ArrayLike<number>): void {
  new LatticeAnimation(scene, positions);
}

/**
 * The lattice's frame X0, S, T, U as the scene places it: its explicit `frame`, or the box
 * fitted around the mesh `positions` (core's fitLattice with the scene's margin).
 */
export function latticeFrameOf(scene: FfdScene, positions: ArrayLike<number>): LatticeFrame {
  const { frame, divisions, fit } = scene.lattice;
  if (frame) return frame;
  const { origin, s, t, u } = fitLattice(positions, divisions, fit?.margin ?? 0.05);
  return { origin, s, t, u };
}

/**
 * The lattice box placed at `frame` (move, rotate, scale, shear; a fitted lattice becomes an
 * explicit frame), the deformed lattice carried with it. The scene stores each control point as
 * rest + offset with rest = X0 + (i/l) S + (j/m) T + (k/n) U (Greville abscissae for
 * B-splines), so under the affine map A(X) = X0' + L (X − X0) that takes the old box onto the new
 * one, A(rest + offset) = rest' + L offset: every keyframe's offsets are mapped by the linear
 * part L = [S' T' U'] [S T U]⁻¹ (core's frameLinearMap) and each point keeps its lattice
 * coordinates. The deformers act along the lattice's own axes and move with it (exactly for
 * rigid motions and uniform scales; under a shear or an uneven scale they act on the new box).
 * The mesh stays where it is: its vertices get new (s, t, u) in the new box. `linear`: the map's
 * linear part when the caller knows it exactly (a gesture's L), else it is solved from the boxes.
 */
export function withLatticeFrame(
  scene: FfdScene,
  positions: ArrayLike<number>,
  frame: LatticeFrame,
  linear: Mat3 | null = null,
): FfdScene {
  const from = latticeFrameOf(scene, positions);
  const same = (["s", "t", "u"] as const).every((k) => from[k].every((c, a) => c === frame[k][a]));
  // A move of the box (the same axes) keeps the offsets as they are, bit for bit.
  const map = same ? null : (linear ?? frameLinearMap(from, frame));
  const keyframes = scene.animation.keyframes.map((key) =>
    map
      ? {
          ...key,
          moves: key.moves.map((move) => ({ point: move.point, offset: applyMat3(map, move.offset) })),
        }
      : key,
  );
  const { fit: _fit, ...lattice } = scene.lattice;
  const placed = {
    origin: [...frame.origin] as [number, number, number],
    s: [...frame.s] as [number, number, number],
    t: [...frame.t] as [number, number, number],
    u: [...frame.u] as [number, number, number],
  };
  return { ...scene, lattice: { ...lattice, frame: placed }, animation: { ...scene.animation, keyframes } };
}

/**
 * The changes of selected control points `indices` (flat) of the shown lattice `points` (flat
 * xyz, after the deformers) under X ↦ c + L (X − c) + d about the selection's `centre` (core's
 * transformPointsAbout): each point's [i, j, k] (`pointIndex`) and how far it moves, for
 * withShownLatticeChange. Points that do not move are left out.
 */
export function selectionTransformChanges(
  points: ArrayLike<number>,
  indices: readonly number[],
  pointIndex: (index: number) => readonly [number, number, number],
  centre: ArrayLike<number>,
  linear: Mat3,
  translation: ArrayLike<number>,
): LatticeChange[] {
  const moved = transformPointsAbout(points, indices, centre, linear, translation);
  const changes: LatticeChange[] = [];
  for (const index of indices) {
    const delta = [0, 1, 2].map((a) => moved[3 * index + a]! - points[3 * index + a]!) as [
      number,
      number,
      number,
    ];
    if (delta.some((d) => d !== 0)) changes.push({ point: pointIndex(index), delta });
  }
  return changes;
}
