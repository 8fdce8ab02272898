/**
 * A faithful TypeScript transcription of the course guide's sample code (CSpline, section
 * 3.1.3), used only as a reference in tests. Its defects are kept on purpose and documented:
 * the segment loop `for (i = 1; i < n - 1; i++)` runs once too often and reads knots[np + 2],
 * one past the padded array (here: undefined -> NaN), and the last control point is never emitted.
 */
export function courseCubicSpline(
  x: number[],
  y: number[],
  grain: number,
  tension: number,
): { x: number; y: number }[] {
  const np0 = x.length;
  const jd: { x: number; y: number }[] = [];
  for (let i = 1; i <= np0; i++) jd[i] = { x: x[i - 1]!, y: y[i - 1]! };
  jd[0] = { x: x[0]!, y: y[0]! };
  jd[np0 + 1] = { x: x[np0 - 1]!, y: y[np0 - 1]! };
  const n = np0 + 2;
  const a1 = tension;
  const m = [-a1, 2 - a1, a1 - 2, a1, 2 * a1, a1 - 3, 3 - 2 * a1, -a1, -a1, 0, a1, 0, 0, 1, 0, 0];
  const matrix = (a: number, b: number, c: number, d: number, alpha: number): number => {
    const p0 = m[0]! * a + m[1]! * b + m[2]! * c + m[3]! * d;
    const p1 = m[4]! * a + m[5]! * b + m[6]! * c + m[7]! * d;
    const p2 = m[8]! * a + m[9]! * b + m[10]! * c + m[11]! * d;
    const p3 = m[12]! * a + m[13]! * b + m[14]! * c + m[15]! * d;
    return p3 + alpha * (p2 + alpha * (p1 + alpha * p0));
  };
  const alpha: number[] = [];
  for (let i = 0; i < grain; i++) alpha[i] = i / grain;
  const out: { x: number; y: number }[] = [];
  let km1 = 0;
  let k0 = 1;
  let k1 = 2;
  let k2 = 3;
  const at = (k: number) => jd[k] ?? { x: Number.NaN, y: Number.NaN };
  for (let i = 1; i < n - 1; i++) {
    for (let j = 0; j < grain; j++) {
      out.push({
        x: matrix(at(km1).x, at(k0).x, at(k1).x, at(k2).x, alpha[j]!),
        y: matrix(at(km1).y, at(k0).y, at(k1).y, at(k2).y, alpha[j]!),
      });
    }
    km1++;
    k0++;
    k1++;
    k2++;
  }
  return out;
}
