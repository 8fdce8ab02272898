import {
  emptyBounds,
  type FfdBinding,
  FreeFormDeformation,
  type Lattice,
  type OutsidePolicy,
} from "@animlab/core";

/** What a worker needs to rebuild the lab's deformation for its vertex range (small, cloneable). */
export interface RangeSpec {
  lattice: Lattice;
  basis: FreeFormDeformation["basis"];
  outside: OutsidePolicy;
  falloff: number;
  /** The undeformed positions of the range's vertices (flat xyz). */
  rest: Float32Array;
}

/** The spec of vertices [first, last) of `rest` for the deformation `ffd`. */
export function rangeSpec(
  ffd: FreeFormDeformation,
  rest: Float32Array,
  first: number,
  last: number,
): RangeSpec {
  return {
    lattice: ffd.lattice,
    basis: ffd.basis,
    outside: ffd.outside,
    falloff: ffd.falloff,
    rest: rest.slice(3 * first, 3 * last),
  };
}

/**
 * One vertex range of a split deformation step (deformWorker.ts): core's FreeFormDeformation
 * of the same lattice and options as the lab's, bound once to the range's rest positions, then
 * per step core's setControlPoints and deform. Binding is per vertex and deform's per-vertex
 * arithmetic reads only that vertex's binding and the control points' displacement
 * (controlPoints − rest, the same subtraction as the lab's), so the range's result is bit for
 * bit the lab's deform of the same vertices.
 */
export class RangeDeformer {
  private readonly ffd: FreeFormDeformation;
  private readonly binding: FfdBinding;
  readonly count: number;

  constructor(spec: RangeSpec) {
    this.ffd = new FreeFormDeformation(spec.lattice, {
      basis: spec.basis,
      outside: spec.outside,
      falloff: spec.falloff,
    });
    this.binding = this.ffd.bind(spec.rest);
    this.count = this.binding.count;
  }

  /** Deforms the range with `controlPoints` (flat xyz) into `out` (3 × count); returns its bounds. */
  deform(controlPoints: ArrayLike<number>, out: Float32Array, bounds = new Float64Array(6)): Float64Array {
    this.ffd.setControlPoints(controlPoints);
    this.ffd.deform(this.binding, out, 0, this.count, emptyBounds(bounds));
    return bounds;
  }
}
