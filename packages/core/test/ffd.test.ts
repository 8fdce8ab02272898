import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  applyDeformer,
  bernsteinWeights,
  bsplineWeights,
  cylinderMesh,
  FreeFormDeformation,
  fitLattice,
  type Lattice,
  localCoordinates,
  localFrame,
  vertexNormals,
} from "../src/index.js";

const vec = fc.tuple(
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ min: -10, max: 10, noNaN: true }),
);
/** Random non-degenerate parallelepipeds with random resolutions. */
const latticeArbitrary = fc
  .record({
    origin: vec,
    s: vec,
    t: vec,
    u: vec,
    l: fc.integer({ min: 1, max: 5 }),
    m: fc.integer({ min: 1, max: 5 }),
    n: fc.integer({ min: 1, max: 5 }),
  })
  .filter(({ s, t, u }) => {
    const volume =
      s[0] * (t[1] * u[2] - t[2] * u[1]) -
      s[1] * (t[0] * u[2] - t[2] * u[0]) +
      s[2] * (t[0] * u[1] - t[1] * u[0]);
    return (
      Math.abs(volume) > 0.5 && Math.hypot(...s) > 0.5 && Math.hypot(...t) > 0.5 && Math.hypot(...u) > 0.5
    );
  }) as fc.Arbitrary<Lattice>;

const point = (lattice: Lattice, s: number, t: number, u: number) =>
  [0, 1, 2].map((a) => lattice.origin[a]! + s * lattice.s[a]! + t * lattice.t[a]! + u * lattice.u[a]!);

/** The unit cube [0, 1]^3 as a 1 x 1 x 1 lattice (8 control points). */
const UNIT_CUBE: Lattice = { origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1], l: 1, m: 1, n: 1 };

/** Moves the four control points of a 1 x 1 x 1 lattice's face s = 1 (i = 1) by (dx, dy, dz). */
function moveFarFace(ffd: FreeFormDeformation, dx: number, dy: number, dz: number): void {
  for (const [j, k] of [
    [0, 0],
    [0, 1],
    [1, 0],
    [1, 1],
  ] as const)
    ffd.moveControlPoint(ffd.index(1, j, k), dx, dy, dz);
}

function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}

/** The course's formula, written out literally: sum_i C(l,i)(1-s)^(l-i) s^i [sum_j ... [sum_k ... P_ijk]]. */
function courseFfd(ffd: FreeFormDeformation, s: number, t: number, u: number): number[] {
  const { l, m, n } = ffd.lattice;
  const out = [0, 0, 0];
  for (let i = 0; i <= l; i++) {
    const bi = binomial(l, i) * (1 - s) ** (l - i) * s ** i;
    for (let j = 0; j <= m; j++) {
      const bj = binomial(m, j) * (1 - t) ** (m - j) * t ** j;
      for (let k = 0; k <= n; k++) {
        const bk = binomial(n, k) * (1 - u) ** (n - k) * u ** k;
        const c = ffd.index(i, j, k) * 3;
        for (let a = 0; a < 3; a++) out[a]! += bi * bj * bk * ffd.controlPoints[c + a]!;
      }
    }
  }
  return out;
}

describe("lattice local coordinates (the course's formulas)", () => {
  it("agree with a direct linear solve of X = X0 + sS + tT + uU, corners included", () => {
    fc.assert(
      fc.property(
        latticeArbitrary,
        fc.tuple(
          fc.double({ min: -1, max: 2, noNaN: true }),
          fc.double({ min: -1, max: 2, noNaN: true }),
          fc.double({ min: -1, max: 2, noNaN: true }),
        ),
        (lattice, [s, t, u]) => {
          const frame = localFrame(lattice);
          const [x, y, z] = point(lattice, s, t, u);
          const local = localCoordinates(frame, x!, y!, z!);
          const scale = 1 + Math.abs(s) + Math.abs(t) + Math.abs(u);
          expect(Math.abs(local[0]! - s)).toBeLessThan(1e-9 * scale);
          expect(Math.abs(local[1]! - t)).toBeLessThan(1e-9 * scale);
          expect(Math.abs(local[2]! - u)).toBeLessThan(1e-9 * scale);
          for (const corner of [
            [0, 0, 0],
            [1, 0, 0],
            [0, 1, 1],
            [1, 1, 1],
          ]) {
            const c = point(lattice, corner[0]!, corner[1]!, corner[2]!);
            const lc = localCoordinates(frame, c[0]!, c[1]!, c[2]!);
            for (let a = 0; a < 3; a++) expect(Math.abs(lc[a]! - corner[a]!)).toBeLessThan(1e-9);
          }
        },
      ),
    );
  });

  it("refuses coplanar and zero axes, naming the field", () => {
    const flat: Lattice = { ...UNIT_CUBE, u: [1, 1, 0] };
    expect(() => new FreeFormDeformation(flat)).toThrow(AnimlabInputError);
    expect(() => new FreeFormDeformation(flat)).toThrow(
      /^lattice\.s\/t\/u must be three axes that span space/,
    );
    expect(() => new FreeFormDeformation({ ...flat, u: [0, 0, 0] })).toThrow(/span space/);
    expect(() => new FreeFormDeformation({ ...UNIT_CUBE, l: 0 })).toThrow(
      /^lattice\.l must be an integer in \[1, 64\]; got 0/,
    );
  });
});

