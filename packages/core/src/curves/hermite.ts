/**
 * Cubic Hermite segment to power form.
 *
 * A cubic with P(0) = p0, P(1) = p1, P'(0) = m0, P'(1) = m1 is
 *   P(u) = (2u^3 - 3u^2 + 1) p0 + (u^3 - 2u^2 + u) m0 + (-2u^3 + 3u^2) p1 + (u^3 - u^2) m1,
 * i.e. [u^3 u^2 u 1] H [p0 p1 m0 m1]^T with the Hermite matrix
 *   H = [[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]]
 * (the course guide, section 2.1; Parent, Computer Animation, appendix B.5.4). Collecting powers:
 *   a = 2 p0 - 2 p1 + m0 + m1,  b = -3 p0 + 3 p1 - 2 m0 - m1,  c = m0,  d = p0.
 *
 * Writes a, b, c, d at `out[offset .. offset + 3]`.
 */
export function hermiteToPowerForm(
  p0: number,
  p1: number,
  m0: number,
  m1: number,
  out: Float64Array,
  offset: number,
): void {
  out[offset] = 2 * p0 - 2 * p1 + m0 + m1;
  out[offset + 1] = -3 * p0 + 3 * p1 - 2 * m0 - m1;
  out[offset + 2] = m0;
  out[offset + 3] = p0;
}
