/**
 * An SVG elliptical arc as cubic Béziers.
 *
 * The endpoint form (x1, y1) → (x2, y2) with radii rx, ry, x-axis rotation φ (degrees) and the
 * large-arc and sweep flags is converted to the centre form (c, θ1, Δθ) by SVG 2, Appendix B.2.4
 * ("Conversion from endpoint to center parameterization", equations B.2.5.1–B.2.5.6), radii
 * out of range corrected by B.2.5 (zero radius: a straight line; too small: scaled up by √Λ,
 * Λ = x1'²/rx² + y1'²/ry²; negative: their absolute value). The sweep is split into the fewest
 * equal pieces of at most 90°, and each piece of the unit circle from α to β = α + δ is the cubic
 *
 *   P0 = (cos α, sin α), P1 = P0 + k (−sin α, cos α), P2 = P3 − k (−sin β, cos β), P3 = (cos β, sin β),
 *   k = 4/3 tan(δ / 4)
 *
 * (the standard approximation, radial error below 2.7e-4 of the radius for δ = 90°: Riškus,
 * "Approximation of a cubic Bézier curve by circular arcs and vice versa", 2006), mapped onto the
 * ellipse by (u, v) → c + R(φ) (rx u, ry v). The last end point is (x2, y2) exactly.
 */
export function arcToCubics(
  x1: number,
  y1: number,
  rxIn: number,
  ryIn: number,
  phiDegrees: number,
  largeArc: number,
  sweep: number,
  x2: number,
  y2: number,
): number[][] {
  // B.2.5: identical end points draw nothing; a zero radius draws a line.
  if (x1 === x2 && y1 === y2) return [];
  let rx = Math.abs(rxIn);
  let ry = Math.abs(ryIn);
  if (rx === 0 || ry === 0) return [[x2, y2]];
  const phi = (((phiDegrees % 360) + 360) % 360) * (Math.PI / 180);
  const cos = Math.cos(phi);
  const sin = Math.sin(phi);
  // B.2.5.1: the start point in the ellipse's axes, relative to the chord's midpoint.
  const hx = (x1 - x2) / 2;
  const hy = (y1 - y2) / 2;
  const x1p = cos * hx + sin * hy;
  const y1p = -sin * hx + cos * hy;
  // B.2.5 step 3: radii too small to reach are scaled up.
  const lambda = (x1p * x1p) / (rx * rx) + (y1p * y1p) / (ry * ry);
  if (lambda > 1) {
    const s = Math.sqrt(lambda);
    rx *= s;
    ry *= s;
  }
  // B.2.5.2: the centre in the ellipse's axes.
  const rx2 = rx * rx;
  const ry2 = ry * ry;
  const denominator = rx2 * y1p * y1p + ry2 * x1p * x1p;
  const radicand = Math.max(0, (rx2 * ry2 - denominator) / denominator);
  const coefficient = (largeArc !== sweep ? 1 : -1) * Math.sqrt(radicand);
  const cxp = (coefficient * rx * y1p) / ry;
  const cyp = (-coefficient * ry * x1p) / rx;
  // B.2.5.3: the centre.
  const cx = cos * cxp - sin * cyp + (x1 + x2) / 2;
  const cy = sin * cxp + cos * cyp + (y1 + y2) / 2;
  // B.2.5.5–6: start angle and sweep, Δθ in (−2π, 2π) with the sweep flag's sign.
  const ux = (x1p - cxp) / rx;
  const uy = (y1p - cyp) / ry;
  const vx = (-x1p - cxp) / rx;
  const vy = (-y1p - cyp) / ry;
  const theta1 = Math.atan2(uy, ux);
  let delta = Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  if (sweep === 0 && delta > 0) delta -= 2 * Math.PI;
  else if (sweep === 1 && delta < 0) delta += 2 * Math.PI;
  // At most 90° per piece; the 1e-9 keeps an exact quarter in one piece despite rounding.
  const pieces = Math.max(1, Math.ceil(Math.abs(delta) / (Math.PI / 2) - 1e-9));
  const step = delta / pieces;
  const k = (4 / 3) * Math.tan(step / 4);
  const map = (u: number, v: number): [number, number] => [
    cx + cos * rx * u - sin * ry * v,
    cy + sin * rx * u + cos * ry * v,
  ];
  const out: number[][] = [];
  for (let i = 0; i < pieces; i++) {
    const alpha = theta1 + i * step;
    const beta = alpha + step;
    const [ca, sa, cb, sb] = [Math.cos(alpha), Math.sin(alpha), Math.cos(beta), Math.sin(beta)];
    const p1 = map(ca - k * sa, sa + k * ca);
    const p2 = map(cb + k * sb, sb - k * cb);
    const p3 = i === pieces - 1 ? [x2, y2] : map(cb, sb);
    out.push([...p1, ...p2, ...p3]);
  }
  return out;
}
