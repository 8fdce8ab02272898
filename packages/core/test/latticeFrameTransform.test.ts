import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  applyMat3,
  determinantMat3,
  frameLinearMap,
  IDENTITY_MAT3,
  initialControlPoints,
  type LatticeFrame,
  latticeFrameCentre,
  localCoordinates,
  localFrame,
  type Mat3,
  multiplyMat3,
  pointsCentre,
  rotationMat3,
  scaleMat3,
  shearMat3,
  transformLatticeFrame,
  transformPointsAbout,
} from "../src/index.js";

const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
const vec = fc.tuple(coordinate, coordinate, coordinate);
const axis = vec.filter((v) => Math.hypot(...v) > 0.1);
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
const points = fc.array(vec, { minLength: 1, maxLength: 12 }).map((list) => list.flat());
/** A frame whose axes span space well (no nearly flat parallelepipeds). */
const frame = fc.record({ origin: vec, s: axis, t: axis, u: axis }).filter(({ s, t, u }) => {
  const volume = Math.abs(
    s[0] * (t[1] * u[2] - t[2] * u[1]) -
      s[1] * (t[0] * u[2] - t[2] * u[0]) +
      s[2] * (t[0] * u[1] - t[1] * u[0]),
  );
  return volume > 0.05 * Math.hypot(...s) * Math.hypot(...t) * Math.hypot(...u);
}) as fc.Arbitrary<LatticeFrame>;

function distance(p: ArrayLike<number>, o: number, c: ArrayLike<number>): number {
  return Math.hypot(p[o]! - c[0]!, p[o + 1]! - c[1]!, p[o + 2]! - c[2]!);
}

describe("selection transforms about the centre", () => {
  it("a rotation keeps every point's distance to the centre (1e-12 relative) and the centre itself", () => {
    fc.assert(
      fc.property(points, axis, angle, (p, a, theta) => {
        const indices = Array.from({ length: p.length / 3 }, (_, i) => i);
        const centre = pointsCentre(p, indices);
        const out = transformPointsAbout(p, indices, centre, rotationMat3(a, theta));
        for (const i of indices)
          expect(Math.abs(distance(out, 3 * i, centre) - distance(p, 3 * i, centre))).toBeLessThanOrEqual(
            1e-12 * (1 + distance(p, 3 * i, centre)),
          );
        const after = pointsCentre(out, indices);
        for (let k = 0; k < 3; k++) expect(after[k]).toBeCloseTo(centre[k]!, 10);
      }),
    );
  });

  it("scale by 1 and a rotation by 0 give every coordinate back exactly", () => {
    fc.assert(
      fc.property(points, axis, (p, a) => {
        const indices = Array.from({ length: p.length / 3 }, (_, i) => i);
        const centre = pointsCentre(p, indices);
        // Equal numbers (=== : a -0 may come back as 0, the same coordinate).
        const same = (out: Float64Array) => out.length === p.length && out.every((v, i) => v === p[i]);
        expect(same(transformPointsAbout(p, indices, centre, scaleMat3(1, 1, 1)))).toBe(true);
        expect(same(transformPointsAbout(p, indices, centre, rotationMat3(a, 0)))).toBe(true);
        expect(same(transformPointsAbout(p, indices, centre, IDENTITY_MAT3, [0, 0, 0]))).toBe(true);
      }),
    );
  });

  it("a scale by k about the centre multiplies every distance to the centre by |k|", () => {
    fc.assert(
      fc.property(points, fc.double({ min: -4, max: 4, noNaN: true }), (p, k) => {
        const indices = Array.from({ length: p.length / 3 }, (_, i) => i);
        const centre = pointsCentre(p, indices);
        const out = transformPointsAbout(p, indices, centre, scaleMat3(k, k, k));
        for (const i of indices)
          expect(distance(out, 3 * i, centre)).toBeCloseTo(Math.abs(k) * distance(p, 3 * i, centre), 9);
      }),
    );
  });

  it("points outside the selection stay, bit for bit", () => {
    const p = [0, 0, 0, 1, 0, 0, 5, 6, 7];
    const out = transformPointsAbout(
      p,
      [0, 1],
      pointsCentre(p, [0, 1]),
      rotationMat3([0, 0, 1], Math.PI / 2),
    );
    expect(Array.from(out.slice(6))).toEqual([5, 6, 7]);
    // The two points (0,0,0), (1,0,0) turn a quarter about (0.5, 0, 0) and z: to (0.5, -0.5, 0), (0.5, 0.5, 0).
    expect(out[0]).toBeCloseTo(0.5, 15);
    expect(out[1]).toBeCloseTo(-0.5, 15);
    expect(out[3]).toBeCloseTo(0.5, 15);
    expect(out[4]).toBeCloseTo(0.5, 15);
  });

  it("Rodrigues' rotation is orthogonal with determinant 1 and turns x into y about z", () => {
    fc.assert(
      fc.property(axis, angle, (a, theta) => {
        const r = rotationMat3(a, theta);
        const rt = [r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]] as unknown as Mat3;
        for (const [i, v] of multiplyMat3(r, rt).entries()) expect(v).toBeCloseTo(IDENTITY_MAT3[i]!, 12);
        expect(determinantMat3(r)).toBeCloseTo(1, 12);
        // The axis is fixed.
        for (const [i, v] of applyMat3(r, a).entries()) expect(v).toBeCloseTo(a[i]!, 10);
      }),
    );
    const quarter = applyMat3(rotationMat3([0, 0, 2], Math.PI / 2), [1, 0, 0]);
    expect(quarter[0]).toBeCloseTo(0, 15);
    expect(quarter[1]).toBeCloseTo(1, 15);
  });

  it("a shear keeps volume (det 1) and adds factor × the other coordinate", () => {
    const m = shearMat3(0, 1, 0.5);
    expect(determinantMat3(m)).toBe(1);
    expect(applyMat3(m, [1, 2, 3])).toEqual([2, 2, 3]);
    expect(() => shearMat3(1, 1, 2)).toThrow(/other than/);
    expect(() => rotationMat3([0, 0, 0], 1)).toThrow(/non-zero/);
    expect(() => scaleMat3(1, Number.NaN, 1)).toThrow(/finite/);
  });
});

