import { AnimlabInputError } from "../errors.js";
import { type BasisKind, basisDerivatives, basisWeights } from "./basis.js";
import {
  controlIndex,
  controlPointCount,
  initialControlPoints,
  type Lattice,
  type LocalFrame,
  localCoordinates,
  localFrame,
  validateLattice,
} from "./lattice.js";
import { growBounds } from "./positionBounds.js";
import {
  type AxisPowerBasis,
  bernsteinAxisPowerBasis,
  bsplineAxisPowerBasis,
  piecewisePowerCoefficients,
  powerCoefficients,
} from "./powerBasis.js";
import { QuadraticSimdBinding, quadraticSimdAvailable } from "./wasm/quadraticKernel.js";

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
 * Options of a FreeFormDeformation: the basis of the lattice, what happens outside it and whether
 * the SIMD kernel may run.
 */
export interface FfdOptions {
  /** `bernstein` (Sederberg-Parry, the default) or `bspline` (local control; see BasisKind). */
  basis?: BasisKind;
  /** Points with local coordinates outside [0, 1]; default `unchanged`. */
  outside?: OutsidePolicy;
  /** Falloff distance in local units for `falloff`; default 0.25. */
  falloff?: number;
  /**
   * Evaluate the 3 x 3 x 3 Bernstein lattice with the WebAssembly SIMD kernel where the engine
   * has it (default true; bit for bit the JavaScript loop's result, see wasm/quadraticKernel.ts).
   */
  simd?: boolean;
}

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

const FACE_TOLERANCE = 1e-9;

/**
 * Highest Bernstein degree per axis evaluated in power form. The power form of b_i^d on one span
 * [0, 1] has coefficients C(d, i) C(d − i, k − i) whose row sums grow like 3^d, and its rounding
 * error with them (4.6e-12 at d = 5 against the direct sum, measured); on K = ceil(d / 2) spans
 * they grow like (1 + 1/K)^d and the error stays near 1e-14 up to d = 16 (test/ffdPowerForm.test.ts).
 * Higher degrees use the direct sum.
 */
export const MAX_POWER_FORM_DEGREE = 16;
/** Spans of a Bernstein axis of degree d in power form (see bernsteinAxisPowerBasis). */
function bernsteinSpans(d: number): number {
  return d <= 2 ? 1 : Math.ceil(d / 2);
}
/** Largest piecewise power table (doubles) kept per deformation; finer lattices use the direct sum. */
const MAX_POWER_TABLE = 1 << 20;

/**
 * Free-form deformation (Sederberg and Parry 1986; the course's lab 3): a point with local
 * coordinates (s, t, u) in the lattice moves to
 *
 *   X_ffd = sum_i b_i(s) [ sum_j b_j(t) [ sum_k b_k(u) P_ijk ] ]
 *
 * (Bernstein b: the course's formula). animlab evaluates it in displacement form,
 * X' = X + w sum_ijk b_i(s) b_j(t) b_k(u) (P_ijk - P0_ijk), which is the same for points inside
 * (the undeformed lattice reproduces X, so sum b P0 = X) but is exactly the identity when no
 * control point has moved, and carries the outside policy's weight w. Cost: 7 flops per
 * control point per vertex (one product for the weight, three multiply-adds).
 */
export class FreeFormDeformation {
  readonly lattice: Lattice;
  readonly basis: BasisKind;
  readonly outside: OutsidePolicy;
  readonly falloff: number;
  /** Whether the 3 x 3 x 3 Bernstein lattice may use the WebAssembly SIMD kernel (FfdOptions.simd). */
  readonly simd: boolean;
  readonly frame: LocalFrame;
  /** The undeformed control points (flat xyz) and the current ones. */
  readonly restControlPoints: Float64Array;
  readonly controlPoints: Float64Array;
  private readonly displacement: Float64Array;
  /**
   * Bumped whenever the displacement changes; the power-form coefficients (this.power, or the
   * piecewise table) are recomputed only when their version is older (once per frame, not once
   * per deform call: a split step's halves and a drag's probes share them).
   */
  private displacementVersion = 0;
  private coefficientsVersion = -1;
  private readonly power: Float64Array;
  /** Per-axis piecewise power bases, or null when the direct sum is used (see deform). */
  private readonly powerBases: readonly [AxisPowerBasis, AxisPowerBasis, AxisPowerBasis] | null;
  private readonly powerTable: Float64Array;
  private readonly powerScratch: Float64Array;

