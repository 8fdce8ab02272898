import fc from "fast-check";
import { expect } from "vitest";

/** Asserts |actual - expected| <= tolerance * max(1, |expected|) component-wise. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tolerance = 1e-12): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const a = actual[i]!;
    const e = expected[i]!;
    const bound = tolerance * Math.max(1, Math.abs(e));
    if (!(Math.abs(a - e) <= bound)) {
      throw new Error(`component ${i}: ${a} differs from ${e} by ${Math.abs(a - e)} (> ${bound})`);
    }
  }
}

/** A finite coordinate in a realistic range (scene units). */
export const coordinate = fc.double({ min: -1e4, max: 1e4, noNaN: true, noDefaultInfinity: true });

/** Lists of 2D or 3D points, with deliberate duplicates mixed in. */
export function pointsArbitrary(dim: 2 | 3, minLength = 2, maxLength = 12) {
  const point = fc.array(coordinate, { minLength: dim, maxLength: dim });
  return fc.array(point, { minLength, maxLength }).chain((points) =>
    fc.array(fc.nat({ max: points.length - 1 }), { maxLength: 4 }).map((duplicates) => {
      const out = points.map((p) => [...p]);
      for (const d of duplicates) out.splice(d, 0, [...out[d]!]);
      return out;
    }),
  );
}

export function allFinite(values: ArrayLike<number>): boolean {
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) return false;
  return true;
}
