import type { Material, Object3D } from "three";

/** Frees the GPU resources (geometries and materials) of an object tree. */
export function disposeTree(root: Object3D): void {
  root.traverse((object) => {
    const node = object as Object3D & { geometry?: { dispose(): void }; material?: Material | Material[] };
    node.geometry?.dispose();
    const material = node.material;
    if (Array.isArray(material)) for (const m of material) m.dispose();
    else material?.dispose();
  });
}
