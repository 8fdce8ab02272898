import { AnimlabInputError } from "../errors.js";
import type { BasisKind } from "./basis.js";
import { applyControlPointMove, vertexWeights } from "./controlPointMove.js";
import { leastControlPointChange } from "./directManipulation.js";
import { deformDirectSum } from "./evaluators/directSum.js";
import { deformPiecewisePowerForm } from "./evaluators/piecewisePowerForm.js";
import { deformQuadraticPowerForm } from "./evaluators/quadraticPowerForm.js";
import { bindPoints, type FfdBinding, type OutsidePolicy } from "./ffdBinding.js";
import { jacobianDeterminants } from "./jacobian.js";
import {
  controlIndex,
  controlPointCount,
  initialControlPoints,
  type Lattice,
  type LocalFrame,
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
import { PowerSimdBinding, powerSimdAvailable } from "./wasm/powerKernel.js";
import { QuadraticSimdBinding, quadraticSimdAvailable } from "./wasm/quadraticKernel.js";

export type { FfdBinding, OutsidePolicy } from "./ffdBinding.js";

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
   * Evaluate with a WebAssembly SIMD kernel where the engine has it (default true): the 3 x 3 x 3
   * Bernstein lattice (wasm/quadraticKernel.ts) and every lattice in power form
   * (wasm/powerKernel.ts); bit for bit the JavaScript loops' results.
   */
  simd?: boolean;
}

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
  /** Whether the WebAssembly SIMD kernels may run (FfdOptions.simd). */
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
   * What runs the evaluation: `wasm-simd` (the quadratic or power form in WebAssembly SIMD, two
   * vertices per instruction) or `javascript` (also every `direct` evaluation).
   */
  get kernel(): "wasm-simd" | "javascript" {
    if (!this.simd) return "javascript";
    const evaluation = this.evaluation;
    if (evaluation === "quadratic") return quadraticSimdAvailable() ? "wasm-simd" : "javascript";
    if (evaluation === "power") return powerSimdAvailable() ? "wasm-simd" : "javascript";
    return "javascript";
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

  /** Computes the binding of a point set (flat xyz): local coordinates, basis weights, outside weight (ffdBinding.ts). */
  bind(positions: ArrayLike<number>): FfdBinding {
    return bindPoints(this.lattice, this.frame, this.basis, this.outside, this.falloff, positions);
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
        deformQuadraticPowerForm(this.coefficients(), binding, out, first, last);
        break;
      }
      case "power": {
        const table = this.coefficients();
        const simd = this.simd ? PowerSimdBinding.of(binding, this.powerBases!, table.length) : null;
        if (simd) simd.deform(table, out, first, last);
        else deformPiecewisePowerForm(this.powerBases!, table, binding, out, first, last);
        break;
      }
      case "direct":
        deformDirectSum(this.lattice, this.displacement, binding, out, first, last);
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
   * (evaluators/directSum.ts; the reference the power forms are tested against).
   */
  deformDirect<T extends Float32Array | Float64Array>(
    binding: FfdBinding,
    out: T,
    first = 0,
    last = binding.count,
  ): T {
    return deformDirectSum(this.lattice, this.displacement, binding, out, first, last);
  }

  /**
   * After moving control point P_ijk by delta, updates deformed positions in place:
   * X += w b_i(s) b_j(t) b_k(u) delta (controlPointMove.ts). Also apply the move itself with
   * moveControlPoint. `bounds`, if given, is grown by the updated positions in the same pass.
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
    applyControlPointMove(this.lattice, binding, index, dx, dy, dz, positions, bounds);
  }

  /** The weight of every control point for vertex v (w b_i b_j b_k), flat, in control-point order. */
  vertexWeights(
    binding: FfdBinding,
    v: number,
    out = new Float64Array(this.controlPointCount),
  ): Float64Array {
    return vertexWeights(this.lattice, binding, v, out);
  }

  /**
   * Direct manipulation (Hsu, Hughes and Kaufman 1992; directManipulation.ts): moves vertices
   * `vertices` by `deltas` (flat xyz, one per vertex) by the smallest change of the control
   * points, dP = B⁺ dX. Applies the change to the control points and returns it (flat xyz per
   * control point).
   */
  directManipulation(
    binding: FfdBinding,
    vertices: readonly number[],
    deltas: ArrayLike<number>,
  ): Float64Array {
    const change = leastControlPointChange(this.lattice, binding, vertices, deltas);
    for (let p = 0; p < this.controlPointCount; p++)
      this.moveControlPoint(p, change[3 * p]!, change[3 * p + 1]!, change[3 * p + 2]!);
    return change;
  }

  /**
   * The Jacobian determinant det(dX'/dX) at every bound vertex (jacobian.ts): > 0 where the
   * deformation keeps orientation, <= 0 where the mesh folds over.
   */
  jacobianDeterminants(binding: FfdBinding, out = new Float64Array(binding.count)): Float64Array {
    return jacobianDeterminants(this.lattice, this.basis, this.frame, this.displacement, binding, out);
  }
}