  constructor(lattice: Lattice, options: FfdOptions = {}) {
    this.lattice = validateLattice(lattice);
    this.basis = options.basis ?? "bernstein";
    if (this.basis !== "bernstein" && this.basis !== "bspline")
      throw new AnimlabInputError("basis", this.basis, '"bernstein" or "bspline"');
    this.outside = options.outside ?? "unchanged";
    if (!["unchanged", "clamp", "falloff"].includes(this.outside)) {
      throw new AnimlabInputError("outside", this.outside, '"unchanged", "clamp" or "falloff"');
    }
    this.falloff = options.falloff ?? 0.25;
    if (!(this.falloff > 0) || !Number.isFinite(this.falloff))
      throw new AnimlabInputError("falloff", this.falloff, "a positive number");
    this.simd = options.simd ?? true;
    this.frame = localFrame(lattice);
    this.restControlPoints = initialControlPoints(lattice, this.basis);
    this.controlPoints = Float64Array.from(this.restControlPoints);
    this.displacement = new Float64Array(this.controlPoints.length);
    this.power = new Float64Array(this.controlPoints.length);
    const { l, m, n } = this.lattice;
    const axis = (d: number): AxisPowerBasis | null =>
      this.basis === "bspline"
        ? bsplineAxisPowerBasis(d, Math.min(3, d))
        : d <= MAX_POWER_FORM_DEGREE
          ? bernsteinAxisPowerBasis(d, bernsteinSpans(d))
          : null;
    const bases = [axis(l), axis(m), axis(n)] as const;
    const blocks = bases.reduce((p, b) => p * (b ? b.spans : 0), 1);
    const block = bases.reduce((p, b) => p * (b ? b.degree + 1 : 0), 3);
    if (bases[0] && bases[1] && bases[2] && blocks * block <= MAX_POWER_TABLE) {
      this.powerBases = [bases[0], bases[1], bases[2]];
      this.powerTable = new Float64Array(blocks * block);
      this.powerScratch = new Float64Array(2 * block);
    } else {
      this.powerBases = null;
      this.powerTable = new Float64Array(0);
      this.powerScratch = new Float64Array(0);
    }
  }

  /**
   * How `deform` evaluates this lattice: `quadratic` (3 x 3 x 3 Bernstein, written-out Horner),
   * `power` (piecewise power form, nested Horner, any size and basis within MAX_POWER_FORM_DEGREE
   * and the table limit) or `direct` (the weighted sum over the control points).
   */
  get evaluation(): "quadratic" | "power" | "direct" {
    const { l, m, n } = this.lattice;
    if (this.basis === "bernstein" && l === 2 && m === 2 && n === 2) return "quadratic";
    return this.powerBases ? "power" : "direct";
  }

  /**
   * What runs the evaluation: `wasm-simd` (the quadratic case in WebAssembly SIMD, two vertices
   * per instruction) or `javascript`.
   */
  get kernel(): "wasm-simd" | "javascript" {
    return this.evaluation === "quadratic" && this.simd && quadraticSimdAvailable()
      ? "wasm-simd"
      : "javascript";
  }

  /** Number of control points, (l + 1)(m + 1)(n + 1). */
  get controlPointCount(): number {
    return controlPointCount(this.lattice);
  }

  /** Index of P_ijk in controlPoints / 3. */
  index(i: number, j: number, k: number): number {
    return controlIndex(this.lattice, i, j, k);
  }

  /** Sets every control point (flat xyz, same length as controlPoints). */
  setControlPoints(points: ArrayLike<number>): void {
    if (points.length !== this.controlPoints.length) {
      throw new AnimlabInputError(
        "controlPoints",
        points,
        `${this.controlPoints.length} numbers (${this.controlPointCount} points)`,
      );
    }
    this.displacementVersion++;
    for (let c = 0; c < points.length; c++) {
      const v = points[c]!;
      if (!Number.isFinite(v)) throw new AnimlabInputError(`controlPoints[${c}]`, v, "a finite number");
      this.controlPoints[c] = v;
      this.displacement[c] = v - this.restControlPoints[c]!;
    }
  }

