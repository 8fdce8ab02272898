import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  applyDeformer,
  controlPointsBeforeDeformers,
  cylinderMesh,
  deformersAt,
  fitLattice,
  initialControlPoints,
  LatticeAnimation,
  parseSceneOfKind,
} from "../src/index.js";

const mesh = cylinderMesh(0.5, 4, 12, 12);
const lattice = fitLattice(mesh.positions, [2, 4, 2], 0.05);
const size = Math.hypot(...[0, 1, 2].map((a) => lattice.s[a]! + lattice.t[a]! + lattice.u[a]!));

function chain(points: Float64Array, deformers: ReturnType<typeof deformersAt>): Float64Array {
  let current: Float64Array = Float64Array.from(points);
  for (const deformer of deformers) current = applyDeformer(lattice, deformer, current);
  return current;
}

const scene = parseSceneOfKind(
  {
    version: 1,
    kind: "ffd",
    mesh: { type: "builtin", name: "cylinder", resolution: 12 },
    lattice: { divisions: [2, 4, 2] },
    animation: {
      duration: 4,
      deformers: [
        { type: "twist", axis: "t", from: 0, to: Math.PI },
        { type: "bend", axis: "t", from: 0, to: 1 },
        { type: "taper", axis: "t", from: 1, to: 0.6 },
      ],
    },
  },
  "ffd",
);

describe("deformers before the drag (controlPointsBeforeDeformers)", () => {
  it("deformersAt gives the amounts LatticeAnimation applies (its control points at t)", () => {
    const animation = new LatticeAnimation(scene, mesh.positions);
    for (const time of [0, 0.7, 2, 3.9, 4, 5]) {
      const expected = Float64Array.from(animation.setTime(time));
      const actual = chain(initialControlPoints(lattice, "bernstein"), deformersAt(scene.animation, time));
      for (let c = 0; c < expected.length; c++)
        expect(Math.abs(actual[c]! - expected[c]!)).toBeLessThan(1e-12);
    }
    const half = deformersAt(scene.animation, 2)[0]!;
    expect(half).toMatchObject({ type: "twist", axis: "t" });
    expect(Math.abs(half.amount - Math.PI / 2)).toBeLessThan(1e-15);
  });

  it("solves D(x) = target for every control point to 1e-12 of the lattice's size (property)", () => {
    const rest = initialControlPoints(lattice, "bernstein");
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 4, noNaN: true }),
        fc.array(fc.double({ min: -0.3, max: 0.3, noNaN: true }), {
          minLength: rest.length,
          maxLength: rest.length,
        }),
        (time, offsets) => {
          const deformers = deformersAt(scene.animation, time);
          const x = rest.map((v, c) => v + offsets[c]!);
          const target = chain(x, deformers);
          const solved = controlPointsBeforeDeformers(lattice, deformers, target, rest);
          const again = chain(solved, deformers);
          for (let c = 0; c < target.length; c++)
            if (Math.abs(again[c]! - target[c]!) > 1e-12 * size) return false;
          // The deformers are one to one here: the solve finds the points themselves.
          for (let c = 0; c < x.length; c++) if (Math.abs(solved[c]! - x[c]!) > 1e-9 * size) return false;
          return true;
        },
      ),
      { numRuns: 30 },
    );
  });

  it("a slight bend (amount just above the identity's 1e-12) is continuous and invertible", () => {
    // Found by the property above: the bend's radius length / amount is then ~4e12, and the
    // former radius - (radius - y) cos form lost 2e-4 of the lattice's size to cancellation,
    // which also made the inverse's Jacobian singular (x no longer moved with the point).
    const rest = initialControlPoints(lattice, "bernstein");
    for (const amount of [1.0000333894311098e-12, 1e-10, 1e-8]) {
      const bent = applyDeformer(lattice, { type: "bend", axis: "t", amount }, rest);
      for (let c = 0; c < rest.length; c++)
        expect(Math.abs(bent[c]! - rest[c]!)).toBeLessThan(10 * amount * size * size);
    }
    const deformers = deformersAt(scene.animation, 0.0000025464862627082513);
    const x = Float64Array.from(rest);
    x[134] = x[134]! - 4.666933506314308e-12;
    const target = chain(x, deformers);
    const solved = controlPointsBeforeDeformers(lattice, deformers, target, rest);
    const again = chain(solved, deformers);
    for (let c = 0; c < target.length; c++)
      expect(Math.abs(again[c]! - target[c]!)).toBeLessThan(1e-12 * size);
  });

  it("without deformers the points are the target; bad sizes and singular points are named", () => {
    const target = Float64Array.from([1, 2, 3, 4, 5, 6]);
    expect(Array.from(controlPointsBeforeDeformers(lattice, [], target, new Float64Array(6)))).toEqual([
      1, 2, 3, 4, 5, 6,
    ]);
    expect(() => controlPointsBeforeDeformers(lattice, [], target, new Float64Array(3))).toThrow(
      AnimlabInputError,
    );
    // A taper to 0 at the far end squeezes its cross-section to a line: no point maps off it.
    const flat = [{ type: "taper" as const, axis: "t" as const, amount: 0 }];
    const top = [lattice.origin[0] + 0.1, lattice.origin[1] + lattice.t[1], lattice.origin[2] + 0.1];
    expect(() => controlPointsBeforeDeformers(lattice, flat, top, top)).toThrow(/controlPoints\[0\]/);
  });
});
