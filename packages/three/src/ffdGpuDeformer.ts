import type { FfdBinding, FreeFormDeformation } from "@animlab/core";
import {
  BufferAttribute,
  type BufferGeometry,
  DataTexture,
  FloatType,
  type Material,
  Matrix3,
  NearestFilter,
  RGBAFormat,
  Sphere,
  Vector3,
  type WebGLProgramParametersWithUniforms,
  type WebGLRenderer,
} from "three";
import { FFD_ATTRIBUTES, FFD_UNIFORMS, ffdGlsl, ffdGlslKey } from "./gpu/ffdGlsl.js";

/** Options of an FfdGpuDeformer. */
export interface FfdGpuDeformerOptions {
  /** core's FreeFormDeformation.bind of the geometry's positions, if already computed. */
  binding?: FfdBinding;
}

/**
 * A free-form deformation computed by the GPU in the vertex shader of any three.js built-in
 * material (MeshStandardMaterial, MeshPhongMaterial, MeshBasicMaterial, …): the geometry keeps its
 * rest positions; two attributes carry each vertex's binding (local coordinates and outside
 * weight, from core's FreeFormDeformation.bind, computed once), and a float texture carries the
 * lattice's displacements dP = P − P0, so a frame costs one upload of 4 (l + 1)(m + 1)(n + 1)
 * floats however large the mesh. The shader (gpu/ffdGlsl.ts) evaluates core's formula and basis
 * in float32, and the normals from the deformation's Jacobian.
 *
 * The CPU kernel (core's deform, FfdModifier) stays the reference: use it where positions must
 * be read (picking, export, fold-over); a browser test compares the two (float32 tolerance).
 *
 *     const gpu = new FfdGpuDeformer(geometry, ffd);
 *     const mesh = new Mesh(geometry, gpu.patch(new MeshStandardMaterial()));
 *     ffd.moveControlPoint(…); gpu.update();   // then render
 */
export class FfdGpuDeformer {
  readonly geometry: BufferGeometry;
  readonly ffd: FreeFormDeformation;
  /** The rest shape's binding (core's FreeFormDeformation.bind). */
  readonly binding: FfdBinding;
  /** The displacements dP_ijk at texel (j (n + 1) + k, i), RGBA float (xyz used). */
  readonly displacementTexture: DataTexture;
  /** The uniforms every patched material shares (one texture upload serves them all). */
  readonly uniforms: {
    readonly [FFD_UNIFORMS.displacement]: { value: DataTexture };
    readonly [FFD_UNIFORMS.localFromWorld]: { value: Matrix3 };
  };
  private readonly glsl: string;
  private readonly cacheKey: string;
  private readonly displacements: Float32Array;
  /** Bounds of the rest positions: min xyz, max xyz. */
  private readonly restBounds: Float64Array;