describe("free-form deformation", () => {
  it("is the identity for an undeformed lattice, to 1e-12 (random parallelepipeds and sizes, both bases)", () => {
    fc.assert(
      fc.property(
        latticeArbitrary,
        fc.constantFrom("bernstein" as const, "bspline" as const),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 30, maxLength: 30 }),
        (lattice, basis, coords) => {
          const ffd = new FreeFormDeformation(lattice, { basis });
          const positions = new Float64Array(30);
          for (let v = 0; v < 10; v++)
            positions.set(point(lattice, coords[3 * v]!, coords[3 * v + 1]!, coords[3 * v + 2]!), 3 * v);
          const out = ffd.deform(ffd.bind(positions), new Float64Array(30));
          for (let i = 0; i < 30; i++)
            expect(Math.abs(out[i]! - positions[i]!)).toBeLessThanOrEqual(
              1e-12 * (1 + Math.abs(positions[i]!)),
            );
          // ... and the course's sum of Bernstein-weighted control points reproduces X (linear precision).
          if (basis === "bernstein") {
            const direct = courseFfd(ffd, coords[0]!, coords[1]!, coords[2]!);
            for (let a = 0; a < 3; a++)
              expect(Math.abs(direct[a]! - positions[a]!)).toBeLessThan(1e-9 * (1 + Math.abs(positions[a]!)));
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it("equals the course's formula for a deformed lattice (l = 1, m = 2, n = 3, the course's example)", () => {
    const lattice: Lattice = {
      origin: [0, 0, 0],
      s: [2, 0, 0],
      t: [0.3, 3, 0],
      u: [0, 0.4, 4],
      l: 1,
      m: 2,
      n: 3,
    };
    const ffd = new FreeFormDeformation(lattice);
    ffd.moveControlPoint(ffd.index(1, 2, 3), 0.5, -0.25, 1);
    ffd.moveControlPoint(ffd.index(0, 1, 2), -0.3, 0.7, 0.2);
    const stu = [0.2, 0.5, 0.7];
    const x = point(lattice, stu[0]!, stu[1]!, stu[2]!);
    const out = ffd.deform(ffd.bind(x), new Float64Array(3));
    const expected = courseFfd(ffd, stu[0]!, stu[1]!, stu[2]!);
    for (let a = 0; a < 3; a++) expect(Math.abs(out[a]! - expected[a]!)).toBeLessThan(1e-12 * 10);
  });

  it("moves each vertex by exactly B_ijk dP when one control point moves, and the incremental update equals a full evaluation", () => {
    const mesh = cylinderMesh(0.5, 4, 16, 16);
    const lattice = fitLattice(mesh.positions, [2, 3, 2]);
    const ffd = new FreeFormDeformation(lattice);
    const binding = ffd.bind(mesh.positions);
    const before = ffd.deform(binding, new Float64Array(mesh.positions.length));
    const index = ffd.index(1, 2, 0);
    const weights = Array.from({ length: binding.count }, (_, v) => ffd.vertexWeights(binding, v)[index]!);
    const delta = [0.3, -0.2, 0.9];
    ffd.moveControlPoint(index, delta[0]!, delta[1]!, delta[2]!);
    const full = ffd.deform(binding, new Float64Array(mesh.positions.length));
    const incremental = Float64Array.from(before);
    ffd.applyControlPointMove(binding, index, delta[0]!, delta[1]!, delta[2]!, incremental);
    for (let v = 0; v < binding.count; v++) {
      for (let a = 0; a < 3; a++) {
        expect(Math.abs(full[3 * v + a]! - before[3 * v + a]! - weights[v]! * delta[a]!)).toBeLessThan(1e-12);
        expect(Math.abs(incremental[3 * v + a]! - full[3 * v + a]!)).toBeLessThan(1e-12);
      }
    }
  });

  it("deforms points exactly on the faces, and follows the outside policy elsewhere", () => {
    // A point on the face s = 1 computed with rounding (PyGeM#272), and one just outside.
    const onFace = [0.1 + 0.2 + 0.7, 0.5, 0.5];
    const outside = [1.5, 0.5, 0.5];
    const move = (policy: "unchanged" | "clamp" | "falloff") => {
      const ffd = new FreeFormDeformation(UNIT_CUBE, { outside: policy, falloff: 1 });
      moveFarFace(ffd, 0, 0, 0.5);
      return ffd.deform(ffd.bind([...onFace, ...outside]), new Float64Array(6));
    };
    const unchanged = move("unchanged");
    expect(unchanged[2]).toBeCloseTo(1, 12); // the face point moves by 0.5 (s = 1)
    expect(Array.from(unchanged.subarray(3))).toEqual(outside); // Sederberg-Parry: outside unchanged
    expect(move("clamp")[5]).toBeCloseTo(1, 12); // Blender: the boundary's displacement
    const fall = move("falloff")[5]!; // half the falloff distance: smoothstep(0.5) = 0.5
    expect(fall).toBeCloseTo(0.75, 12);
  });

  it("drags a vertex to its target by the smallest control-point change (direct manipulation)", () => {
    const mesh = cylinderMesh(0.5, 4, 12, 12);
    const ffd = new FreeFormDeformation(fitLattice(mesh.positions, [3, 3, 3]));
    const binding = ffd.bind(mesh.positions);
    const vertex = 100;
    const target = [mesh.positions[300]! + 0.4, mesh.positions[301]! - 0.1, mesh.positions[302]! + 0.2];
    const change = ffd.directManipulation(binding, [vertex], [0.4, -0.1, 0.2]);
    const after = ffd.deform(binding, new Float64Array(mesh.positions.length));
    for (let a = 0; a < 3; a++) expect(Math.abs(after[3 * vertex + a]! - target[a]!)).toBeLessThan(1e-12);
    // Minimal norm: dP is proportional to the vertex's weights (B+ = B^T / (B B^T)).
    const weights = ffd.vertexWeights(binding, vertex);
    const ratio = change[0]! / weights[0]!;
    for (let c = 0; c < weights.length; c++)
      expect(Math.abs(change[3 * c]! - ratio * weights[c]!)).toBeLessThan(1e-12);
  });

  it("drags two vertices at once to their targets", () => {
    const mesh = cylinderMesh(0.5, 4, 12, 12);
    const ffd = new FreeFormDeformation(fitLattice(mesh.positions, [2, 4, 2]));
    const binding = ffd.bind(mesh.positions);
    ffd.directManipulation(binding, [5, 140], [0.3, 0, 0, 0, 0.2, -0.1]);
    const after = ffd.deform(binding, new Float64Array(mesh.positions.length));
    expect(Math.abs(after[15]! - (mesh.positions[15]! + 0.3))).toBeLessThan(1e-9);
    expect(Math.abs(after[421]! - (mesh.positions[421]! + 0.2))).toBeLessThan(1e-9);
  });

  it("flags fold-over with the Jacobian determinant", () => {
    const ffd = new FreeFormDeformation(UNIT_CUBE);
    const positions = [0.5, 0.5, 0.5, 0.9, 0.5, 0.5];
    const binding = ffd.bind(positions);
    expect(Array.from(ffd.jacobianDeterminants(binding)).map((d) => Math.round(d * 1e12) / 1e12)).toEqual([
      1, 1,
    ]);
    // Stretching along s doubles volumes: det 2.
    moveFarFace(ffd, 1, 0, 0);
    expect(ffd.jacobianDeterminants(binding)[0]).toBeCloseTo(2, 12);
    // Pushing the far face through the near one folds the lattice: det < 0.
    moveFarFace(ffd, -3, 0, 0);
    expect(ffd.jacobianDeterminants(binding)[0]).toBeLessThan(0);
  });

  it("gives a B-spline lattice local control", () => {
    const lattice: Lattice = { ...UNIT_CUBE, s: [8, 0, 0], l: 8 };
    const far = [7.5, 0.5, 0.5];
    const near = [0.5, 0.5, 0.5];
    for (const [basis, farMoves] of [
      ["bspline", false],
      ["bernstein", true],
    ] as const) {
      const ffd = new FreeFormDeformation(lattice, { basis });
      ffd.moveControlPoint(ffd.index(0, 0, 0), 0, 0, 1);
      const out = ffd.deform(ffd.bind([...near, ...far]), new Float64Array(6));
      expect(out[2]).toBeGreaterThan(0.5);
      expect(Math.abs(out[5]! - 0.5) > 1e-12).toBe(farMoves);
    }
    // Both bases: weights sum to 1.
    const w = new Float64Array(9);
    for (const x of [0, 0.13, 0.5, 0.99, 1]) {
      bsplineWeights(8, x, w);
      expect(Math.abs(w.reduce((a, b) => a + b, 0) - 1)).toBeLessThan(1e-14);
      bernsteinWeights(8, x, w);
      expect(Math.abs(w.reduce((a, b) => a + b, 0) - 1)).toBeLessThan(1e-14);
    }
  });
});

describe("procedural deformers as control-point motion", () => {
  const lattice: Lattice = {
    origin: [-1, 0, -1],
    s: [2, 0, 0],
    t: [0, 6, 0],
    u: [0, 0, 2],
    l: 2,
    m: 5,
    n: 2,
  };
  const ffd = new FreeFormDeformation(lattice);

  it("are the identity at zero amount (twist 0, taper 1, squash 1, bend 0)", () => {
    for (const [type, amount] of [
      ["twist", 0],
      ["taper", 1],
      ["squash", 1],
      ["bend", 0],
    ] as const) {
      const out = applyDeformer(lattice, { type, axis: "t", amount }, ffd.restControlPoints);
      for (let c = 0; c < out.length; c++)
        expect(Math.abs(out[c]! - ffd.restControlPoints[c]!)).toBeLessThan(1e-12);
    }
  });

  it("twist keeps distances to the axis; squash keeps the lattice volume; bend keeps the axis length", () => {
    const twisted = applyDeformer(
      lattice,
      { type: "twist", axis: "t", amount: Math.PI / 2 },
      ffd.restControlPoints,
    );
    for (let c = 0; c < twisted.length; c += 3) {
      const r0 = Math.hypot(ffd.restControlPoints[c]!, ffd.restControlPoints[c + 2]!);
      expect(Math.abs(Math.hypot(twisted[c]!, twisted[c + 2]!) - r0)).toBeLessThan(1e-12);
    }
    const squashed = applyDeformer(
      lattice,
      { type: "squash", axis: "t", amount: 0.5 },
      ffd.restControlPoints,
    );
    const top = ffd.index(2, 5, 2) * 3;
    expect(squashed[top + 1]).toBeCloseTo(3, 12);
    expect(squashed[top]! * squashed[top + 2]!).toBeCloseTo(2, 12); // corner (1, 1) scaled by sqrt(2) across
    const bent = applyDeformer(
      lattice,
      { type: "bend", axis: "t", amount: Math.PI / 2 },
      ffd.restControlPoints,
    );
    // The centre line's end: a quarter circle of radius 6 / (pi / 2).
    const radius = 6 / (Math.PI / 2);
    const end = ffd.index(1, 5, 1) * 3;
    expect(Math.hypot(bent[end]! - 0, bent[end + 1]! - 0) > 0).toBe(true);
    expect(Math.abs(Math.hypot(bent[end]! - radius, bent[end + 1]!) - radius)).toBeLessThan(1e-9);
  });
});

describe("meshes", () => {
  it("recomputes unit normals for a deformed mesh", () => {
    const mesh = cylinderMesh(1, 2, 32, 4);
    const normals = vertexNormals(mesh.positions, mesh.indices);
    // A vertex of a middle ring (ring 2, segment 0, at angle 0) has the radial normal (1, 0, 0).
    expect(Math.abs(normals[3 * 64]! - 1)).toBeLessThan(1e-3);
    expect(Math.abs(normals[3 * 64 + 1]!)).toBeLessThan(1e-6);
    for (let o = 0; o < normals.length; o += 3)
      expect(Math.abs(Math.hypot(normals[o]!, normals[o + 1]!, normals[o + 2]!) - 1)).toBeLessThan(1e-5);
  });

  it("fits a lattice around a mesh with a margin", () => {
    const mesh = cylinderMesh(0.5, 4, 16, 8);
    const lattice = fitLattice(mesh.positions, [2, 4, 2], 0.1);
    expect(lattice.t[1]).toBeCloseTo(4.8, 6);
    expect(lattice.origin[1]).toBeCloseTo(-0.4, 6);
    const ffd = new FreeFormDeformation(lattice);
    expect(Array.from(ffd.bind(mesh.positions).influence).every((w) => w === 1)).toBe(true);
  });
});

describe("animated lattices (FFD scenes)", () => {
  it("hold keyframe states at their times and ease deformers from `from` to `to`", async () => {
    const { LatticeAnimation, parseScene } = await import("../src/index.js");
    const mesh = cylinderMesh(0.5, 4, 8, 8);
    const scene = parseScene({
      version: 1,
      kind: "ffd",
      lattice: { divisions: [1, 2, 1] },
      animation: {
        duration: 2,
        fps: 10,
        timing: "linear",
        keyframes: [
          { time: 0, moves: [] },
          { time: 2, moves: [{ point: [1, 2, 1], offset: [0, 1, 0] }] },
        ],
      },
    });
    if (scene.kind !== "ffd") throw new Error("expected an ffd scene");
    const animation = new LatticeAnimation(scene, mesh.positions);
    const rest = Float64Array.from(animation.ffd.restControlPoints);
    expect(Array.from(animation.setTime(0))).toEqual(Array.from(rest));
    const index = animation.ffd.index(1, 2, 1) * 3;
    expect(animation.setTime(1)[index + 1]! - rest[index + 1]!).toBeCloseTo(0.5, 12);
    expect(animation.setTime(2)[index + 1]! - rest[index + 1]!).toBeCloseTo(1, 12);
    const twisted = parseScene({
      version: 1,
      kind: "ffd",
      animation: { duration: 2, deformers: [{ type: "twist", to: 1 }] },
    });
    if (twisted.kind !== "ffd") throw new Error("expected an ffd scene");
    const twist = new LatticeAnimation(twisted, mesh.positions);
    const atStart = Array.from(twist.setTime(0));
    expect(atStart).toEqual(Array.from(twist.ffd.restControlPoints));
    const atEnd = twist.setTime(2);
    const expected = applyDeformer(
      twist.lattice,
      { type: "twist", axis: "t", amount: 1 },
      twist.ffd.restControlPoints,
    );
    for (let c = 0; c < expected.length; c++) expect(Math.abs(atEnd[c]! - expected[c]!)).toBeLessThan(1e-12);
  });

  it("reports a keyframe move to a control point the lattice does not have, with its JSON path", async () => {
    const { validateScene } = await import("../src/index.js");
    const issues = validateScene({
      version: 1,
      kind: "ffd",
      lattice: { divisions: [1, 1, 1] },
      animation: { keyframes: [{ time: 0, moves: [{ point: [2, 0, 0], offset: [0, 0, 0] }] }] },
    });
    expect(issues).toEqual([
      {
        path: "animation.keyframes[0].moves[0].point",
        message: "no control point [2, 0, 0] in a 2 x 2 x 2 lattice",
      },
    ]);
  });
});

describe("the 3 x 3 x 3 fast path (power-form Horner evaluation)", () => {
  it("equals the Bernstein sum sum_ijk w b_i b_j b_k dP_ijk to 1e-12", () => {
    fc.assert(
      fc.property(
        latticeArbitrary.map((l) => ({ ...l, l: 2, m: 2, n: 2 })),
        fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 81, maxLength: 81 }),
        fc.array(fc.double({ min: -0.2, max: 1.2, noNaN: true }), { minLength: 30, maxLength: 30 }),
        (lattice, offsets, coords) => {
          const ffd = new FreeFormDeformation(lattice, { outside: "clamp" });
          const points = Float64Array.from(ffd.restControlPoints);
          for (let c = 0; c < 81; c++) points[c] = points[c]! + offsets[c]!;
          ffd.setControlPoints(points);
          const positions = new Float64Array(30);
          for (let v = 0; v < 10; v++)
            positions.set(point(lattice, coords[3 * v]!, coords[3 * v + 1]!, coords[3 * v + 2]!), 3 * v);
          const binding = ffd.bind(positions);
          const fast = ffd.deform(binding, new Float64Array(30));
          for (let v = 0; v < 10; v++) {
            const weights = ffd.vertexWeights(binding, v);
            for (let a = 0; a < 3; a++) {
              let sum = positions[3 * v + a]!;
              for (let c = 0; c < 27; c++)
                sum += weights[c]! * (points[3 * c + a]! - ffd.restControlPoints[3 * c + a]!);
              expect(Math.abs(fast[3 * v + a]! - sum)).toBeLessThanOrEqual(1e-12 * (1 + Math.abs(sum)));
            }
          }
        },
      ),
      { numRuns: 200 },
    );
  });
});
