import { type FfdScene, LatticeAnimation } from "@animlab/core";
import { ffdMesh, ffdMeshKey } from "./ffdMeshes.js";
import type { Built } from "./ffdViewState.js";

/** What identifies the mesh a scene names, and the mesh in its lattice (the binding's key). */
export interface BuildKeys {
  meshKey: string;
  bindKey: string;
}

/** The keys of `scene`'s mesh and of its binding (mesh and lattice). */
export function buildKeys(scene: FfdScene): BuildKeys {
  const meshKey = ffdMeshKey(scene.mesh);
  return { meshKey, bindKey: `${meshKey}|${JSON.stringify(scene.lattice)}` };
}

/** True when `old` shows `scene` as it is: the same mesh, lattice and animation. */
export function builtFor(old: Built | null, scene: FfdScene, keys: BuildKeys): boolean {
  return old !== null && old.bindKey === keys.bindKey && old.animationOf === scene.animation;
}

/**
 * What the view shows for `scene`, reusing what has not changed: the mesh is built again only
 * when the scene names another (ffdMesh), the binding (core's bind) only when the mesh or the
 * lattice changed; the lattice animation is new each time (it holds the scene's keyframes and
 * deformers). Throws when the mesh or the lattice cannot be built.
 */
export function rebuild(
  old: Built | null,
  scene: FfdScene,
  keys: BuildKeys,
): { built: Built; mesh: boolean; lattice: boolean } {
  const meshChanged = !old || old.meshKey !== keys.meshKey;
  const mesh = meshChanged ? ffdMesh(scene.mesh) : old.mesh;
  const animation = new LatticeAnimation(scene, mesh.positions);
  const latticeChanged = meshChanged || old.bindKey !== keys.bindKey;
  const binding = latticeChanged ? animation.ffd.bind(mesh.positions) : old.binding;
  return {
    built: { ...keys, mesh, animationOf: scene.animation, animation, binding },
    mesh: meshChanged,
    lattice: latticeChanged,
  };
}