  /**
   * `options.binding`: the rest shape's binding when the caller has it already (core's
   * FreeFormDeformation.bind of these very positions, e.g. an editor's CPU path), so a large mesh
   * is not bound twice; its vertex count must be the geometry's.
   */
  constructor(geometry: BufferGeometry, ffd: FreeFormDeformation, options: FfdGpuDeformerOptions = {}) {
    const position = geometry.getAttribute("position");
    if (position?.itemSize !== 3)
      throw new TypeError("FfdGpuDeformer: the geometry needs a position attribute of 3 components");
    this.geometry = geometry;
    this.ffd = ffd;
    const count = position.count;
    const rest = new Float64Array(3 * count);
    const bounds = new Float64Array([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
    for (let v = 0; v < count; v++) {
      const x = position.getX(v);
      const y = position.getY(v);
      const z = position.getZ(v);
      rest[3 * v] = x;
      rest[3 * v + 1] = y;
      rest[3 * v + 2] = z;
      if (x < bounds[0]!) bounds[0] = x;
      if (y < bounds[1]!) bounds[1] = y;
      if (z < bounds[2]!) bounds[2] = z;
      if (x > bounds[3]!) bounds[3] = x;
      if (y > bounds[4]!) bounds[4] = y;
      if (z > bounds[5]!) bounds[5] = z;
    }
    this.restBounds = bounds;
    if (options.binding && options.binding.count !== count)
      throw new RangeError(
        `FfdGpuDeformer: the binding has ${options.binding.count} vertices, the geometry ${count}`,
      );
    this.binding = options.binding ?? ffd.bind(rest);
    geometry.setAttribute(
      FFD_ATTRIBUTES.local,
      new BufferAttribute(Float32Array.from(this.binding.local), 3),
    );
    geometry.setAttribute(
      FFD_ATTRIBUTES.influence,
      new BufferAttribute(Float32Array.from(this.binding.influence), 1),
    );
    const { l, m, n } = ffd.lattice;
    const shape = { l, m, n, basis: ffd.basis };
    this.glsl = ffdGlsl(shape);
    this.cacheKey = ffdGlslKey(shape);
    this.displacements = new Float32Array(4 * (l + 1) * (m + 1) * (n + 1));
    this.displacementTexture = new DataTexture(
      this.displacements,
      (m + 1) * (n + 1),
      l + 1,
      RGBAFormat,
      FloatType,
    );
    this.displacementTexture.magFilter = NearestFilter;
    this.displacementTexture.minFilter = NearestFilter;
    this.displacementTexture.generateMipmaps = false;
    const { sRow, tRow, uRow } = ffd.frame;
    this.uniforms = {
      [FFD_UNIFORMS.displacement]: { value: this.displacementTexture },
      [FFD_UNIFORMS.localFromWorld]: {
        value: new Matrix3().set(
          sRow[0],
          sRow[1],
          sRow[2],
          tRow[0],
          tRow[1],
          tRow[2],
          uRow[0],
          uRow[1],
          uRow[2],
        ),
      },
    };
    this.update();
  }

  /**
   * Makes `material` deform by this lattice: its vertex shader reads the binding attributes and
   * the displacement texture (three.js's onBeforeCompile; any earlier onBeforeCompile still runs
   * first). One compiled program per lattice shape and basis. Returns the material.
   */
  patch<T extends Material>(material: T): T {
    const previous = material.onBeforeCompile;
    const { glsl, uniforms } = this;
    material.onBeforeCompile = (shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer) => {
      previous.call(material, shader, renderer);
      shader.uniforms[FFD_UNIFORMS.displacement] = uniforms[FFD_UNIFORMS.displacement];
      shader.uniforms[FFD_UNIFORMS.localFromWorld] = uniforms[FFD_UNIFORMS.localFromWorld];
      shader.vertexShader = patchVertexShader(shader.vertexShader, glsl);
    };
    const previousKey = material.customProgramCacheKey.bind(material);
    const key = this.cacheKey;
    material.customProgramCacheKey = () => `${previousKey()}|${key}`;
    material.needsUpdate = true;
    return material;
  }

  /**
   * Sends the lattice's current control points to the GPU (dP = P − P0 into the texture) and
   * sets the geometry's bounding sphere to one that holds every deformed vertex (the rest box
   * grown by the box of the displacements and 0: X' = X + w Σ b dP with w and Σ b in [0, 1]),
   * so frustum culling stays right without reading the GPU's positions.
   */
  update(): this {
    const { controlPoints, restControlPoints } = this.ffd;
    const out = this.displacements;
    let x0 = 0;
    let y0 = 0;
    let z0 = 0;
    let x1 = 0;
    let y1 = 0;
    let z1 = 0;
    for (let c = 0, t = 0; c < controlPoints.length; c += 3, t += 4) {
      const dx = controlPoints[c]! - restControlPoints[c]!;
      const dy = controlPoints[c + 1]! - restControlPoints[c + 1]!;
      const dz = controlPoints[c + 2]! - restControlPoints[c + 2]!;
      out[t] = dx;
      out[t + 1] = dy;
      out[t + 2] = dz;
      out[t + 3] = 0;
      if (dx < x0) x0 = dx;
      if (dy < y0) y0 = dy;
      if (dz < z0) z0 = dz;
      if (dx > x1) x1 = dx;
      if (dy > y1) y1 = dy;
      if (dz > z1) z1 = dz;
    }
    this.displacementTexture.needsUpdate = true;
    const b = this.restBounds;
    const min = new Vector3(b[0]! + x0, b[1]! + y0, b[2]! + z0);
    const max = new Vector3(b[3]! + x1, b[4]! + y1, b[5]! + z1);
    const sphere = this.geometry.boundingSphere ?? new Sphere();
    sphere.center.addVectors(min, max).multiplyScalar(0.5);
    sphere.radius = min.distanceTo(max) / 2;
    this.geometry.boundingSphere = sphere;
    this.geometry.boundingBox = null;
    return this;
  }

  /** Frees the displacement texture (the materials and geometry are the caller's). */
  dispose(): void {
    this.displacementTexture.dispose();
  }
}

/** The three.js chunk names the patch hooks into; a shader without them is refused. */
const MAIN = "void main() {";
const BEGIN_VERTEX = "#include <begin_vertex>";
const BEGIN_NORMAL = "#include <beginnormal_vertex>";

/**
 * Inserts the deformation into a built-in material's vertex shader: declarations before main,
 * the evaluation at the start of main, and the deformed position and normal right after
 * three.js's begin_vertex and beginnormal_vertex chunks (so morphing, skinning and the
 * projection that follow see the deformed values).
 */
export function patchVertexShader(source: string, glsl: string): string {
  if (!source.includes(MAIN) || !source.includes(BEGIN_VERTEX)) {
    throw new TypeError(
      `FfdGpuDeformer: the material's vertex shader has no "${MAIN}" or "${BEGIN_VERTEX}" (use a three.js built-in material)`,
    );
  }
  const declarations = `attribute vec3 ${FFD_ATTRIBUTES.local};
attribute float ${FFD_ATTRIBUTES.influence};
${glsl}
vec3 ffdDeformedPosition;
vec3 ffdDeformedNormal;
`;
  let patched = source.replace(
    MAIN,
    `${declarations}${MAIN}
  ffdDeform(position, ${FFD_ATTRIBUTES.local}, ${FFD_ATTRIBUTES.influence}, normal, ffdDeformedPosition, ffdDeformedNormal);`,
  );
  patched = patched.replace(BEGIN_VERTEX, `${BEGIN_VERTEX}\n  transformed = ffdDeformedPosition;`);
  if (patched.includes(BEGIN_NORMAL)) {
    patched = patched.replace(
      BEGIN_NORMAL,
      `${BEGIN_NORMAL}\n  if (dot(ffdDeformedNormal, ffdDeformedNormal) > 0.0) objectNormal = normalize(ffdDeformedNormal);`,
    );
  }
  return patched;
}
