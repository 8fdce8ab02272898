/**
 * Per-axis basis functions of a free-form deformation: the weights b_0 .. b_d of the d + 1
 * control planes along one lattice axis at the local coordinate x in [0, 1].
 *
 * - `bernstein` (Sederberg and Parry 1986, the course): b_i(x) = C(d, i) (1 - x)^(d - i) x^i.
 *   Global: every control point moves every point inside the lattice.
 * - `bspline` (local control, in the spirit of Blender's lattice): B-splines of degree
 *   p = min(3, d) on a clamped uniform knot vector, so a control point moves only the cells
 *   next to it; for d <= 3 it is the Bernstein basis.
 *
 * Both sum to 1 and reproduce linear functions when the control planes sit at the basis's
 * abscissae (i/d for Bernstein, the Greville abscissae for B-splines: `basisAbscissae`), so an
 * undeformed lattice is the identity.
 */
export type BasisKind = "bernstein" | "bspline";

/** Bernstein weights by the recurrence b_i^d = (1 - x) b_i^(d-1) + x b_(i-1)^(d-1) (de Casteljau), stable for x in [0, 1]. */
export function bernsteinWeights(degree: number, x: number, out: Float64Array, offset = 0): void {
  out[offset] = 1;
  for (let i = 1; i <= degree; i++) out[offset + i] = 0;
  const y = 1 - x;
  for (let d = 1; d <= degree; d++) {
    for (let i = d; i >= 1; i--) out[offset + i] = y * out[offset + i]! + x * out[offset + i - 1]!;
    out[offset] = y * out[offset]!;
  }
}

/** Derivatives d b_i / dx of the Bernstein weights: d (b_(i-1)^(d-1) - b_i^(d-1)). */
export function bernsteinDerivatives(
  degree: number,
  x: number,
  out: Float64Array,
  offset = 0,
  scratch = new Float64Array(degree + 1),
): void {
  if (degree === 0) {
    out[offset] = 0;
    return;
  }
  bernsteinWeights(degree - 1, x, scratch, 0);
  for (let i = 0; i <= degree; i++) {
    const left = i > 0 ? scratch[i - 1]! : 0;
    const right = i < degree ? scratch[i]! : 0;
    out[offset + i] = degree * (left - right);
  }
}

/** The clamped uniform knot vector of a B-spline with `count` control points and degree p. */
export function clampedKnots(count: number, p: number): Float64Array {
  const knots = new Float64Array(count + p + 1);
  const interior = count - p;
  for (let i = 0; i < knots.length; i++) {
    if (i <= p) knots[i] = 0;
    else if (i >= count) knots[i] = 1;
    else knots[i] = (i - p) / interior;
  }
  return knots;
}

/**
 * Where the control planes of an axis sit in the undeformed lattice, as a fraction of the axis:
 * i/d for Bernstein; the Greville abscissae (t_(i+1) + ... + t_(i+p)) / p of the clamped knots for
 * B-splines — with control points there, the B-spline lattice is the identity too.
 */
export function basisAbscissae(kind: BasisKind, d: number): Float64Array {
  const out = new Float64Array(d + 1);
  if (kind === "bernstein") {
    for (let i = 0; i <= d; i++) out[i] = i / d;
    return out;
  }
  const p = Math.min(3, d);
  const knots = clampedKnots(d + 1, p);
  for (let i = 0; i <= d; i++) {
    let sum = 0;
    for (let k = 1; k <= p; k++) sum += knots[i + k]!;
    out[i] = sum / p;
  }
  return out;
}

/** B-spline weights of the d + 1 control planes at x in [0, 1] (Cox-de Boor recursion). */
export function bsplineWeights(d: number, x: number, out: Float64Array, offset = 0): void {
  const p = Math.min(3, d);
  const count = d + 1;
  const knots = clampedKnots(count, p);
  const xc = x <= 0 ? 0 : x >= 1 ? 1 : x;
  // Knot span: the largest s with knots[s] <= x < knots[s + 1] (the last span includes x = 1).
  let span = p;
  while (span < count - 1 && knots[span + 1]! <= xc) span++;
  const n = new Float64Array(p + 1);
  const left = new Float64Array(p + 1);
  const right = new Float64Array(p + 1);
  n[0] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = xc - knots[span + 1 - j]!;
    right[j] = knots[span + j]! - xc;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const temp = n[r]! / (right[r + 1]! + left[j - r]!);
      n[r] = saved + right[r + 1]! * temp;
      saved = left[j - r]! * temp;
    }
    n[j] = saved;
  }
  for (let i = 0; i < count; i++) out[offset + i] = 0;
  for (let r = 0; r <= p; r++) out[offset + span - p + r] = n[r]!;
}

/** Weights of either basis (see BasisKind). */
export function basisWeights(kind: BasisKind, d: number, x: number, out: Float64Array, offset = 0): void {
  if (kind === "bernstein") bernsteinWeights(d, x, out, offset);
  else bsplineWeights(d, x, out, offset);
}

/** d/dx of the weights of either basis (B-splines: N'_(i,p) = p/(t_(i+p) - t_i) N_(i,p-1) - p/(t_(i+p+1) - t_(i+1)) N_(i+1,p-1)). */
export function basisDerivatives(kind: BasisKind, d: number, x: number, out: Float64Array, offset = 0): void {
  if (kind === "bernstein" || d <= 3) {
    bernsteinDerivatives(d, x, out, offset);
    return;
  }
  const p = 3;
  const count = d + 1;
  const knots = clampedKnots(count, p);
  // Degree p - 1 basis functions on the same knots: count + 1 of them.
  const lower = lowerDegreeBasis(knots, p - 1, x);
  for (let i = 0; i < count; i++) {
    const a = knots[i + p]! - knots[i]!;
    const b = knots[i + p + 1]! - knots[i + 1]!;
    out[offset + i] = (a > 0 ? (p / a) * lower[i]! : 0) - (b > 0 ? (p / b) * lower[i + 1]! : 0);
  }
}

/** All B-spline basis functions N_(i,q)(x), i = 0 .. knots.length - q - 2, by Cox-de Boor. */
function lowerDegreeBasis(knots: Float64Array, q: number, x: number): Float64Array {
  const xc = x <= 0 ? 0 : x >= 1 ? 1 : x;
  const m = knots.length - 1;
  let n = new Float64Array(m);
  for (let i = 0; i < m; i++) {
    const last = xc === 1 && knots[i + 1] === 1 && knots[i]! < 1;
    n[i] = (knots[i]! <= xc && xc < knots[i + 1]!) || last ? 1 : 0;
  }
  for (let degree = 1; degree <= q; degree++) {
    const next = new Float64Array(m - degree);
    for (let i = 0; i < m - degree; i++) {
      const a = knots[i + degree]! - knots[i]!;
      const b = knots[i + degree + 1]! - knots[i + 1]!;
      next[i] =
        (a > 0 ? ((xc - knots[i]!) / a) * n[i]! : 0) +
        (b > 0 ? ((knots[i + degree + 1]! - xc) / b) * n[i + 1]! : 0);
    }
    n = next;
  }
  return n;
}
