import type { BasisKind } from "@animlab/core";
import { bernsteinDeformBody } from "./ffdGlslBernstein.js";

/**
 * The free-form deformation of core (FreeFormDeformation, displacement form) written for a
 * WebGL2 vertex shader (GLSL ES 3.00), one program per lattice shape and basis:
 *
 *   X' = X + w Σ_ijk b_i(s) b_j(t) b_k(u) dP_ijk          (Sederberg and Parry 1986, eq. 1,
 *                                                          in displacement form: dP = P − P0)
 *
 * with the same per-axis bases as core (basis.ts): Bernstein of degree d, or B-splines of degree
 * p = min(3, d) on the clamped uniform knot vector. Both are evaluated by one routine, the
 * Cox–de Boor triangle of The NURBS Book (Piegl and Tiller, 2nd ed., algorithm A2.2): with the
 * knots 0 … 0, 1 … 1 (p = d, one span) it is the Bernstein basis and its recurrence is
 * de Casteljau's, so the Bernstein weights are computed as stably as core's.
 *
 * Inputs per vertex: the rest position X, its local coordinates (s, t, u) before clamping, and the
 * outside weight w (core's FfdBinding.local and .influence: 1 inside, 0 or a falloff outside);
 * the displacements as a float texture of (m + 1)(n + 1) × (l + 1) texels, dP_ijk at
 * (j (n + 1) + k, i). The coordinates are clamped to [0, 1] here, as core's binding clamps them.
 *
 * Normals: the deformation's Jacobian J = dX'/dX = I + w (D_s ⊗ r_s + D_t ⊗ r_t + D_u ⊗ r_u),
 * D_a = Σ (∂b/∂a) dP the displacement's derivative along local axis a, r_a the rows of
 * [S T U]^-1 (core's LocalFrame sRow, tRow, uRow), and a normal n moves to cof(J) n =
 * det(J) J^-T n (normals transform by the inverse transpose; the cofactor form needs no
 * division and keeps the orientation of a folded surface). Along an axis where the coordinate
 * was clamped the deformation does not change, so that axis contributes nothing. The falloff
 * weight's own gradient is left out (as core's jacobianDeterminants does): normals in the falloff
 * band outside the lattice are approximate; positions are exact everywhere.
 */

/** Highest degree per axis (core's schema allows 16 divisions): arrays hold degree + 1 values. */
export const FFD_GLSL_MAX_DEGREE = 16;

/** The lattice shape and basis a program is generated for. */
export interface FfdGlslShape {
  readonly l: number;
  readonly m: number;
  readonly n: number;
  readonly basis: BasisKind;
}

/** Names of the uniforms the generated code declares. */
export const FFD_UNIFORMS = {
  /** sampler2D of the displacements dP (RGBA32F, xyz used). */
  displacement: "ffdDisplacement",
  /** mat3 whose rows are [S T U]^-1's rows (core's sRow, tRow, uRow). */
  localFromWorld: "ffdLocalFromWorld",
} as const;

/** Names of the per-vertex attributes the three.js material patch declares. */
export const FFD_ATTRIBUTES = {
  /** vec3: local coordinates (s, t, u) before clamping. */
  local: "ffdLocal",
  /** float: the outside weight w. */
  influence: "ffdInfluence",
} as const;

/** A program's cache key: one compiled program per lattice shape and basis. */
export function ffdGlslKey(shape: FfdGlslShape): string {
  return `animlab-ffd-${shape.basis}-${shape.l}-${shape.m}-${shape.n}`;
}

function checkDegree(name: string, d: number): void {
  if (!Number.isInteger(d) || d < 1 || d > FFD_GLSL_MAX_DEGREE)
    throw new RangeError(`ffdGlsl: ${name} must be an integer in [1, ${FFD_GLSL_MAX_DEGREE}], got ${d}`);
}

/**
 * GLSL ES 3.00 declarations (uniforms and functions, no attributes) for one lattice shape: call
 * `ffdDeform(rest, local, influence, normal, position, deformedNormal)` in the vertex shader. The
 * normal returned is not normalized (cof(J) n; normalize it where it is used).
 */