  /** Moves control point `index` by (dx, dy, dz). */
  moveControlPoint(index: number, dx: number, dy: number, dz: number): void {
    if (!Number.isInteger(index) || index < 0 || index >= this.controlPointCount) {
      throw new AnimlabInputError(
        "index",
        index,
        `a control point index in [0, ${this.controlPointCount - 1}]`,
      );
    }
    const o = 3 * index;
    this.displacementVersion++;
    this.controlPoints[o] = this.controlPoints[o]! + dx;
    this.controlPoints[o + 1] = this.controlPoints[o + 1]! + dy;
    this.controlPoints[o + 2] = this.controlPoints[o + 2]! + dz;
    for (let a = 0; a < 3; a++)
      this.displacement[o + a] = this.controlPoints[o + a]! - this.restControlPoints[o + a]!;
  }

  /** Computes the binding of a point set (flat xyz): local coordinates, basis weights, outside weight. */
  bind(positions: ArrayLike<number>): FfdBinding {
    const count = Math.floor(positions.length / 3);
    if (positions.length !== count * 3)
      throw new AnimlabInputError("positions", positions, "flat [x, y, z, ...] coordinates");
    const { l, m, n } = this.lattice;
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
      localCoordinates(this.frame, x, y, z, stu);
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
          : this.outside === "clamp"
            ? 1
            : this.outside === "falloff"
              ? smoothFalloff(overshoot / this.falloff)
              : 0;
      basisWeights(this.basis, l, stu[0]!, weightsS, v * (l + 1));
      basisWeights(this.basis, m, stu[1]!, weightsT, v * (m + 1));
      basisWeights(this.basis, n, stu[2]!, weightsU, v * (n + 1));
    }
    return { count, rest, local, weightsS, weightsT, weightsU, influence };
  }

  /**
   * Deformed positions of a bound point set into `out` (flat xyz, Float32Array or Float64Array),
   * vertices [first, last) (for splitting the work between workers). `bounds`, if given
   * ([x0, y0, z0, x1, y1, z1], see positionBounds.ts), is grown by the positions written: in
   * the same pass by the WebAssembly kernel, by a pass over `out` otherwise.
   */
  deform<T extends Float32Array | Float64Array>(
    binding: FfdBinding,
    out: T,
    first = 0,
    last = binding.count,
    bounds?: Float64Array,
  ): T {
    switch (this.evaluation) {
      case "quadratic": {
        const simd = this.simd ? QuadraticSimdBinding.of(binding) : null;
        if (simd) return simd.deform(this.coefficients(), out, first, last, bounds);
        this.deformQuadratic(binding, out, first, last);
        break;
      }
      case "power":
        this.deformPower(binding, out, first, last);
        break;
      case "direct":
        this.deformDirect(binding, out, first, last);
        break;
    }
    if (bounds) growBounds(out, first, last, bounds);
    return out;
  }

  /**
   * The power-form coefficients of the current displacement: the 27 vectors of the quadratic
   * case (powerCoefficients) or the piecewise table (piecewisePowerCoefficients), computed
   * when the displacement changed since the last call.
   */
  private coefficients(): Float64Array {
    if (this.coefficientsVersion !== this.displacementVersion) {
      if (this.evaluation === "quadratic") powerCoefficients(this.displacement, 2, 2, 2, this.power);
      else {
        const { l, m, n } = this.lattice;
        piecewisePowerCoefficients(
          this.displacement,
          [l, m, n],
          this.powerBases!,
          this.powerTable,
          this.powerScratch,
        );
      }
      this.coefficientsVersion = this.displacementVersion;
    }
    return this.evaluation === "quadratic" ? this.power : this.powerTable;
  }

  /**
   * The direct evaluation X' = X + w sum_ijk b_i(s) b_j(t) b_k(u) dP_ijk from the bound weights
   * (the reference the power forms are tested against): 7 flops per control point per vertex.
   */
  deformDirect<T extends Float32Array | Float64Array>(
    binding: FfdBinding,
    out: T,
    first = 0,
    last = binding.count,
  ): T {
    const { l, m, n } = this.lattice;
    const ls = l + 1;
    const ms = m + 1;
    const ns = n + 1;
    const d = this.displacement;
    const { rest, weightsS, weightsT, weightsU, influence } = binding;
    for (let v = first; v < last; v++) {
      const w = influence[v]!;
      let x = 0;
      let y = 0;
      let z = 0;
      if (w !== 0) {
        let c = 0;
        for (let i = 0; i < ls; i++) {
          const bi = weightsS[v * ls + i]!;
          for (let j = 0; j < ms; j++) {
            const bij = bi * weightsT[v * ms + j]!;
            for (let k = 0; k < ns; k++, c += 3) {
              const b = bij * weightsU[v * ns + k]!;
              x += b * d[c]!;
              y += b * d[c + 1]!;
              z += b * d[c + 2]!;
            }
          }
        }
      }
      out[3 * v] = rest[3 * v]! + w * x;
      out[3 * v + 1] = rest[3 * v + 1]! + w * y;
      out[3 * v + 2] = rest[3 * v + 2]! + w * z;
    }
    return out;
  }

  /**
   * The 3 x 3 x 3 Bernstein lattice (l = m = n = 2), the common case, evaluated in power form:
   * the displacement field is a polynomial of degree 2 in each of s, t, u whose 27 coefficient
   * vectors are computed once per displacement (powerCoefficients, see coefficients()), and
   * each vertex is a nested Horner evaluation D = sum_a s^a (sum_b t^b (c_ab0 + u (c_ab1 + u c_ab2))), written out: 78
   * multiply-adds and no per-vertex weights read (only s, t, u and the outside weight). Equal
   * to the Bernstein sum up to rounding (tested to 1e-12). `deform` runs the same expression in
   * WebAssembly SIMD where it can (wasm/quadraticKernel.ts); this loop is the fallback and the
   * kernel's bit-for-bit reference.
   */
  private deformQuadratic<T extends Float32Array | Float64Array>(
    binding: FfdBinding,
    out: T,
    first: number,
    last: number,
  ): T {
    const c = this.coefficients();
    const x000 = c[0]!;
    const y000 = c[1]!;
    const z000 = c[2]!;
    const x001 = c[3]!;
    const y001 = c[4]!;
    const z001 = c[5]!;
    const x002 = c[6]!;
    const y002 = c[7]!;
    const z002 = c[8]!;
    const x010 = c[9]!;
    const y010 = c[10]!;
    const z010 = c[11]!;
    const x011 = c[12]!;
    const y011 = c[13]!;
    const z011 = c[14]!;
    const x012 = c[15]!;
    const y012 = c[16]!;
    const z012 = c[17]!;
    const x020 = c[18]!;
    const y020 = c[19]!;
    const z020 = c[20]!;
    const x021 = c[21]!;
    const y021 = c[22]!;
    const z021 = c[23]!;
    const x022 = c[24]!;
    const y022 = c[25]!;
    const z022 = c[26]!;
    const x100 = c[27]!;
    const y100 = c[28]!;
    const z100 = c[29]!;
    const x101 = c[30]!;
    const y101 = c[31]!;
    const z101 = c[32]!;
    const x102 = c[33]!;
    const y102 = c[34]!;
    const z102 = c[35]!;
    const x110 = c[36]!;
    const y110 = c[37]!;
    const z110 = c[38]!;
    const x111 = c[39]!;
    const y111 = c[40]!;
    const z111 = c[41]!;
    const x112 = c[42]!;
    const y112 = c[43]!;
    const z112 = c[44]!;
    const x120 = c[45]!;
    const y120 = c[46]!;
    const z120 = c[47]!;
    const x121 = c[48]!;
    const y121 = c[49]!;
    const z121 = c[50]!;
    const x122 = c[51]!;
    const y122 = c[52]!;
    const z122 = c[53]!;
    const x200 = c[54]!;
    const y200 = c[55]!;
    const z200 = c[56]!;
    const x201 = c[57]!;
    const y201 = c[58]!;
    const z201 = c[59]!;
    const x202 = c[60]!;
    const y202 = c[61]!;
    const z202 = c[62]!;
    const x210 = c[63]!;
    const y210 = c[64]!;
    const z210 = c[65]!;
    const x211 = c[66]!;
    const y211 = c[67]!;
    const z211 = c[68]!;
    const x212 = c[69]!;
    const y212 = c[70]!;
    const z212 = c[71]!;
    const x220 = c[72]!;
    const y220 = c[73]!;
    const z220 = c[74]!;
    const x221 = c[75]!;
    const y221 = c[76]!;
    const z221 = c[77]!;
    const x222 = c[78]!;
    const y222 = c[79]!;
    const z222 = c[80]!;
    const { rest, local, influence } = binding;
    for (let v = first; v < last; v++) {
      const o = 3 * v;
      const w = influence[v]!;
      let s = local[o]!;
      let t = local[o + 1]!;
      let u = local[o + 2]!;
      s = s < 0 ? 0 : s > 1 ? 1 : s;
      t = t < 0 ? 0 : t > 1 ? 1 : t;
      u = u < 0 ? 0 : u > 1 ? 1 : u;
      const x0 =
        x000 +
        u * (x001 + u * x002) +
        t * (x010 + u * (x011 + u * x012) + t * (x020 + u * (x021 + u * x022)));
      const y0 =
        y000 +
        u * (y001 + u * y002) +
        t * (y010 + u * (y011 + u * y012) + t * (y020 + u * (y021 + u * y022)));
      const z0 =
        z000 +
        u * (z001 + u * z002) +
        t * (z010 + u * (z011 + u * z012) + t * (z020 + u * (z021 + u * z022)));
      const x1 =
        x100 +
        u * (x101 + u * x102) +
        t * (x110 + u * (x111 + u * x112) + t * (x120 + u * (x121 + u * x122)));
      const y1 =
        y100 +
        u * (y101 + u * y102) +
        t * (y110 + u * (y111 + u * y112) + t * (y120 + u * (y121 + u * y122)));
      const z1 =
        z100 +
        u * (z101 + u * z102) +
        t * (z110 + u * (z111 + u * z112) + t * (z120 + u * (z121 + u * z122)));
      const x2 =
        x200 +
        u * (x201 + u * x202) +
        t * (x210 + u * (x211 + u * x212) + t * (x220 + u * (x221 + u * x222)));
      const y2 =
        y200 +
        u * (y201 + u * y202) +
        t * (y210 + u * (y211 + u * y212) + t * (y220 + u * (y221 + u * y222)));
      const z2 =
        z200 +
        u * (z201 + u * z202) +
        t * (z210 + u * (z211 + u * z212) + t * (z220 + u * (z221 + u * z222)));
      out[o] = rest[o]! + w * (x0 + s * (x1 + s * x2));
      out[o + 1] = rest[o + 1]! + w * (y0 + s * (y1 + s * y2));
      out[o + 2] = rest[o + 2]! + w * (z0 + s * (z1 + s * z2));
    }
    return out;
  }

  /**
   * Any lattice in piecewise power form (piecewisePowerCoefficients, once per displacement):
   * per vertex the span of each local coordinate, y = K x − σ, and the nested Horner evaluation
   *   D = sum_a ys^a (sum_b yt^b (sum_c yu^c C_abc))
   * of the span cell's (ps+1)(pt+1)(pu+1) coefficient vectors: 6 flops per coefficient and no
   * per-vertex weights read. Equal to the direct sum up to rounding (tested to 1e-12).
   */
  private deformPower<T extends Float32Array | Float64Array>(
    binding: FfdBinding,
    out: T,
    first: number,
    last: number,
  ): T {
    const bases = this.powerBases!;
    const c = this.coefficients();
    const [bs, bt, bu] = bases;
    const ks = bs.spans;
    const kt = bt.spans;
    const ku = bu.spans;
    const ps = bs.degree;
    const pt = bt.degree;
    const pu = bu.degree;
    const rowU = 3 * (pu + 1);
    const rowT = rowU * (pt + 1);
    const block = rowT * (ps + 1);
    const { rest, local, influence } = binding;
    for (let v = first; v < last; v++) {
      const o = 3 * v;
      const w = influence[v]!;
      if (w === 0) {
        out[o] = rest[o]!;
        out[o + 1] = rest[o + 1]!;
        out[o + 2] = rest[o + 2]!;
        continue;
      }
      const s = local[o]! * ks;
      const t = local[o + 1]! * kt;
      const u = local[o + 2]! * ku;
      // Span and local coordinate per axis, the coordinate clamped to the lattice.
      const sigma = s <= 0 ? 0 : s >= ks ? ks - 1 : Math.floor(s);
      const tau = t <= 0 ? 0 : t >= kt ? kt - 1 : Math.floor(t);
      const ups = u <= 0 ? 0 : u >= ku ? ku - 1 : Math.floor(u);
      const ys = s <= 0 ? 0 : s >= ks ? 1 : s - sigma;
      const yt = t <= 0 ? 0 : t >= kt ? 1 : t - tau;
      const yu = u <= 0 ? 0 : u >= ku ? 1 : u - ups;
      const base = ((sigma * kt + tau) * ku + ups) * block;
      const u2 = yu * yu;
      const u3 = u2 * yu;
      const u4 = u2 * u2;
      let x = 0;
      let y = 0;
      let z = 0;
      for (let a = ps, pa = base + ps * rowT; a >= 0; a--, pa -= rowT) {
        let xa = 0;
        let ya = 0;
        let za = 0;
        for (let b = pt, p = pa + pt * rowU; b >= 0; b--, p -= rowU) {
          // sum_c yu^c C_abc: written out for degrees up to 4 along u (the common ones: cubic
          // B-splines, Bernstein up to 5 planes; 2-3 times faster in V8 than a loop), Horner beyond.
          let xb: number;
          let yb: number;
          let zb: number;
          switch (pu) {
            case 1:
              xb = c[p]! + yu * c[p + 3]!;
              yb = c[p + 1]! + yu * c[p + 4]!;
              zb = c[p + 2]! + yu * c[p + 5]!;
              break;
            case 2:
              xb = c[p]! + yu * c[p + 3]! + u2 * c[p + 6]!;
              yb = c[p + 1]! + yu * c[p + 4]! + u2 * c[p + 7]!;
              zb = c[p + 2]! + yu * c[p + 5]! + u2 * c[p + 8]!;
              break;
            case 3:
              xb = c[p]! + yu * c[p + 3]! + u2 * c[p + 6]! + u3 * c[p + 9]!;
              yb = c[p + 1]! + yu * c[p + 4]! + u2 * c[p + 7]! + u3 * c[p + 10]!;
              zb = c[p + 2]! + yu * c[p + 5]! + u2 * c[p + 8]! + u3 * c[p + 11]!;
              break;
            case 4:
              xb = c[p]! + yu * c[p + 3]! + u2 * c[p + 6]! + u3 * c[p + 9]! + u4 * c[p + 12]!;
              yb = c[p + 1]! + yu * c[p + 4]! + u2 * c[p + 7]! + u3 * c[p + 10]! + u4 * c[p + 13]!;
              zb = c[p + 2]! + yu * c[p + 5]! + u2 * c[p + 8]! + u3 * c[p + 11]! + u4 * c[p + 14]!;
              break;
            default: {
              let q = p + 3 * pu;
              xb = c[q]!;
              yb = c[q + 1]!;
              zb = c[q + 2]!;
              for (let k = pu - 1; k >= 0; k--) {
                q -= 3;
                xb = xb * yu + c[q]!;
                yb = yb * yu + c[q + 1]!;
                zb = zb * yu + c[q + 2]!;
              }
            }
          }
          xa = xa * yt + xb;
          ya = ya * yt + yb;
          za = za * yt + zb;
        }
        x = x * ys + xa;
        y = y * ys + ya;
        z = z * ys + za;
      }
      out[o] = rest[o]! + w * x;
      out[o + 1] = rest[o + 1]! + w * y;
      out[o + 2] = rest[o + 2]! + w * z;
    }
    return out;
  }

  /**
   * After moving control point P_ijk by delta, updates deformed positions in place:
   * X += w b_i(s) b_j(t) b_k(u) delta — exactly the change of the full evaluation, at 4 products
   * and 3 additions per vertex. (Also apply the move itself with moveControlPoint.) `bounds`, if
   * given ([x0, y0, z0, x1, y1, z1], positionBounds.ts), is grown by the updated positions in
   * the same pass.
   */
  applyControlPointMove(
    binding: FfdBinding,
    index: number,
    dx: number,
    dy: number,
    dz: number,
    positions: Float32Array | Float64Array,
    bounds?: Float64Array,
  ): void {
    const { l, m, n } = this.lattice;
    const ls = l + 1;
    const ms = m + 1;
    const ns = n + 1;
    const k = index % ns;
    const j = Math.floor(index / ns) % ms;
    const i = Math.floor(index / (ns * ms));
    const { weightsS, weightsT, weightsU, influence } = binding;
    // The bounds of the stored (for a Float32Array: rounded) values, grown in the same pass.
    let x0 = bounds ? bounds[0]! : 0;
    let y0 = bounds ? bounds[1]! : 0;
    let z0 = bounds ? bounds[2]! : 0;
    let x1 = bounds ? bounds[3]! : 0;
    let y1 = bounds ? bounds[4]! : 0;
    let z1 = bounds ? bounds[5]! : 0;
    for (let v = 0; v < binding.count; v++) {
      const b = influence[v]! * weightsS[v * ls + i]! * weightsT[v * ms + j]! * weightsU[v * ns + k]!;
      positions[3 * v] = positions[3 * v]! + b * dx;
      positions[3 * v + 1] = positions[3 * v + 1]! + b * dy;
      positions[3 * v + 2] = positions[3 * v + 2]! + b * dz;
      const x = positions[3 * v]!;
      const y = positions[3 * v + 1]!;
      const z = positions[3 * v + 2]!;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
      if (z < z0) z0 = z;
      if (z > z1) z1 = z;
    }
    if (bounds) {
      bounds[0] = x0;
      bounds[1] = y0;
      bounds[2] = z0;
      bounds[3] = x1;
      bounds[4] = y1;
      bounds[5] = z1;
    }
  }

  /** The weight of every control point for vertex v (w b_i b_j b_k), flat, in control-point order. */
  vertexWeights(
    binding: FfdBinding,
    v: number,
    out = new Float64Array(this.controlPointCount),
  ): Float64Array {
    const { l, m, n } = this.lattice;
    let c = 0;
    for (let i = 0; i <= l; i++) {
      for (let j = 0; j <= m; j++) {
        for (let k = 0; k <= n; k++) {
          out[c++] =
            binding.influence[v]! *
            binding.weightsS[v * (l + 1) + i]! *
            binding.weightsT[v * (m + 1) + j]! *
            binding.weightsU[v * (n + 1) + k]!;
        }
      }
    }
    return out;
  }

  /**
   * Direct manipulation (Hsu, Hughes, Kaufman, "Direct manipulation of free-form deformations",
   * SIGGRAPH 1992): move vertices `vertices` by `deltas` (flat xyz, one per vertex) by the
   * smallest change of the control points, dP = B+ dX with B the (vertices x control points)
   * matrix of weights and B+ = B^T (B B^T)^-1 its pseudo-inverse (rows independent). Applies
   * the change to the control points and returns it (flat xyz per control point).
   */
  directManipulation(
    binding: FfdBinding,
    vertices: readonly number[],
    deltas: ArrayLike<number>,
  ): Float64Array {
    const k = vertices.length;
    if (k === 0 || deltas.length !== 3 * k)
      throw new AnimlabInputError("deltas", deltas, `${3 * k} numbers (x, y, z per dragged vertex)`);
    const c = this.controlPointCount;
    const rows = vertices.map((v, r) => {
      if (!Number.isInteger(v) || v < 0 || v >= binding.count)
        throw new AnimlabInputError(`vertices[${r}]`, v, `a vertex index in [0, ${binding.count - 1}]`);
      return this.vertexWeights(binding, v);
    });
    // G = B B^T (k x k), solved for each axis: G y = dX, then dP = B^T y.
    const g = new Float64Array(k * k);
    for (let a = 0; a < k; a++)
      for (let b = 0; b < k; b++) {
        let sum = 0;
        for (let p = 0; p < c; p++) sum += rows[a]![p]! * rows[b]![p]!;
        g[a * k + b] = sum;
      }
    const change = new Float64Array(3 * c);
    for (let axis = 0; axis < 3; axis++) {
      const rhs = Float64Array.from({ length: k }, (_, r) => deltas[3 * r + axis]!);
      const y = solveSymmetric(g, rhs, k);
      for (let p = 0; p < c; p++) {
        let sum = 0;
        for (let r = 0; r < k; r++) sum += rows[r]![p]! * y[r]!;
        change[3 * p + axis] = sum;
      }
    }
    for (let p = 0; p < c; p++)
      this.moveControlPoint(p, change[3 * p]!, change[3 * p + 1]!, change[3 * p + 2]!);
    return change;
  }

  /**
   * The Jacobian determinant det(dX'/dX) at every bound vertex: > 0 where the deformation keeps
   * orientation, <= 0 where the mesh folds over. dX'/dX = I + w D M with D = [sum b_s' dP,
   * sum b_t' dP, sum b_u' dP] (derivatives of the basis along each local axis) and M the inverse
   * of [S T U] (rows of the local frame). The outside weight is treated as constant.
   */
  jacobianDeterminants(binding: FfdBinding, out = new Float64Array(binding.count)): Float64Array {
    const { l, m, n } = this.lattice;
    const ds = new Float64Array(l + 1);
    const dt = new Float64Array(m + 1);
    const du = new Float64Array(n + 1);
    const rows = [this.frame.sRow, this.frame.tRow, this.frame.uRow];
    const d = this.displacement;
    const dcol = new Float64Array(9);
    const jm = new Float64Array(9);
    for (let v = 0; v < binding.count; v++) {
      const w = binding.influence[v]!;
      const s = clamp01(binding.local[3 * v]!);
      const t = clamp01(binding.local[3 * v + 1]!);
      const u = clamp01(binding.local[3 * v + 2]!);
      basisDerivatives(this.basis, l, s, ds);
      basisDerivatives(this.basis, m, t, dt);
      basisDerivatives(this.basis, n, u, du);
      // D columns: derivative of the displacement along s, t, u (dcol[3 col + axis]).
      dcol.fill(0);
      let c = 0;
      for (let i = 0; i <= l; i++) {
        const bs = binding.weightsS[v * (l + 1) + i]!;
        for (let j = 0; j <= m; j++) {
          const bt = binding.weightsT[v * (m + 1) + j]!;
          for (let k = 0; k <= n; k++, c += 3) {
            const bu = binding.weightsU[v * (n + 1) + k]!;
            const ws = ds[i]! * bt * bu;
            const wt = bs * dt[j]! * bu;
            const wu = bs * bt * du[k]!;
            for (let a = 0; a < 3; a++) {
              dcol[a] = dcol[a]! + ws * d[c + a]!;
              dcol[3 + a] = dcol[3 + a]! + wt * d[c + a]!;
              dcol[6 + a] = dcol[6 + a]! + wu * d[c + a]!;
            }
          }
        }
      }
      // J = I + w sum_col dcol[col] (outer) rows[col]
      jm.fill(0);
      jm[0] = 1;
      jm[4] = 1;
      jm[8] = 1;
      for (let col = 0; col < 3; col++) {
        const row = rows[col]!;
        for (let a = 0; a < 3; a++)
          for (let b = 0; b < 3; b++) jm[a * 3 + b] = jm[a * 3 + b]! + w * dcol[3 * col + a]! * row[b]!;
      }
      out[v] =
        jm[0]! * (jm[4]! * jm[8]! - jm[5]! * jm[7]!) -
        jm[1]! * (jm[3]! * jm[8]! - jm[5]! * jm[6]!) +
        jm[2]! * (jm[3]! * jm[7]! - jm[4]! * jm[6]!);
    }
    return out;
  }
}

