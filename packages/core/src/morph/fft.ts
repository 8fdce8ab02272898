/**
 * In-place iterative radix-2 fast Fourier transform (Cooley-Tukey, decimation in time, with
 * bit-reversal permutation) on separate real and imaginary arrays whose length is a power of
 * two. `inverse` computes the unscaled inverse (divide by N afterwards). O(N log N).
 */
export function fftInPlace(re: Float64Array, im: Float64Array, inverse: boolean): void {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      let t = re[i]!;
      re[i] = re[j]!;
      re[j] = t;
      t = im[i]!;
      im[i] = im[j]!;
      im[j] = t;
    }
  }
  for (let size = 2; size <= n; size <<= 1) {
    const angle = ((inverse ? 2 : -2) * Math.PI) / size;
    const wRe = Math.cos(angle);
    const wIm = Math.sin(angle);
    const half = size >> 1;
    for (let start = 0; start < n; start += size) {
      let cRe = 1;
      let cIm = 0;
      for (let k = 0; k < half; k++) {
        const a = start + k;
        const b = a + half;
        const tRe = re[b]! * cRe - im[b]! * cIm;
        const tIm = re[b]! * cIm + im[b]! * cRe;
        re[b] = re[a]! - tRe;
        im[b] = im[a]! - tIm;
        re[a] = re[a]! + tRe;
        im[a] = im[a]! + tIm;
        const nextRe = cRe * wRe - cIm * wIm;
        cIm = cRe * wIm + cIm * wRe;
        cRe = nextRe;
      }
    }
  }
}

/**
 * Cyclic cross-correlation of two complex sequences of length n (as flat [x, y] pairs):
 *
 *   c_k = Re sum_i conj(a_i) b_((i + k) mod n) = sum_i (ax_i bx_(i+k) + ay_i by_(i+k)),  k = 0..n-1,
 *
 * in O(n log n): the linear correlation of a with b written twice ([b, b]), by FFTs of a power of
 * two N >= 3n, whose lags 0..n-1 are exactly the cyclic ones.
 */
export function cyclicCorrelation(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const n = a.length / 2;
  let size = 1;
  while (size < 3 * n) size <<= 1;
  const aRe = new Float64Array(size);
  const aIm = new Float64Array(size);
  const bRe = new Float64Array(size);
  const bIm = new Float64Array(size);
  for (let i = 0; i < n; i++) {
    aRe[i] = a[2 * i]!;
    aIm[i] = a[2 * i + 1]!;
    bRe[i] = bRe[i + n] = b[2 * i]!;
    bIm[i] = bIm[i + n] = b[2 * i + 1]!;
  }
  fftInPlace(aRe, aIm, false);
  fftInPlace(bRe, bIm, false);
  // conj(A) * B
  for (let k = 0; k < size; k++) {
    const re = aRe[k]! * bRe[k]! + aIm[k]! * bIm[k]!;
    const im = aRe[k]! * bIm[k]! - aIm[k]! * bRe[k]!;
    aRe[k] = re;
    aIm[k] = im;
  }
  fftInPlace(aRe, aIm, true);
  const out = new Float64Array(n);
  for (let k = 0; k < n; k++) out[k] = aRe[k]! / size;
  return out;
}
