import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  ArcLengthParameterization,
  buildPathCurve,
  buildSceneMorph,
  checkArcLength,
  checkFfd,
  checkMorph,
  checkOverlayDrawing,
  checkPath,
  comparePoints,
  cylinderMesh,
  type FfdScene,
  LatticeAnimation,
  localCoordinates,
  localFrame,
  type MorphScene,
  morphFramesFromTable,
  morphFrameTimes,
  type PathScene,
  parseNumberTable,
  parseScene,
  pointsFromRows,
  sampleCurve,
  tensionDiagnosis,
  vectorInbetween,
} from "../src/index.js";
import { REFERENCE } from "./testCurves.js";

function pathScene(tension = 0.5, grain = 10, endpoints: "duplicate" | "reflect" = "duplicate"): PathScene {
  return parseScene({
    version: 1,
    kind: "path",
    path: {
      dimension: 2,
      points: REFERENCE,
      curve: { type: "cardinal", tension },
      grain,
      closed: false,
      endpoints,
    },
  }) as PathScene;
}

function samples(scene: PathScene): Float64Array {
  return sampleCurve(buildPathCurve(scene.path), scene.path.grain).coords;
}

/** The two rectangles of examples/morph-rectangles.json: edge 2 → 3 starts at θ = π exactly. */
function rectangles(method: "vector" | "linear" = "vector"): MorphScene {
  return parseScene({
    version: 1,
    kind: "morph",
    closed: true,
    keyframes: [
      {
        time: 0,
        shape: {
          points: [
            [30, 80],
            [230, 80],
            [230, 180],
            [30, 180],
          ],
        },
      },
      {
        time: 1,
        shape: {
          points: [
            [329.28, 178.04],
            [389.28, 281.96],
            [250.72, 361.96],
            [190.72, 258.04],
          ],
        },
      },
    ],
    morph: { method, inbetweens: 8, correspondence: { mode: "index" } },
  }) as MorphScene;
}

function inbetweens(scene: MorphScene): Float64Array[] {
  const morph = buildSceneMorph(scene);
  return morphFrameTimes(scene)
    .filter((f) => f.keyframe === null)
    .map((f) => Float64Array.from(morph.frameAt(f.time).points));
}

describe("parseNumberTable", () => {
  it("reads whitespace, tabs, CSV and semicolons, skips comments and a header, splits blocks at blank lines", () => {
    const table = parseNumberTable("x,y\n1, 2\n3\t4 // a comment\n\n# frame 2\n5;6\n-nan 1e3\n");
    expect(table.rows).toEqual([
      [1, 2],
      [3, 4],
      [5, 6],
      [Number.NaN, 1000],
    ]);
    expect(table.lines).toEqual([2, 3, 6, 7]);
    expect(table.blockStarts).toEqual([0, 2]);
  });

  it("names the line and the token that is not a number", () => {
    expect(() => parseNumberTable("1 2\n3 banana\n", "out.txt")).toThrow(
      /out.txt line 2 must be numbers .*got "banana"/,
    );
  });

  it("drops a running index column and refuses rows of the wrong width, naming the line", () => {
    expect(
      Array.from(
        pointsFromRows(
          [
            [1, 5, 6],
            [2, 7, 8],
          ],
          2,
        ),
      ),
    ).toEqual([5, 6, 7, 8]);
    expect(() => pointsFromRows([[1, 2], [3]], 2, "a.txt", [4, 9])).toThrow(
      /a.txt line 9 .*2 coordinates per line/,
    );
  });

  it("cuts frames by blank lines or by the shape's point count (or one less)", () => {
    const blocks = morphFramesFromTable(parseNumberTable("1 1\n2 2\n\n3 3\n4 4\n"), 2);
    expect(blocks.map((f) => Array.from(f))).toEqual([
      [1, 1, 2, 2],
      [3, 3, 4, 4],
    ]);
    const short = morphFramesFromTable(parseNumberTable("1 1\n2 2\n3 3\n4 4\n5 5\n6 6\n"), 4);
    expect(short.map((f) => f.length)).toEqual([6, 6]);
  });
});

describe("comparePoints", () => {
  it("finds the first point past the tolerance, a NaN, or the first point only one list has", () => {
    expect(comparePoints([0, 0, 1, 1], [0, 0, 1, 1.5], 2, 0.1)).toEqual({ maxError: 0.5, firstMismatch: 1 });
    expect(comparePoints([0, 0, 1, 1], [Number.NaN, 0, 1, 1], 2, 0.1).firstMismatch).toBe(0);
    expect(comparePoints([0, 0, 1, 1], [0, 0], 2, 0.1)).toEqual({ maxError: 0, firstMismatch: 1 });
  });
});

