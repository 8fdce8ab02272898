import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  buildPathCurve,
  type CircleShape,
  PathDrawingBuilder,
  type PathScene,
  parseSceneOfKind,
  pathSceneDrawing,
  type ViewTransform,
} from "../src/index.js";

/** A parsed path scene (core's defaults for everything not given). */
function pathScene(path: Record<string, unknown>, display: Record<string, unknown> = {}): PathScene {
  return parseSceneOfKind({ version: 1, kind: "path", path, display }, "path");
}

/** The scene with point `index` moved to `point` (every other object kept, as the studio's edit does). */
function moved(scene: PathScene, index: number, point: number[]): PathScene {
  const points = scene.path.points.map((p, i) => (i === index ? point : p));
  return { ...scene, path: { ...scene.path, points } };
}

const VIEW: ViewTransform = { scale: 1.5, offsetX: 40, offsetY: 520 };

const coordinate = fc.double({ min: -200, max: 200, noNaN: true, noDefaultInfinity: true });

const curveSpec = fc.oneof(
  fc.record({ type: fc.constant("cardinal"), tension: fc.double({ min: 0, max: 1, noNaN: true }) }),
  fc.record({ type: fc.constant("catmull-rom"), alpha: fc.constantFrom(0, 0.5, 1) }),
  fc.record({
    type: fc.constant("kochanek-bartels"),
    tension: fc.double({ min: -1, max: 1, noNaN: true }),
    continuity: fc.double({ min: -1, max: 1, noNaN: true }),
    bias: fc.double({ min: -1, max: 1, noNaN: true }),
  }),
);

/** One step of an editing session: a point moved, the selection or the highlight changed, or nothing. */
const step = fc.oneof(
  fc.record({ kind: fc.constant("move"), at: fc.nat(), x: coordinate, y: coordinate }),
  fc.record({ kind: fc.constant("select"), at: fc.option(fc.nat(), { nil: undefined }) }),
  fc.record({ kind: fc.constant("highlight"), at: fc.option(fc.nat(), { nil: undefined }) }),
  fc.record({ kind: fc.constant("same") }),
);

describe("PathDrawingBuilder", () => {
  it("draws what pathSceneDrawing draws, value for value, after any sequence of moves, selections and highlights, with or without the curve given", () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate), { minLength: 2, maxLength: 12 }),
        curveSpec,
        fc.boolean(),
        fc.integer({ min: 1, max: 6 }),
        fc.integer({ min: 1, max: 8 }),
        fc.record({
          showSamples: fc.boolean(),
          showTangents: fc.boolean(),
          showLabels: fc.boolean(),
          showControlPolygon: fc.boolean(),
          showControlPoints: fc.boolean(),
        }),
        fc.array(step, { maxLength: 12 }),
        fc.boolean(),
        (points, curve, closed, grain, steps, display, session, given) => {
          const count = closed ? Math.max(3, points.length) : points.length;
          const list = Array.from({ length: count }, (_, i) => [...points[i % points.length]!]);
          // A closed path needs 3 distinct points; a repeated one is moved off by its index.
          for (let i = points.length; i < count; i++) list[i] = [list[i]![0]! + i, list[i]![1]! - 2 * i];
          let scene = pathScene({ points: list, curve, closed, grain }, display);
          const builder = new PathDrawingBuilder();
          let selectedPoint: number | undefined;
          let highlightSegment: number | undefined;
          const check = () => {
            const options = {
              view: VIEW,
              stepsPerSegment: steps,
              ...(selectedPoint !== undefined ? { selectedPoint } : {}),
              ...(highlightSegment !== undefined ? { highlightSegment } : {}),
            };
            const curve = given ? buildPathCurve(scene.path) : undefined;
            expect(builder.draw(scene, options, curve)).toStrictEqual(pathSceneDrawing(scene, options));
          };
          check();
          for (const change of session) {
            if (change.kind === "move") scene = moved(scene, change.at % count, [change.x, change.y]);
            else if (change.kind === "select")
              selectedPoint = change.at === undefined ? undefined : change.at % count;
            else if (change.kind === "highlight")
              highlightSegment = change.at === undefined ? undefined : change.at % count;
            check();
          }
        },
      ),
      { numRuns: 150 },
    );
  });

  it("draws a 3D path in its orthographic view, and compared tensions or a fitted view, as pathSceneDrawing", () => {
    const spiral = Array.from({ length: 9 }, (_, i) => [Math.cos(i) * 50, i * 10, Math.sin(i) * 50]);
    let scene = pathScene({ points: spiral, dimension: 3 }, { view: { azimuth: 30, elevation: 20 } });
    const builder = new PathDrawingBuilder();
    expect(builder.draw(scene, { view: VIEW })).toStrictEqual(pathSceneDrawing(scene, { view: VIEW }));
    scene = moved(scene, 4, [1, 2, 3]);
    expect(builder.draw(scene, { view: VIEW })).toStrictEqual(pathSceneDrawing(scene, { view: VIEW }));
    const compared = pathScene(
      { points: spiral.map(([x, y]) => [x!, y!]) },
      { compareTensions: [0, 0.5, 1] },
    );
    const options = { view: VIEW, currentOnTop: true };
    expect(builder.draw(compared, options)).toStrictEqual(pathSceneDrawing(compared, options));
    expect(builder.draw(compared)).toStrictEqual(pathSceneDrawing(compared));
    const other = moved(compared, 2, [5, 5]);
    expect(builder.draw(other, { view: VIEW })).toStrictEqual(pathSceneDrawing(other, { view: VIEW }));
  });

  it("keeps the last drawing's shape objects where nothing moved: a moved point of a Cardinal path redraws 4 segments", () => {
    const points = Array.from({ length: 40 }, (_, i) => [i * 20, (i % 2) * 30]);
    const grain = 10;
    const scene = pathScene({ points, grain, curve: { type: "cardinal", tension: 0.5 } });
    const builder = new PathDrawingBuilder();
    const before = builder.draw(scene, { view: VIEW, selectedPoint: 20 });
    const after = builder.draw(moved(scene, 20, [400, 100]), { view: VIEW, selectedPoint: 20 });
    const samples = (shapes: typeof before.shapes) =>
      shapes.filter((shape): shape is CircleShape => shape.role === "sample");
    const kept = samples(after.shapes).map((shape, i) => shape === samples(before.shapes)[i]);
    // Point 20 enters segments 18 (as P(i+2)), 19, 20 and 21 (as P(i-1)): their grain points are new.
    const renewed = kept.flatMap((same, i) => (same ? [] : [Math.floor(i / grain)]));
    expect([...new Set(renewed)]).toEqual([18, 19, 20, 21]);
    expect(renewed).toHaveLength(4 * grain);
    const controls = (shapes: typeof before.shapes) =>
      shapes.filter((shape) => shape.role === "control-point");
    const keptControls = controls(after.shapes).map((shape, i) => shape === controls(before.shapes)[i]);
    expect(keptControls.flatMap((same, i) => (same ? [] : [i]))).toEqual([20]);
    // The old drawing is left as it was.
    expect(before).toStrictEqual(pathSceneDrawing(scene, { view: VIEW, selectedPoint: 20 }));
  });
});
