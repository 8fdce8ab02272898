import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { cardinalSpline, controlTangents, kochanekBartelsSpline, tangentHandles } from "../src/index.js";
import { expectClose, pointsArbitrary } from "./helpers.js";

const POINTS = [
  [40, 120],
  [110, 260],
  [220, 300],
  [300, 180],
  [390, 110],
];

/** τ (P(i+1) − P(i−1)) with the given phantom points, written out from docs/math/cardinal.md §2. */
function expectedCardinal(points: number[][], tau: number, reflect: boolean, closed = false): number[] {
  const n = points.length;
  const dim = points[0]!.length;
  const at = (i: number): number[] => {
    if (closed) return points[((i % n) + n) % n]!;
    if (i < 0) return reflect ? points[0]!.map((v, a) => 2 * v - points[1]![a]!) : points[0]!;
    if (i >= n) return reflect ? points[n - 1]!.map((v, a) => 2 * v - points[n - 2]![a]!) : points[n - 1]!;
    return points[i]!;
  };
  const out: number[] = [];
  for (let i = 0; i < n; i++) for (let a = 0; a < dim; a++) out.push(tau * (at(i + 1)[a]! - at(i - 1)[a]!));
  return out;
}

describe("controlTangents", () => {
  it("are τ (P(i+1) − P(i−1)) of a Cardinal spline, with τ (P1 − P0) at the duplicated ends", () => {
    const { vectors, lengths } = controlTangents(cardinalSpline(POINTS, { tension: 0.5 }));
    expectClose(vectors, expectedCardinal(POINTS, 0.5, false));
    // The first: 0.5 (P1 − P0) = (35, 70); the middle: 0.5 (P3 − P1) = (95, −40).
    expectClose(vectors.subarray(0, 2), [35, 70]);
    expectClose(vectors.subarray(4, 6), [95, -40]);
    expectClose([lengths[2]!], [Math.hypot(95, -40)]);
  });

  it("scale linearly with τ, and vanish at τ = 0", () => {
    fc.assert(
      fc.property(
        pointsArbitrary(2, 2, 9),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (points, tau, reflect) => {
          const curve = cardinalSpline(points, {
            tension: tau,
            endpoints: reflect ? "reflect" : "duplicate",
          });
          const { vectors, lengths } = controlTangents(curve);
          const expected = expectedCardinal(points, tau, reflect);
          const scale = Math.max(1, ...points.flat().map(Math.abs));
          for (let k = 0; k < expected.length; k++) {
            expect(Math.abs(vectors[k]! - expected[k]!)).toBeLessThanOrEqual(1e-12 * scale * 4);
          }
          for (let i = 0; i < points.length; i++) {
            const length = Math.hypot(expected[2 * i]!, expected[2 * i + 1]!);
            expect(Math.abs(lengths[i]! - length)).toBeLessThanOrEqual(1e-12 * scale * 8);
          }
        },
      ),
    );
    const flat = controlTangents(cardinalSpline(POINTS, { tension: 0 }));
    expect(Array.from(flat.lengths)).toEqual([0, 0, 0, 0, 0]);
  });

  it("reflected phantoms double the end tangents: 2τ (P1 − P0)", () => {
    const { vectors } = controlTangents(cardinalSpline(POINTS, { tension: 0.25, endpoints: "reflect" }));
    expectClose(vectors.subarray(0, 2), [0.5 * 70, 0.5 * 140]);
    expectClose(vectors.subarray(8, 10), [0.5 * 90, 0.5 * -70]);
  });

  it("wrap around a closed curve (one tangent per point, 3D)", () => {
    const points = [
      [0, 0, 0],
      [4, 0, 1],
      [4, 3, 2],
      [0, 3, -1],
    ];
    const { vectors, lengths } = controlTangents(cardinalSpline(points, { tension: 0.7, closed: true }));
    expect(lengths.length).toBe(4);
    expectClose(vectors, expectedCardinal(points, 0.7, false, true));
  });

  it("are three times the tangent handles' half-lengths", () => {
    const curve = kochanekBartelsSpline(POINTS, { keys: { tension: 0.1, continuity: 0.4, bias: -0.2 } });
    const { vectors } = controlTangents(curve);
    const handles = tangentHandles(curve);
    for (let i = 0; i < POINTS.length; i++) {
      for (let a = 0; a < 2; a++) {
        expectClose([(3 * (handles[i * 4 + 2 + a]! - handles[i * 4 + a]!)) / 2], [vectors[i * 2 + a]!]);
      }
    }
  });
});
