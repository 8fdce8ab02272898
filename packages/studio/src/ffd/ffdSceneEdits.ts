import type { FfdScene } from "@animlab/core";

// The FFD lab's edits that are plain scene changes (no FFD math): loaded with the lab at start-up.
// The edits that need core's FFD evaluation are in ffdEdits.ts, loaded with the 3D view.

/** New lattice divisions; moves of points that no longer exist are dropped. */
export function withDivisions(scene: FfdScene, divisions: [number, number, number]): FfdScene {
  const [l, m, n] = divisions;
  const keyframes = scene.animation.keyframes.map((k) => ({
    time: k.time,
    moves: k.moves.filter((mv) => mv.point[0] <= l && mv.point[1] <= m && mv.point[2] <= n),
  }));
  return {
    ...scene,
    lattice: { ...scene.lattice, divisions },
    animation: { ...scene.animation, keyframes },
  };
}

/** Reset lattice: no keyframes and no deformers (the rest lattice). */
export function withLatticeReset(scene: FfdScene): FfdScene {
  return { ...scene, animation: { ...scene.animation, keyframes: [], deformers: [] } };
}

/**
 * The scene with an imported mesh file (its name as mesh.path): the lattice is fitted around it
 * (an explicit frame is dropped; the fit's margin is kept, 0.05 by default); the animation is kept.
 */
export function withMeshFile(scene: FfdScene, path: string): FfdScene {
  const { frame: _frame, ...lattice } = scene.lattice;
  return {
    ...scene,
    mesh: { type: "file", path },
    lattice: { ...lattice, fit: lattice.fit ?? { margin: 0.05 } },
  };
}
