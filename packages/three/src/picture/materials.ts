import {
  type BufferAttribute,
  Color,
  type ColorRepresentation,
  DoubleSide,
  LineBasicMaterial,
  MeshBasicMaterial,
  MeshStandardMaterial,
} from "three";

/** The colour of a vertex where the deformation folds the mesh over (core's Jacobian det J ≤ 0). */
export const FOLD_OVER_COLOR = "#e00000";

/**
 * The deformed mesh's material: lit (MeshStandardMaterial, roughness 0.55, metalness 0.05),
 * both sides drawn (a plane or an open mesh shows its back), coloured per vertex (the scene's
 * mesh colour, {@link FOLD_OVER_COLOR} where it folds over).
 */
export function createFfdMeshMaterial(): MeshStandardMaterial {
  return new MeshStandardMaterial({
    vertexColors: true,
    roughness: 0.55,
    metalness: 0.05,
    side: DoubleSide,
  });
}

/**
 * A control point's material: unlit, drawn over the mesh (no depth test) in the transparent
 * pass, which three.js sorts back to front, so nearer points cover farther ones.
 */
export function createControlPointMaterial(color: ColorRepresentation): MeshBasicMaterial {
  return new MeshBasicMaterial({ color, depthTest: false, transparent: true });
}

/** The lattice edges' material: lines at 80 % opacity over the mesh (no depth test). */
export function createLatticeEdgeMaterial(color: ColorRepresentation): LineBasicMaterial {
  return new LineBasicMaterial({ color, depthTest: false, transparent: true, opacity: 0.8 });
}

const scratch = new Color();

/**
 * Writes `color` (as three.js keeps it: linear RGB) into vertex colours `colors` (3 per
 * vertex) for vertices `first` … `end − 1` (all by default).
 */
export function fillVertexColors(
  colors: Float32Array | BufferAttribute,
  color: ColorRepresentation,
  first = 0,
  end?: number,
): void {
  const array = "array" in colors ? (colors.array as Float32Array) : colors;
  scratch.set(color);
  const last = end ?? array.length / 3;
  for (let v = first; v < last; v++) {
    array[3 * v] = scratch.r;
    array[3 * v + 1] = scratch.g;
    array[3 * v + 2] = scratch.b;
  }
}
