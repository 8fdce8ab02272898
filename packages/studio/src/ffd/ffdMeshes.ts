import type { FfdMeshSpec, TriangleMesh } from "@animlab/core";
import { builtinMesh, toTriangleMesh } from "@animlab/three";
import { t } from "../i18n/index.js";
import { meshStore } from "./meshStore.js";

/** What identifies the mesh `spec` names now: the spec, and for a file the hash of its content. */
export function ffdMeshKey(spec: FfdMeshSpec): string {
  const key = JSON.stringify(spec);
  return spec.type === "file" ? `${key}#${meshStore.resolved(spec.path)?.hash ?? "missing"}` : key;
}

/**
 * The mesh an FFD scene names: a built-in model from @animlab/three's builtinMesh (the same code
 * the CLI runs: the cylinder and plane from core, the Utah teapot from three.js, the Stanford
 * bunny from npm `bunny`; no weld), or a mesh file imported in this browser (meshStore: the lab loads it from IndexedDB first;
 * one not loaded throws, naming mesh.path).
 */
export function ffdMesh(spec: FfdMeshSpec): TriangleMesh {
  if (spec.type === "file") {
    const file = meshStore.resolved(spec.path);
    if (!file) throw new Error(t("ffd:lab.meshNotStored", { path: spec.path }));
    return file.mesh;
  }
  return toTriangleMesh(builtinMesh(spec), spec.name);
}
