import type { FfdBinding } from "../ffdBinding.js";

/**
 * The 3 x 3 x 3 Bernstein lattice (l = m = n = 2), the common case, evaluated in power form:
 * the displacement field is a polynomial of degree 2 in each of s, t, u whose 27 coefficient
 * vectors are computed once per displacement (powerCoefficients; passed as `c`, the vector of
 * s^a t^b u^c at 3 (9a + 3b + c)), and each vertex is a nested Horner evaluation
 * D = sum_a s^a (sum_b t^b (c_ab0 + u (c_ab1 + u c_ab2))), written out: 78 multiply-adds and no per-vertex weights read (only s, t, u and the outside weight). Equal
 * to the Bernstein sum up to rounding (tested to 1e-12). `deform` runs the same expression in
 * WebAssembly SIMD where it can (wasm/quadraticKernel.ts); this loop is the fallback and the
 * kernel's bit-for-bit reference.
 */
export function deformQuadraticPowerForm<T extends Float32Array | Float64Array>(
  c: Float64Array,
  binding: FfdBinding,
  out: T,
  first: number,
  last: number,
): T {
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
      x000 + u * (x001 + u * x002) + t * (x010 + u * (x011 + u * x012) + t * (x020 + u * (x021 + u * x022)));
    const y0 =
      y000 + u * (y001 + u * y002) + t * (y010 + u * (y011 + u * y012) + t * (y020 + u * (y021 + u * y022)));
    const z0 =
      z000 + u * (z001 + u * z002) + t * (z010 + u * (z011 + u * z012) + t * (z020 + u * (z021 + u * z022)));
    const x1 =
      x100 + u * (x101 + u * x102) + t * (x110 + u * (x111 + u * x112) + t * (x120 + u * (x121 + u * x122)));
    const y1 =
      y100 + u * (y101 + u * y102) + t * (y110 + u * (y111 + u * y112) + t * (y120 + u * (y121 + u * y122)));
    const z1 =
      z100 + u * (z101 + u * z102) + t * (z110 + u * (z111 + u * z112) + t * (z120 + u * (z121 + u * z122)));
    const x2 =
      x200 + u * (x201 + u * x202) + t * (x210 + u * (x211 + u * x212) + t * (x220 + u * (x221 + u * x222)));
    const y2 =
      y200 + u * (y201 + u * y202) + t * (y210 + u * (y211 + u * y212) + t * (y220 + u * (y221 + u * y222)));
    const z2 =
      z200 + u * (z201 + u * z202) + t * (z210 + u * (z211 + u * z212) + t * (z220 + u * (z221 + u * z222)));
    out[o] = rest[o]! + w * (x0 + s * (x1 + s * x2));
    out[o + 1] = rest[o + 1]! + w * (y0 + s * (y1 + s * y2));
    out[o + 2] = rest[o + 2]! + w * (z0 + s * (z1 + s * z2));
  }
  return out;
}