function clamp01(x: number): number {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}

/** smoothstep(1 - x) = 1 - 3x^2 + 2x^3 for x in [0, 1], 0 beyond. */
function smoothFalloff(x: number): number {
  if (x >= 1) return 0;
  return 1 - x * x * (3 - 2 * x);
}

/** Solves G y = r for a small symmetric positive semi-definite G by Gaussian elimination with partial pivoting; singular directions get 0. */
function solveSymmetric(g: Float64Array, r: Float64Array, k: number): Float64Array {
  const a = Float64Array.from(g);
  const b = Float64Array.from(r);
  const scale = Math.max(1e-300, ...Array.from(g, Math.abs));
  for (let col = 0; col < k; col++) {
    let pivot = col;
    for (let row = col + 1; row < k; row++)
      if (Math.abs(a[row * k + col]!) > Math.abs(a[pivot * k + col]!)) pivot = row;
    if (pivot !== col) {
      for (let x = 0; x < k; x++) [a[col * k + x], a[pivot * k + x]] = [a[pivot * k + x]!, a[col * k + x]!];
      [b[col], b[pivot]] = [b[pivot]!, b[col]!];
    }
    const p = a[col * k + col]!;
    if (Math.abs(p) <= 1e-14 * scale) continue;
    for (let row = col + 1; row < k; row++) {
      const f = a[row * k + col]! / p;
      for (let x = col; x < k; x++) a[row * k + x] = a[row * k + x]! - f * a[col * k + x]!;
      b[row] = b[row]! - f * b[col]!;
    }
  }
  const y = new Float64Array(k);
  for (let row = k - 1; row >= 0; row--) {
    const p = a[row * k + row]!;
    if (Math.abs(p) <= 1e-14 * scale) continue;
    let sum = b[row]!;
    for (let x = row + 1; x < k; x++) sum -= a[row * k + x]! * y[x]!;
    y[row] = sum / p;
  }
  return y;
}