export function ffdGlsl(shape: FfdGlslShape): string {
  checkDegree("l", shape.l);
  checkDegree("m", shape.m);
  checkDegree("n", shape.n);
  if (shape.basis !== "bernstein" && shape.basis !== "bspline")
    throw new RangeError(`ffdGlsl: basis must be "bernstein" or "bspline", got ${String(shape.basis)}`);
  const degree = (d: number) => (shape.basis === "bspline" ? Math.min(3, d) : d);
  const axes = [
    { name: "S", d: shape.l },
    { name: "T", d: shape.m },
    { name: "U", d: shape.n },
  ].map((axis) => ({ ...axis, p: degree(axis.d) }));
  const [S, T, U] = axes as [(typeof axes)[0], (typeof axes)[0], (typeof axes)[0]];
  // A Bernstein lattice (one span) is written out as straight-line code (ffdGlslBernstein.ts);
  // a B-spline lattice's span depends on the vertex, so it keeps the per-axis routines and loops.
  const evaluation =
    shape.basis === "bernstein"
      ? `  vec3 sum = vec3(0.0);
  vec3 ds = vec3(0.0);
  vec3 dt = vec3(0.0);
  vec3 du = vec3(0.0);
${bernsteinDeformBody(shape, FFD_UNIFORMS.displacement)}`
      : loopedEvaluation(shape, S, T, U);
  return `// animlab free-form deformation (${ffdGlslKey(shape)}), @animlab/three gpu/ffdGlsl.ts
uniform highp sampler2D ${FFD_UNIFORMS.displacement};
uniform mat3 ${FFD_UNIFORMS.localFromWorld};

// Knot i of the clamped uniform knot vector of count = d + 1 control points and degree p:
// p + 1 zeros, interior knots (i - p) / (count - p), p + 1 ones (core basis.ts clampedKnots).
float ffdKnot(int i, int count, int p) {
  if (i <= p) return 0.0;
  if (i >= count) return 1.0;
  return float(i - p) / float(count - p);
}
${shape.basis === "bernstein" ? "" : axes.map(axisFunction).join("")}
void ffdDeform(vec3 rest, vec3 local, float influence, vec3 normal, out vec3 position, out vec3 deformedNormal) {
  vec3 c = clamp(local, 0.0, 1.0);
  // 1 along an axis the coordinate lies within the lattice, 0 where it was clamped.
  vec3 inside = vec3(equal(c, local));
${evaluation}
  position = rest + influence * sum;
  // J = I + w sum_a D_a (outer) r_a; r_a is row a of localFromWorld (column a of its transpose).
  mat3 rowsT = transpose(${FFD_UNIFORMS.localFromWorld});
  mat3 jac = mat3(1.0) + influence * (
      outerProduct(ds * inside.x, rowsT[0]) + outerProduct(dt * inside.y, rowsT[1]) + outerProduct(du * inside.z, rowsT[2]));
  // cof(J) = det(J) J^-T: its columns are the cross products of J's columns.
  deformedNormal = mat3(cross(jac[1], jac[2]), cross(jac[2], jac[0]), cross(jac[0], jac[1])) * normal;
}
`;
}

/** The B-spline evaluation: per-axis routines (axisFunction), then the sums over the span's texels. */
function loopedEvaluation(shape: FfdGlslShape, S: { p: number }, T: { p: number }, U: { p: number }): string {
  return `  int fs; int ft; int fu;
  float ws[${S.p + 1}]; float wt[${T.p + 1}]; float wu[${U.p + 1}];
  float dws[${S.p + 1}]; float dwt[${T.p + 1}]; float dwu[${U.p + 1}];
  ffdAxisS(c.x, fs, ws, dws);
  ffdAxisT(c.y, ft, wt, dwt);
  ffdAxisU(c.z, fu, wu, dwu);
  vec3 sum = vec3(0.0);
  vec3 ds = vec3(0.0);
  vec3 dt = vec3(0.0);
  vec3 du = vec3(0.0);
  if (influence != 0.0) {
    for (int a = 0; a <= ${S.p}; a++) {
      for (int b = 0; b <= ${T.p}; b++) {
        float bst = ws[a] * wt[b];
        float dst = dws[a] * wt[b];
        float sdt = ws[a] * dwt[b];
        for (int e = 0; e <= ${U.p}; e++) {
          vec3 dP = texelFetch(${FFD_UNIFORMS.displacement}, ivec2((ft + b) * ${shape.n + 1} + fu + e, fs + a), 0).xyz;
          sum += (bst * wu[e]) * dP;
          ds += (dst * wu[e]) * dP;
          dt += (sdt * wu[e]) * dP;
          du += (bst * dwu[e]) * dP;
        }
      }
    }
  }
`;
}

/**
 * One axis's basis: the p + 1 non-zero weights at x in [0, 1] and their derivatives, into
 * w[0..p] and dw[0..p], the weights of control planes first .. first + p. NURBS Book A2.2 (the
 * triangle of Cox–de Boor); the derivative from the degree p − 1 row (NURBS Book eq. 2.7):
 * N'_(i,p) = p N_(i,p−1) / (t_(i+p) − t_i) − p N_(i+1,p−1) / (t_(i+p+1) − t_(i+1)). Written per
 * axis with its degree as a constant, so every loop has constant bounds and every array its
 * exact size: the compiler unrolls them and the arrays become registers (a shared function over
 * arrays of the largest size ran 20–60× slower than the CPU in SwiftShader).
 */
function axisFunction({ name, d, p }: { name: string; d: number; p: number }): string {
  return `
void ffdAxis${name}(float x, out int first, out float w[${p + 1}], out float dw[${p + 1}]) {
  const int count = ${d + 1};
  const int p = ${p};
  const int interior = ${d + 1 - p};
  int span = p + clamp(int(floor(x * float(interior))), 0, interior - 1);
  first = span - p;
  float left[${p + 1}];
  float right[${p + 1}];
  float lower[${p + 1}];
  w[0] = 1.0;
  lower[0] = 1.0;
  for (int j = 1; j <= p; j++) {
    if (j == p) {
      for (int r = 0; r < p; r++) lower[r] = w[r];
    }
    left[j] = x - ffdKnot(span + 1 - j, count, p);
    right[j] = ffdKnot(span + j, count, p) - x;
    float saved = 0.0;
    for (int r = 0; r < j; r++) {
      float temp = w[r] / (right[r + 1] + left[j - r]);
      w[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    w[j] = saved;
  }
  for (int r = 0; r <= p; r++) {
    int i = first + r;
    float a = r >= 1 ? lower[r - 1] / (ffdKnot(i + p, count, p) - ffdKnot(i, count, p)) : 0.0;
    float b = r <= p - 1 ? lower[r] / (ffdKnot(i + p + 1, count, p) - ffdKnot(i + 1, count, p)) : 0.0;
    dw[r] = float(p) * (a - b);
  }
}
`;
}
