import type { FfdGlslShape } from "./ffdGlsl.js";

/**
 * The body of `ffdDeform` for a Bernstein lattice written out as straight-line GLSL: no loop,
 * no array, every texel at a constant coordinate. A Bernstein lattice has one span, so nothing
 * depends on the vertex but the weights, and the whole sum can be unrolled at generation time.
 * Measured in SwiftShader (a software WebGL2 that runs the vertex shader on the CPU; it keeps
 * arrays indexed in loops in memory) this is what makes the shader's cost that of its flops.
 *
 * Per axis of degree d, at the clamped coordinate x: de Casteljau's triangle
 * b^j_r = (1 − x) b^(j−1)_r + x b^(j−1)_(r−1) (b^0_0 = 1), the same recurrence as the B-spline
 * routine of ffdGlsl.ts on the knots 0…0 1…1 and as stable, and the derivatives from row d − 1:
 * b'_r = d (b^(d−1)_(r−1) − b^(d−1)_r) (Farin, Curves and Surfaces for CAGD, 5th ed., §5.3).
 * The sum X' = X + w Σ b_a(s) b_b(t) b_e(u) dP_abe is taken along u first for each (a, b):
 * q_ab = Σ_e b_e(u) dP_abe and its u-derivative, then the four vec3 sums of ffdGlsl.ts.
 */
export function bernsteinDeformBody(shape: FfdGlslShape, displacement: string): string {
  const lines: string[] = [];
  const axis = (name: string, x: string, d: number) => {
    // Row j of the triangle in variables name_j_r; the last row is the weights, its
    // predecessor gives the derivatives.
    lines.push(`  float ${name}_0_0 = 1.0;`, `  float ${name}x = ${x}; float ${name}y = 1.0 - ${name}x;`);
    for (let j = 1; j <= d; j++)
      for (let r = 0; r <= j; r++) {
        const terms: string[] = [];
        if (r <= j - 1) terms.push(`${name}y * ${name}_${j - 1}_${r}`);
        if (r >= 1) terms.push(`${name}x * ${name}_${j - 1}_${r - 1}`);
        lines.push(`  float ${name}_${j}_${r} = ${terms.join(" + ")};`);
      }
    for (let r = 0; r <= d; r++) {
      const left = r >= 1 ? `${name}_${d - 1}_${r - 1}` : "0.0";
      const right = r <= d - 1 ? `${name}_${d - 1}_${r}` : "0.0";
      lines.push(`  float d${name}${r} = ${d.toFixed(1)} * (${left} - ${right});`);
    }
  };
  const { l, m, n } = shape;
  axis("ws", "c.x", l);
  axis("wt", "c.y", m);
  axis("wu", "c.z", n);
  const w = (name: string, d: number, r: number) => `${name}_${d}_${r}`;
  lines.push("  if (influence != 0.0) {", "    vec3 q; vec3 dq; vec3 dP;");
  for (let a = 0; a <= l; a++)
    for (let b = 0; b <= m; b++) {
      for (let e = 0; e <= n; e++) {
        lines.push(`    dP = texelFetch(${displacement}, ivec2(${b * (n + 1) + e}, ${a}), 0).xyz;`);
        lines.push(
          e === 0
            ? `    q = ${w("wu", n, e)} * dP; dq = dwu${e} * dP;`
            : `    q += ${w("wu", n, e)} * dP; dq += dwu${e} * dP;`,
        );
      }
      const bs = w("ws", l, a);
      const bt = w("wt", m, b);
      lines.push(
        `    sum += (${bs} * ${bt}) * q; ds += (dws${a} * ${bt}) * q; dt += (${bs} * dwt${b}) * q; du += (${bs} * ${bt}) * dq;`,
      );
    }
  lines.push("  }");
  return lines.join("\n");
}
