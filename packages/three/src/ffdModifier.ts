import { type FfdBinding, type FreeFormDeformation, vertexNormals } from "@animlab/core";
import { BufferAttribute, type BufferGeometry, type InterleavedBufferAttribute } from "three";

/** Options of an FfdModifier. */
export interface FfdModifierOptions {
  /**
   * Recompute the vertex normals after each deformation (core's vertexNormals: area-weighted face
   * normals over the geometry's own triangles, as three's computeVertexNormals); default true.
   */
  normals?: boolean;
}

/**
 * A free-form deformation applied to a three.js BufferGeometry: the geometry's positions at
 * construction are its rest shape, bound once to the lattice (core's FreeFormDeformation.bind:
 * local coordinates (s, t, u) and per-axis basis weights); each `update()` then deforms the rest
 * shape by the lattice's current control points with core's kernel (FreeFormDeformation.deform,
 * Bernstein or B-spline, the 3 × 3 × 3 case in WebAssembly SIMD where available), writes the
 * result into the position attribute and recomputes the normals.
 *
 * The deformation is computed in double precision: `positions` holds core's result bit for bit;
 * the position attribute holds it rounded to float32 (what WebGL draws). Move control points on
 * `ffd` (setControlPoints, moveControlPoint, a LatticeAnimation's setTime), then call update().
 */
export class FfdModifier {
  readonly geometry: BufferGeometry;
  readonly ffd: FreeFormDeformation;
  /** The rest shape's binding (computed once; 3 + (l + 1) + (m + 1) + (n + 1) + 1 doubles per vertex). */
  readonly binding: FfdBinding;
  /** The deformed positions of the last update, flat xyz, in double precision (core's output). */
  readonly positions: Float64Array;
  private readonly computeNormals: boolean;
  private readonly triangles: ArrayLike<number>;
  private readonly normals: Float32Array<ArrayBuffer>;

  constructor(geometry: BufferGeometry, ffd: FreeFormDeformation, options: FfdModifierOptions = {}) {
    const position = geometry.getAttribute("position") as
      | BufferAttribute
      | InterleavedBufferAttribute
      | undefined;
    if (position?.itemSize !== 3)
      throw new TypeError("FfdModifier: the geometry needs a position attribute of 3 components");
    this.geometry = geometry;
    this.ffd = ffd;
    const rest = new Float64Array(3 * position.count);
    for (let v = 0; v < position.count; v++) {
      rest[3 * v] = position.getX(v);
      rest[3 * v + 1] = position.getY(v);
      rest[3 * v + 2] = position.getZ(v);
    }
    this.binding = ffd.bind(rest);
    this.positions = Float64Array.from(rest);
    this.computeNormals = options.normals ?? true;
    const index = geometry.getIndex();
    this.triangles = index
      ? (index.array as ArrayLike<number>)
      : Uint32Array.from({ length: position.count - (position.count % 3) }, (_, i) => i);
    this.normals = new Float32Array(3 * position.count);
  }

  /**
   * Deforms the rest shape by the lattice's current control points: `positions` (double), the
   * position attribute (float32) and, with `normals`, the normal attribute (created if the geometry
   * has none); the bounding box and sphere are cleared, so three.js recomputes them when it needs
   * them (culling, raycasting). Cost: one kernel pass, one copy, one normal pass.
   */
  update(): this {
    const { geometry, positions } = this;
    this.ffd.deform(this.binding, positions);
    const position = geometry.getAttribute("position") as BufferAttribute | InterleavedBufferAttribute;
    writeVectors(position, positions);
    position.needsUpdate = true;
    if (this.computeNormals) {
      vertexNormals(positions, this.triangles, this.normals);
      let normal = geometry.getAttribute("normal") as
        | BufferAttribute
        | InterleavedBufferAttribute
        | undefined;
      if (!normal || normal.count !== position.count || normal.itemSize !== 3) {
        normal = new BufferAttribute(new Float32Array(this.normals.length), 3);
        geometry.setAttribute("normal", normal);
      }
      writeVectors(normal, this.normals);
      normal.needsUpdate = true;
    }
    geometry.boundingBox = null;
    geometry.boundingSphere = null;
    return this;
  }
}

/** Writes flat xyz values into an attribute: one typed-array copy when it is a plain float32 one. */
function writeVectors(
  attribute: BufferAttribute | InterleavedBufferAttribute,
  values: ArrayLike<number>,
): void {
  const array = (attribute as BufferAttribute).array;
  if (
    !(attribute as InterleavedBufferAttribute).isInterleavedBufferAttribute &&
    array instanceof Float32Array
  ) {
    array.set(values as Float64Array | Float32Array);
    return;
  }
  for (let v = 0; v < attribute.count; v++)
    attribute.setXYZ(v, values[3 * v]!, values[3 * v + 1]!, values[3 * v + 2]!);
}