describe("checkPath", () => {
  it("passes the reference's own points with error 0", () => {
    const scene = pathScene();
    const report = checkPath(scene, samples(scene));
    expect(report.pass).toBe(true);
    expect(report.maxError).toBe(0);
    expect(report.expectedCount).toBe(71);
    expect(report.diagnoses).toEqual([]);
  });

  it("recognises the last point missing", () => {
    const scene = pathScene();
    const got = samples(scene).slice(0, 70 * 2);
    const report = checkPath(scene, got);
    expect(report.pass).toBe(false);
    expect(report.firstMismatch).toMatchObject({
      index: 70,
      label: "point 70 (the last control point)",
      got: null,
      expected: [660, 240],
    });
    expect(report.diagnoses.map((d) => d.code)).toEqual(["last-point-missing"]);
  });

  it("recognises the guide's extra segment read past the points (whatever garbage it holds)", () => {
    const scene = pathScene();
    const ref = samples(scene);
    const got = new Float64Array((70 + 10) * 2);
    got.set(ref.subarray(0, 70 * 2));
    got.set([Number.NaN, 1e300, -4e200, 7], 140);
    const report = checkPath(scene, got);
    expect(report.diagnoses.map((d) => d.code)).toEqual(["read-past-array"]);
    expect(report.diagnoses[0]!.message).toMatch(/knots\[np \+ 2\]/);
  });

  it("recognises reflected phantom points, alone and with the last point missing", () => {
    const scene = pathScene();
    const reflected = samples(pathScene(0.5, 10, "reflect"));
    expect(checkPath(scene, reflected).diagnoses.map((d) => d.code)).toEqual(["phantom-reflected"]);
    expect(checkPath(scene, reflected.slice(0, -2)).diagnoses.map((d) => d.code)).toEqual([
      "phantom-reflected",
      "last-point-missing",
    ]);
  });

  it("fits the student's τ exactly and names the convention (property over τ)", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (tau, theirs) => {
          fc.pre(Math.abs(theirs - tau) > 1e-3);
          const report = checkPath(pathScene(tau), samples(pathScene(theirs)));
          expect(report.pass).toBe(false);
          expect(report.diagnoses.map((d) => d.code)).toEqual(["tension-convention"]);
          const fitted = Number(/τ = ([-\d.e]+), the scene/.exec(report.diagnoses[0]!.message)![1]);
          expect(Math.abs(fitted - theirs)).toBeLessThanOrEqual(1e-5);
        },
      ),
      { numRuns: 40 },
    );
  });

  it("fails at the first point moved past the tolerance and passes one moved within it (property)", () => {
    const scene = pathScene();
    const ref = samples(scene);
    fc.assert(
      fc.property(fc.nat({ max: 70 }), fc.double({ min: 2e-3, max: 50, noNaN: true }), (index, offset) => {
        const moved = Float64Array.from(ref);
        moved[2 * index] = moved[2 * index]! + offset;
        const report = checkPath(scene, moved);
        expect(report.pass).toBe(false);
        expect(report.firstMismatch!.index).toBe(index);
        expect(report.firstMismatch!.error).toBeCloseTo(offset, 9);
        moved[2 * index] = ref[2 * index]! + 5e-4;
        expect(checkPath(scene, moved).pass).toBe(true);
      }),
      { numRuns: 50 },
    );
  });
});

