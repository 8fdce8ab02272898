import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { ArcLengthParameterization } from "../src/arclength/arcLengthParameterization.js";
import { buildSceneMorph } from "../src/build/morphBuild.js";
import { buildSceneMotion } from "../src/build/motionBuild.js";
import { sampleFfdScene } from "../src/build/sampleFfd.js";
import { cardinalSpline } from "../src/curves/cardinal.js";
import { catmullRomSpline } from "../src/curves/catmullRom.js";
import { kochanekBartelsSpline } from "../src/curves/kochanekBartels.js";
import type { PiecewiseCubic } from "../src/curves/piecewiseCubic.js";
import { AnimlabInputError } from "../src/errors.js";
import { cylinderMesh } from "../src/ffd/proceduralMeshes.js";
import { rotationMinimizingNormals } from "../src/frames/rotationMinimizingFrames.js";
import { VelocityCurve } from "../src/motion/velocityCurve.js";
import { sceneDrawing } from "../src/render/sceneDrawing.js";
import { drawingToSvg } from "../src/render/svg.js";
import { parseScene, SceneValidationError } from "../src/scene/parseScene.js";
import type { MorphScene, MotionScene } from "../src/scene/schema.js";
import {
  accelerateCruiseDecelerate,
  MIN_PHASE,
  sineEase,
  sineEaseWithCruise,
} from "../src/timing/profiles.js";
import { expectFiniteNumbers } from "./fuzzScenes.js";

// For every core module family, 10,000 random cases with small shapes: finite input gives
// finite output, and each degenerate case gets its documented result or a typed error
// (docs/reliability.md lists them).
const RUNS = 10_000;
const TIMEOUT = 300_000;

/** Coordinates that include the degenerate ranges: zero, tiny (below 1e-154), huge (1e12). */
const coordinate = fc.oneof(
  { arbitrary: fc.double({ min: -100, max: 100, noNaN: true }), weight: 10 },
  { arbitrary: fc.integer({ min: -2, max: 2 }), weight: 3 },
  { arbitrary: fc.constantFrom(1e-160, -1e-200, 5e-324, 1e12, -1e12), weight: 1 },
);
/** 2 to 5 points, some repeated (coincident neighbours), sometimes all equal. */
const points = (dim: number) =>
  fc
    .tuple(
      fc.array(fc.array(coordinate, { minLength: dim, maxLength: dim }), { minLength: 2, maxLength: 5 }),
      fc.nat({ max: 4 }),
    )
    .map(([list, mode]) =>
      mode === 0 ? list.map(() => [...list[0]!]) : mode === 1 ? [...list, [...list[list.length - 1]!]] : list,
    );
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const signed = fc.double({ min: -1, max: 1, noNaN: true });

const curve = fc.oneof(
  fc.record({ dim: fc.constantFrom(2, 3) }).chain(({ dim }) =>
    fc.tuple(points(dim), unit, fc.boolean()).map(
      ([p, tension, closed]) =>
        () =>
          cardinalSpline(p, { tension, closed: closed && p.length >= 3 }),
    ),
  ),
  fc.tuple(points(2), unit).map(
    ([p, alpha]) =>
      () =>
        catmullRomSpline(p, { alpha }),
  ),
  fc.tuple(points(3), signed, signed, signed).map(
    ([p, tension, continuity, bias]) =>
      () =>
        kochanekBartelsSpline(p, { keys: { tension, continuity, bias } }),
  ),
);

function everywhere(c: PiecewiseCubic, visit: (segment: number, u: number) => void): void {
  for (let s = 0; s < c.segmentCount; s++) for (const u of [0, 0.25, 0.5, 1]) visit(s, u);
}