describe("lattice frame transforms", () => {
  it("the control points of a mapped frame are the mapped control points (lattice coordinates kept)", () => {
    fc.assert(
      fc.property(
        frame,
        axis,
        angle,
        vec,
        fc.double({ min: 0.2, max: 3, noNaN: true }),
        (f, a, theta, d, k) => {
          const linear = multiplyMat3(
            rotationMat3(a, theta),
            multiplyMat3(shearMat3(2, 0, 0.3), scaleMat3(k, 1, 1)),
          );
          const centre = latticeFrameCentre(f);
          const lattice = { ...f, l: 2, m: 1, n: 3 };
          const before = initialControlPoints(lattice);
          const moved = transformLatticeFrame(f, centre, linear, d);
          const after = initialControlPoints({ ...moved, l: 2, m: 1, n: 3 });
          const all = Array.from({ length: before.length / 3 }, (_, i) => i);
          const expected = transformPointsAbout(before, all, centre, linear, d);
          const scale = 1 + Math.max(...Array.from(before, Math.abs), ...d.map(Math.abs));
          for (let c = 0; c < after.length; c++)
            expect(Math.abs(after[c]! - expected[c]!)).toBeLessThan(1e-12 * scale * 20);
        },
      ),
    );
  });

  it("frameLinearMap maps S, T, U onto S', T', U' and is the map's own linear part", () => {
    fc.assert(
      fc.property(frame, frame, (from, to) => {
        const l = frameLinearMap(from, to);
        for (const key of ["s", "t", "u"] as const) {
          const image = applyMat3(l, from[key]);
          const size = 1 + Math.hypot(...to[key]) * 50;
          for (const [i, v] of image.entries()) expect(Math.abs(v - to[key][i]!)).toBeLessThan(1e-10 * size);
        }
      }),
    );
    const f: LatticeFrame = { origin: [1, 2, 3], s: [2, 0, 0], t: [0, 3, 0], u: [0, 0, 4] };
    const linear = rotationMat3([1, 1, 0], 0.7);
    const moved = transformLatticeFrame(f, latticeFrameCentre(f), linear);
    for (const [i, v] of frameLinearMap(f, moved).entries()) expect(v).toBeCloseTo(linear[i]!, 14);
    expect(frameLinearMap(f, f)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it("a point keeps its (s, t, u) in the mapped frame", () => {
    fc.assert(
      fc.property(frame, axis, angle, vec, vec, (f, a, theta, d, x) => {
        const linear = multiplyMat3(rotationMat3(a, theta), scaleMat3(1.5, 0.5, 2));
        const centre = latticeFrameCentre(f);
        const before = localCoordinates(localFrame({ ...f, l: 1, m: 1, n: 1 }), ...x);
        const moved = transformLatticeFrame(f, centre, linear, d);
        const y = transformPointsAbout(x, [0], centre, linear, d);
        const after = localCoordinates(localFrame({ ...moved, l: 1, m: 1, n: 1 }), y[0]!, y[1]!, y[2]!);
        for (let k = 0; k < 3; k++) expect(after[k]).toBeCloseTo(before[k]!, 7);
      }),
    );
  });

  it("the centre of the box is X0 + (S + T + U) / 2", () => {
    expect(latticeFrameCentre({ origin: [1, 1, 1], s: [2, 0, 0], t: [0, 4, 0], u: [1, 0, 6] })).toEqual([
      2.5, 3, 4,
    ]);
  });
});