describe("tensionDiagnosis", () => {
  it("names each conversion of τ = 0.3", () => {
    expect(tensionDiagnosis(0.35, 0.3).message).toMatch(/\(1 − τ\)\/2 = 0.35.*other convention's c/);
    expect(tensionDiagnosis(0.4, 0.3).message).toMatch(/1 − 2τ = 0.4: that is c/);
    expect(tensionDiagnosis(0.7, 0.3).message).toMatch(/1 − τ = 0.7: c = 1 − τ is not the conversion/);
    expect(tensionDiagnosis(0.9, 0.3).message).toMatch(/τ = 0.9, the scene's τ is 0.3; check the tension/);
  });
});

describe("checkMorph", () => {
  it("passes the scene's own in-betweens, with a leading start and trailing end keyframe noted", () => {
    const scene = rectangles();
    const frames = inbetweens(scene);
    expect(frames.length).toBe(8);
    expect(checkMorph(scene, frames).pass).toBe(true);
    const keys = scene.keyframes.map((k) => Float64Array.from(k.shape.points.flat()));
    const report = checkMorph(scene, [keys[0]!, ...frames, keys[1]!]);
    expect(report.pass).toBe(true);
    expect(report.notes).toHaveLength(2);
  });

  it("recognises θ not unwrapped: the edge at θ = π turns the long way", () => {
    const scene = rectangles();
    const start = Float64Array.from(scene.keyframes[0]!.shape.points.flat());
    const end = Float64Array.from(scene.keyframes[1]!.shape.points.flat());
    const naive = Array.from({ length: 8 }, (_, j) =>
      vectorInbetween(start, end, true, (j + 1) / 9, "atan2", new Float64Array(8)),
    );
    const report = checkMorph(scene, naive);
    expect(report.pass).toBe(false);
    expect(report.firstMismatch!.label).toBe("frame 1 (t = 0.111111) point 3");
    expect(report.diagnoses.map((d) => d.code)).toEqual(["angle-not-unwrapped"]);
  });

  it("recognises degrees given to cos/sin, t = j/(M + 1) and a missing last point", () => {
    const scene = rectangles();
    const start = Float64Array.from(scene.keyframes[0]!.shape.points.flat());
    const end = Float64Array.from(scene.keyframes[1]!.shape.points.flat());
    const degrees = Array.from({ length: 8 }, (_, j) =>
      vectorInbetween(start, end, true, (j + 1) / 9, "degrees-as-radians", new Float64Array(8)),
    );
    expect(checkMorph(scene, degrees).diagnoses.map((d) => d.code)).toEqual(["degrees-radians"]);
    const morph = buildSceneMorph(scene);
    const late = Array.from({ length: 9 }, (_, j) => Float64Array.from(morph.frameAt((j + 1) / 10).points));
    expect(checkMorph(scene, late).diagnoses.map((d) => d.code)).toEqual(["frame-times"]);
    const short = inbetweens(scene).map((f) => f.slice(0, 6));
    expect(checkMorph(scene, short).diagnoses.map((d) => d.code)).toEqual(["last-point-missing"]);
  });

  it("for the linear method, the times only", () => {
    const scene = rectangles("linear");
    const morph = buildSceneMorph(scene);
    const late = Array.from({ length: 9 }, (_, j) => Float64Array.from(morph.frameAt((j + 1) / 10).points));
    expect(checkMorph(scene, late).diagnoses.map((d) => d.code)).toEqual(["frame-times"]);
  });
});

describe("checkFfd", () => {
  const scene = parseScene({
    version: 1,
    kind: "ffd",
    lattice: { divisions: [2, 2, 3] },
    animation: {
      duration: 2,
      keyframes: [
        {
          time: 2,
          moves: [
            { point: [1, 2, 3], offset: [0.4, -0.2, 0.3] },
            { point: [2, 0, 1], offset: [0, 0.5, 0] },
          ],
        },
      ],
    },
  }) as FfdScene;
  const mesh = cylinderMesh(0.5, 4, 6, 4);
  const rest = mesh.positions;

  function reference(signs: [number, number, number]): Float64Array {
    const animation = new LatticeAnimation(scene, rest);
    animation.setTime(2);
    const binding = animation.ffd.bind(rest);
    const out = new Float64Array(rest.length);
    if (signs.every((s) => s === 1)) {
      animation.ffd.deform(binding, out);
      return out;
    }
    // A student's program with flipped coordinates: the Bernstein sum written out (l, m, n = 2, 2, 3).
    const frame = localFrame(animation.lattice);
    const p = animation.ffd.controlPoints;
    const c = (n: number, k: number): number => [1, n, (n * (n - 1)) / 2, 1][k === n ? 3 : k]!;
    const b = (n: number, k: number, x: number): number => c(n, k) * (1 - x) ** (n - k) * x ** k;
    const stu = [0, 0, 0];
    for (let v = 0; v < rest.length / 3; v++) {
      localCoordinates(frame, rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!, stu);
      const [s, t, u] = [stu[0]! * signs[0], stu[1]! * signs[1], stu[2]! * signs[2]];
      for (let i = 0; i <= 2; i++)
        for (let j = 0; j <= 2; j++)
          for (let k = 0; k <= 3; k++) {
            const w = b(2, i, s) * b(2, j, t) * b(3, k, u);
            const q = 3 * ((i * 3 + j) * 4 + k);
            for (let a = 0; a < 3; a++) out[3 * v + a] = out[3 * v + a]! + w * p[q + a]!;
          }
    }
    return out;
  }

  it("passes core's deformed vertices and a hand-written Bernstein sum of them (within 1e-12)", () => {
    expect(checkFfd(scene, rest, reference([1, 1, 1])).pass).toBe(true);
    const report = checkFfd(scene, rest, reference([1, 1, 1]), { tolerance: 1e-12 });
    expect(report.pass).toBe(true);
  });

  it("names the coordinate whose cross products are in the wrong order", () => {
    const s = checkFfd(scene, rest, reference([-1, 1, 1]));
    expect(s.pass).toBe(false);
    expect(s.diagnoses.map((d) => d.code)).toEqual(["cross-product-order"]);
    expect(s.diagnoses[0]!.message).toMatch(/^s has the wrong sign/);
    expect(checkFfd(scene, rest, reference([1, -1, -1])).diagnoses[0]!.message).toMatch(
      /^t, u have the wrong sign/,
    );
  });

  it("recognises the last vertex missing", () => {
    const got = reference([1, 1, 1]).slice(0, -3);
    const report = checkFfd(scene, rest, got);
    expect(report.diagnoses.map((d) => d.code)).toEqual(["last-point-missing"]);
  });
});

describe("checkArcLength", () => {
  const scene = pathScene();
  const curve = buildPathCurve(scene.path);
  const arc = new ArcLengthParameterization(curve);
  const L = arc.totalLength;
  const table = [0, 0.5, 3.25, 7].map((t) => {
    const where = curve.locate(t, { segment: 0, u: 0 });
    return [t, arc.arcLengthAt(where.segment, where.u)];
  });
  const at = (s: number): number[] => [s, ...arc.pointAtLength(s, [0, 0])];

  it("passes the reference's length, table and points", () => {
    const positions = Array.from({ length: 11 }, (_, k) => at((L * k) / 10));
    const report = checkArcLength(scene.path, { length: L, table, positions });
    expect(report.pass).toBe(true);
    expect(report.expectedCount).toBe(1 + 4 + 11);
  });

  it("recognises points on the curve at the wrong arc length: the bisection stopped too early", () => {
    const positions = Array.from({ length: 11 }, (_, k) => {
      const s = (L * k) / 10;
      const early = at(Math.min(L, s + (k % 3) * 0.8));
      return [s, early[1]!, early[2]!];
    });
    const report = checkArcLength(scene.path, { length: L, table, positions });
    expect(report.pass).toBe(false);
    expect(report.firstMismatch!.label).toBe(`the point at s = ${L / 10}`);
    expect(report.diagnoses.map((d) => d.code)).toEqual(["bisection-early"]);
  });

  it("does not blame the bisection for points off the curve, and reports a wrong length first", () => {
    const positions = [[L / 2, 0, 0]];
    const report = checkArcLength(scene.path, { length: L * 0.99, table: [], positions });
    expect(report.firstMismatch!.label).toBe("the length L");
    expect(report.diagnoses).toEqual([]);
  });
});

describe("checkOverlayDrawing", () => {
  it("draws the reference, the student's points and a ring at the first mismatch, all finite", () => {
    const scene = pathScene();
    const got = samples(scene);
    got[20] = got[20]! + 30;
    const drawing = checkOverlayDrawing(checkPath(scene, got));
    const roles = drawing.shapes.map((s) => s.role);
    expect(roles.filter((r) => r === "sample")).toHaveLength(71);
    expect(roles.filter((r) => r === "control-point")).toHaveLength(71);
    expect(roles.filter((r) => r === "highlight")).toHaveLength(2);
    const text = drawing.shapes
      .filter((s) => s.type === "text")
      .map((s) => (s.type === "text" ? s.text : ""));
    expect(text[0]).toMatch(/^path: FAIL at tolerance 0.001/);
    expect(text[1]).toMatch(/first mismatch: point 10 \(segment 1, u = 0\/10\)/);
    for (const shape of drawing.shapes) {
      if (shape.type === "circle") expect(Number.isFinite(shape.cx) && Number.isFinite(shape.cy)).toBe(true);
    }
  });
});