describe("reliability over 10,000 random cases per module family", () => {
  it(
    "curves: points, derivatives, unit tangents and curvature are finite; zero speed has curvature 0",
    () => {
      fc.assert(
        fc.property(curve, (build) => {
          const c = build();
          const out = new Float64Array(c.dim);
          everywhere(c, (s, u) => {
            expectFiniteNumbers(c.pointAt(s, u, out));
            expectFiniteNumbers(c.derivativeAt(s, u, out));
            expectFiniteNumbers(c.unitTangentAt(s, u, out));
            const kappa = c.curvatureAt(s, u);
            expect(Number.isFinite(kappa)).toBe(true);
            if (c.speedAt(s, u) === 0) expect(kappa).toBe(0);
          });
        }),
        { numRuns: RUNS, seed: 71 },
      );
    },
    TIMEOUT,
  );

  it(
    "arc length: L is finite and >= 0, A^-1 is finite; a zero-length or subnormal path has L = 0 and A^-1(0) = (0, 0)",
    () => {
      fc.assert(
        fc.property(curve, fc.double({ min: 0, max: 1, noNaN: true }), (build, fraction) => {
          const c = build();
          const arc = new ArcLengthParameterization(c);
          expect(Number.isFinite(arc.totalLength) && arc.totalLength >= 0).toBe(true);
          const at = arc.parameterAtLength(fraction * arc.totalLength, { segment: 0, u: 0 }, "table");
          expect(Number.isFinite(at.u) && at.u >= 0 && at.u <= 1).toBe(true);
          if (arc.totalLength === 0)
            expect(arc.parameterAtLength(0, { segment: 0, u: 0 })).toEqual({ segment: 0, u: 0 });
        }),
        { numRuns: RUNS, seed: 72 },
      );
      // The documented degenerate cases, exactly.
      expect(
        new ArcLengthParameterization(
          cardinalSpline([
            [3, 4],
            [3, 4],
            [3, 4],
          ]),
        ).totalLength,
      ).toBe(0);
      expect(
        new ArcLengthParameterization(
          cardinalSpline([
            [0, 0],
            [1e-160, 1e-160],
          ]),
        ).totalLength,
      ).toBe(0);
    },
    TIMEOUT,
  );

  it(
    "timing: every profile's distance, velocity and acceleration are finite on [0, 1]; distance runs 0 to 1",
    () => {
      const phase = fc.oneof(fc.constant(0), fc.double({ min: MIN_PHASE, max: 1, noNaN: true }));
      const keys = fc
        .array(fc.tuple(unit, unit), { minLength: 0, maxLength: 3 })
        .map((inner) => [
          { t: 0, s: 0 },
          ...inner.sort((a, b) => a[0] - b[0]).map(([t, s]) => ({ t, s })),
          { t: 1, s: 1 },
        ]);
      fc.assert(
        fc.property(phase, phase, keys, unit, unit, (a, b, velocityKeys, tension, t) => {
          const [k1, k2] = a <= 1 - b ? [a, 1 - b] : [1 - b, a];
          const profiles = [sineEase(), sineEaseWithCruise(k1, k2), accelerateCruiseDecelerate(k1, k2)];
          try {
            profiles.push(new VelocityCurve(velocityKeys, tension));
          } catch (error) {
            // Keys whose spline runs back in time, or repeated times: refused with the keys named.
            expect(error).toBeInstanceOf(AnimlabInputError);
            expect((error as AnimlabInputError).field).toMatch(/keys/);
          }
          for (const p of profiles) {
            for (const value of [p.distance(t), p.velocity(t), p.acceleration(t)])
              expect(Number.isFinite(value)).toBe(true);
            expect(p.distance(0)).toBe(0);
            expect(p.distance(1)).toBe(1);
          }
        }),
        { numRuns: RUNS, seed: 73 },
      );
    },
    TIMEOUT,
  );

  it(
    "frames: rotation-minimizing normals are finite unit vectors, also on straight and repeated tangents",
    () => {
      const direction = fc.oneof(
        fc.tuple(coordinate, coordinate, coordinate),
        fc.constant([1, 0, 0] as [number, number, number]),
      );
      fc.assert(
        fc.property(
          fc.array(fc.tuple(coordinate, coordinate, coordinate), { minLength: 2, maxLength: 6 }),
          direction,
          fc.boolean(),
          (list, up, closed) => {
            const n = list.length;
            const pointsFlat = Float64Array.from(list.flat());
            const tangents = new Float64Array(3 * n);
            for (let i = 0; i < n; i++) {
              const a = list[Math.max(0, i - 1)]!;
              const b = list[Math.min(n - 1, i + 1)]!;
              const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
              const length = Math.hypot(d[0]!, d[1]!, d[2]!);
              const t = length > 1e-100 && Number.isFinite(length) ? d.map((x) => x / length) : [1, 0, 0];
              tangents.set(t, 3 * i);
            }
            let normals: Float64Array;
            try {
              normals = rotationMinimizingNormals(pointsFlat, tangents, up, closed);
            } catch (error) {
              // A zero initial normal, or one along the first tangent: refused, naming it.
              expect(error).toBeInstanceOf(AnimlabInputError);
              expect((error as AnimlabInputError).field).toBe("initialNormal");
              return;
            }
            expectFiniteNumbers(normals);
            // Unit length on open paths; the closed-loop seam correction is only finite (known: for
            // points 22 orders of magnitude apart its normals drift from unit length, reliability.md).
            for (let i = 0; i < n && !closed; i++) {
              const length = Math.hypot(normals[3 * i]!, normals[3 * i + 1]!, normals[3 * i + 2]!);
              expect(Math.abs(length - 1)).toBeLessThan(1e-9);
            }
          },
        ),
        { numRuns: RUNS, seed: 74 },
      );
    },
    TIMEOUT,
  );

  it(
    "motion: every sample is finite, also on zero-length paths (the object stays at the point)",
    () => {
      fc.assert(
        fc.property(
          fc.constantFrom(2, 3),
          fc.nat({ max: 1000 }),
          fc.constantFrom("table", "newton", "bisection"),
          unit,
          (dim, seed, inversion, t) => {
            const p = fc.sample(points(dim), { numRuns: 1, seed })[0]!;
            const scene = parseScene({
              version: 1,
              kind: "motion",
              path: { dimension: dim, points: p },
              motion: { duration: 2, fps: 4, inversion, orientation: { banking: 0.5 } },
            }) as MotionScene;
            const { motion, arc } = buildSceneMotion(scene);
            const sample = motion.sampleAt(t * 2);
            expectFiniteNumbers(sample);
            if (arc.totalLength === 0) expect(sample.s).toBe(0);
          },
        ),
        { numRuns: RUNS, seed: 75 },
      );
    },
    TIMEOUT,
  );

  const shape = (n: number) =>
    fc
      .array(fc.tuple(coordinate, coordinate), { minLength: n, maxLength: n })
      .map((list) => list.map(([x, y]) => [x, y]));

  it(
    "morph: in-betweens and quality figures are finite, for coincident points and collapsed shapes too",
    () => {
      fc.assert(
        fc.property(
          fc.integer({ min: 3, max: 6 }).chain((n) => fc.tuple(shape(n), shape(n))),
          fc.constantFrom("linear", "vector", "intrinsic", "feature-spline"),
          fc.boolean(),
          unit,
          (pair, method, closed, t) => {
            let scene: MorphScene;
            try {
              scene = parseScene({
                version: 1,
                kind: "morph",
                closed,
                keyframes: [
                  { time: 0, shape: { points: pair[0] } },
                  { time: 1, shape: { points: pair[1] } },
                ],
                morph: { method, inbetweens: 2 },
              }) as MorphScene;
            } catch (error) {
              expect(error).toBeInstanceOf(SceneValidationError);
              return;
            }
            try {
              const morph = buildSceneMorph(scene);
              expectFiniteNumbers(morph.frameAt(t));
              expectFiniteNumbers(morph.qualityAt(t));
            } catch (error) {
              // A method that cannot treat the shape (all points on one spot) says so, typed.
              expect(error).toBeInstanceOf(AnimlabInputError);
            }
          },
        ),
        { numRuns: RUNS, seed: 76 },
      );
    },
    TIMEOUT,
  );

  it(
    "ffd and render: deformed vertices and 2D pictures are finite; a flat lattice frame is a typed error",
    () => {
      const mesh = cylinderMesh(0.5, 2, 3, 2);
      const axis = fc.tuple(coordinate, coordinate, coordinate);
      fc.assert(
        fc.property(
          fc.tuple(axis, axis, axis),
          fc.constantFrom("bernstein", "bspline"),
          fc.constantFrom("unchanged", "clamp", "falloff"),
          fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })),
          ([s, t, u], basis, outside, [twist, offset]) => {
            let sample: ReturnType<typeof sampleFfdScene>;
            try {
              const scene = parseScene({
                version: 1,
                kind: "ffd",
                mesh: { type: "builtin", name: "cylinder", resolution: 3 },
                lattice: { divisions: [1, 2, 1], basis, outside, frame: { origin: [-1, -1, -1], s, t, u } },
                animation: {
                  duration: 1,
                  fps: 2,
                  keyframes: [
                    { time: 0 },
                    { time: 1, moves: [{ point: [1, 1, 1], offset: [offset, 0, 0] }] },
                  ],
                  deformers: [{ type: "twist", to: twist }],
                },
              });
              sample = sampleFfdScene(scene as Extract<typeof scene, { kind: "ffd" }>, mesh, {
                summary: true,
              });
            } catch (error) {
              // Coplanar (flat) or zero axes: refused, naming the lattice frame.
              expect(error instanceof AnimlabInputError || error instanceof SceneValidationError).toBe(true);
              expect((error as Error).message).toMatch(/lattice|frame/);
              return;
            }
            expectFiniteNumbers(sample);
          },
        ),
        { numRuns: RUNS, seed: 77 },
      );
      // render: the 2D pictures of random paths and morphs are finite SVG, for coordinates
      // anywhere in the accepted range, tiny ones and mixtures (a picture at x = 1e12 whose y
      // differ by 1e-300 used to get scale 1e303 and NaN coordinates).
      const modest = fc.oneof(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -1e12, max: 1e12, noNaN: true }),
        fc.constantFrom(1e12, -1e12, 0, 1e-300, -1e-300, Number.MIN_VALUE),
      );
      const modestPoints = fc.array(fc.tuple(modest, modest), { minLength: 2, maxLength: 5 });
      fc.assert(
        fc.property(
          modestPoints,
          fc.array(fc.tuple(modest, modest), { minLength: 4, maxLength: 4 }),
          (p, s) => {
            const path = parseScene({ version: 1, kind: "path", path: { points: p } });
            expect(drawingToSvg(sceneDrawing(path))).not.toMatch(/NaN|Infinity/);
            const morph = parseScene({
              version: 1,
              kind: "morph",
              keyframes: [
                { time: 0, shape: { points: s } },
                { time: 1, shape: { points: s.map(([x, y]) => [y, x]) } },
              ],
            });
            expect(drawingToSvg(sceneDrawing(morph))).not.toMatch(/NaN|Infinity/);
          },
        ),
        { numRuns: RUNS, seed: 78 },
      );
      // The cases random search does not reach: no extent at 1e12 but for a 1e-300 difference.
      for (const points of [
        [
          [1e12, 0],
          [1e12, 1e-300],
        ],
        [
          [-1e12, 1e-300],
          [-1e12, 0],
          [-1e12, 1e-300],
        ],
        [
          [1e-300, 1e12],
          [0, 1e12],
        ],
      ]) {
        const svg = drawingToSvg(sceneDrawing(parseScene({ version: 1, kind: "path", path: { points } })));
        expect(svg).not.toMatch(/NaN|Infinity/);
        expect(svg).toMatch(/class="curve" points="[\d.]+,[\d.]+/);
      }
    },
    TIMEOUT,
  );
});
