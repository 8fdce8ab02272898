import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import fc from "fast-check";
import { expect } from "vitest";
import { sampleFfdScene } from "../src/build/sampleFfd.js";
import { sampleScene } from "../src/build/sampleScene.js";
import { AnimlabInputError } from "../src/errors.js";
import { cylinderMesh, planeMesh } from "../src/ffd/proceduralMeshes.js";
import { sceneDrawing } from "../src/render/sceneDrawing.js";
import { drawingToSvg } from "../src/render/svg.js";
import { parseScene, SceneValidationError, validateScene } from "../src/scene/parseScene.js";
import type { Scene } from "../src/scene/schema.js";

/**
 * Shared machinery of the scene fuzz suites: generators of random scenes of each kind, mutations
 * of the shipped examples, and the verdict every case must reach (a clear rejection, or an
 * accepted scene whose sample and picture are finite).
 */

export type Kind = Scene["kind"];
type Json = unknown;

const root = join(__dirname, "../../..");

/** The shipped examples of one kind, as parsed JSON. */
export function examplesOfKind(kind: Kind): Json[] {
  return readdirSync(join(root, "examples"))
    .filter((name) => name.startsWith(`${kind}-`) && name.endsWith(".json"))
    .map((name) => JSON.parse(readFileSync(join(root, "examples", name), "utf8")));
}

// ---------------------------------------------------------------------------------------------
// Mutations of a JSON document.

type Step = string | number;

/** Every node's path (root excluded), in document order. */
function nodePaths(node: Json, prefix: Step[] = [], out: Step[][] = []): Step[][] {
  if (Array.isArray(node)) {
    node.forEach((child, i) => {
      out.push([...prefix, i]);
      nodePaths(child, [...prefix, i], out);
    });
  } else if (node !== null && typeof node === "object") {
    for (const [key, child] of Object.entries(node)) {
      out.push([...prefix, key]);
      nodePaths(child, [...prefix, key], out);
    }
  }
  return out;
}

function getAt(node: Json, path: Step[]): Json {
  let current = node;
  for (const step of path) current = (current as Record<Step, Json>)[step];
  return current;
}

function setAt(root: Json, path: Step[], value: Json | typeof DELETE): void {
  const parent = getAt(root, path.slice(0, -1)) as Record<Step, Json> | Json[];
  const last = path[path.length - 1]!;
  if (value === DELETE) {
    if (Array.isArray(parent)) parent.splice(last as number, 1);
    else delete (parent as Record<Step, Json>)[last];
  } else (parent as Record<Step, Json>)[last] = value;
}

const DELETE = Symbol("delete");

/** Hostile numbers: not finite, huge, negative, tiny, not integers. */
export const HOSTILE_NUMBERS = [
  Number.NaN,
  Number.POSITIVE_INFINITY,
  Number.NEGATIVE_INFINITY,
  1e308,
  -1e308,
  1e9,
  -1,
  -0.5,
  0,
  0.5,
  1.5,
  7,
  1e-320,
  2 ** 53 + 2,
];
const WRONG_TYPES: Json[] = ["x", "", true, null, {}, [], [[]], 42];

export type Mutation =
  | { op: "delete"; at: number }
  | { op: "type"; at: number; value: number }
  | { op: "number"; at: number; value: number }
  | { op: "extra"; at: number }
  | { op: "nest"; at: number }
  | { op: "unwrap"; at: number }
  | { op: "duplicate"; at: number }
  | { op: "empty"; at: number }
  | { op: "collapse"; at: number };

export const mutationArbitrary: fc.Arbitrary<Mutation> = fc.oneof(
  fc.record({ op: fc.constant("delete" as const), at: fc.nat() }),
  fc.record({
    op: fc.constant("type" as const),
    at: fc.nat(),
    value: fc.nat({ max: WRONG_TYPES.length - 1 }),
  }),
  fc.record({
    op: fc.constant("number" as const),
    at: fc.nat(),
    value: fc.nat({ max: HOSTILE_NUMBERS.length - 1 }),
  }),
  fc.record({ op: fc.constant("extra" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("nest" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("unwrap" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("duplicate" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("empty" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("collapse" as const), at: fc.nat() }),
);

/** Applies mutations to a deep copy of `document` (`at` picks a node modulo their count). */
export function mutate(document: Json, mutations: readonly Mutation[]): Json {
  const copy = structuredClone(document);
  for (const mutation of mutations) {
    const all = nodePaths(copy);
    if (all.length === 0) break;
    const numeric = all.filter((p) => typeof getAt(copy, p) === "number");
    const pool = mutation.op === "number" && numeric.length > 0 ? numeric : all;
    const path = pool[mutation.at % pool.length]!;
    const node = getAt(copy, path);
    switch (mutation.op) {
      case "delete":
        setAt(copy, path, DELETE);
        break;
      case "type":
        setAt(copy, path, structuredClone(WRONG_TYPES[mutation.value]));
        break;
      case "number":
        setAt(copy, path, HOSTILE_NUMBERS[mutation.value]!);
        break;
      case "extra":
        if (node !== null && typeof node === "object" && !Array.isArray(node))
          (node as Record<string, Json>).bogusField = 1;
        else {
          const parent = getAt(copy, path.slice(0, -1));
          if (parent !== null && typeof parent === "object" && !Array.isArray(parent))
            (parent as Record<string, Json>).bogusField = "extra";
          else setAt(copy, path, { value: node });
        }
        break;
      case "nest":
        setAt(copy, path, [node]);
        break;
      case "unwrap":
        if (Array.isArray(node)) setAt(copy, path, node[0] ?? null);
        else if (node !== null && typeof node === "object") setAt(copy, path, Object.values(node)[0] ?? null);
        break;
      case "duplicate":
        if (Array.isArray(node) && node.length > 0) node.splice(0, 0, structuredClone(node[node.length - 1]));
        break;
      case "empty":
        setAt(copy, path, Array.isArray(node) ? [] : {});
        break;
      case "collapse":
        // Every element equal to the first: coincident points, identical keys.
        if (Array.isArray(node) && node.length > 0)
          for (let i = 1; i < node.length; i++) node[i] = structuredClone(node[0]);
        break;
    }
  }
  return copy;
}

// ---------------------------------------------------------------------------------------------
// Random scenes from scratch: mostly plausible values, some out of range, some hostile.

const mostly = <T>(good: fc.Arbitrary<T>, bad: fc.Arbitrary<unknown>) =>
  fc.oneof({ arbitrary: good, weight: 9 }, { arbitrary: bad, weight: 1 });
const hostileNumber = fc.constantFrom(...HOSTILE_NUMBERS);
// Per coordinate rarely hostile: a shape has tens of them, and most scenes must get through.
const coordinate = fc.oneof(
  { arbitrary: fc.double({ min: -1000, max: 1000, noNaN: true }), weight: 40 },
  { arbitrary: fc.integer({ min: -5, max: 5 }), weight: 6 },
  { arbitrary: fc.constantFrom(1e-160, -1e-200, 1e-310, 1e11, 1e12), weight: 1 },
  { arbitrary: hostileNumber, weight: 1 },
);
const fraction = mostly(
  fc.double({ min: 0, max: 1, noNaN: true }),
  fc.double({ min: -2, max: 3, noNaN: true }),
);
const signed = mostly(fc.double({ min: -1, max: 1, noNaN: true }), hostileNumber);
const maybe = <T>(arbitrary: fc.Arbitrary<T>) => fc.option(arbitrary, { nil: undefined, freq: 3 });

/** Drops undefined fields (an absent optional field), like JSON does. */
function clean(value: Json): Json {
  if (Array.isArray(value)) return value.map(clean);
  if (value !== null && typeof value === "object") {
    const out: Record<string, Json> = {};
    for (const [k, v] of Object.entries(value)) if (v !== undefined) out[k] = clean(v);
    return out;
  }
  return value;
}

/** Points with deliberate repeats: inserted (the count grows) or overwriting the next (it stays). */
const pointsOf = (dim: number, min: number, max: number, keepCount = false) =>
  fc
    .array(fc.array(coordinate, { minLength: dim, maxLength: dim }), { minLength: min, maxLength: max })
    .chain((points) =>
      fc.array(fc.nat({ max: Math.max(0, points.length - 1) }), { maxLength: 3 }).map((dups) => {
        const out = points.map((p) => [...p]);
        for (const d of dups) {
          if (!out[d]) continue;
          if (!keepCount) out.splice(d, 0, [...out[d]!]);
          else if (d + 1 < out.length) out[d + 1] = [...out[d]!];
        }
        return out;
      }),
    );

const curve = fc.oneof(
  fc.record({ type: fc.constant("cardinal"), tension: maybe(fraction) }),
  fc.record({ type: fc.constant("catmull-rom"), alpha: maybe(fraction) }),
  fc.record({
    type: fc.constant("kochanek-bartels"),
    tension: maybe(signed),
    continuity: maybe(signed),
    bias: maybe(signed),
  }),
);

const path = fc
  .record({ dim: mostly(fc.constantFrom(2, 3), fc.constantFrom(1, 4)), closed: fc.boolean() })
  .chain(({ dim, closed }) =>
    fc.record({
      dimension: fc.constant(dim),
      points: pointsOf(dim as number, 0, 7),
      curve: maybe(curve),
      grain: maybe(mostly(fc.integer({ min: 1, max: 24 }), fc.integer({ min: -2, max: 5000 }))),
      closed: fc.constant(closed),
      endpoints: maybe(fc.constantFrom("duplicate", "reflect")),
    }),
  );

const pathDisplay = fc.record({
  width: maybe(mostly(fc.integer({ min: 16, max: 900 }), fc.integer({ min: -5, max: 20 }))),
  height: maybe(fc.integer({ min: 16, max: 700 })),
  showControlPolygon: maybe(fc.boolean()),
  showTangents: maybe(fc.boolean()),
  compareTensions: maybe(fc.array(fraction, { maxLength: 4 })),
  view: maybe(
    fc.record({
      azimuth: maybe(coordinate),
      elevation: maybe(fc.double({ min: -95, max: 95, noNaN: true })),
    }),
  ),
});

export const randomPathScene = fc
  .record({ version: fc.constant(1), kind: fc.constant("path"), path, display: maybe(pathDisplay) })
  .map(clean);

const profile = fc.oneof(
  fc.record({ type: fc.constant("constant") }),
  fc.record({ type: fc.constant("sine") }),
  fc.record({ type: fc.constant("sine-cruise"), easeIn: maybe(fraction), easeOut: maybe(fraction) }),
  fc.record({
    type: fc.constant("accelerate-cruise-decelerate"),
    accelerateUntil: maybe(fraction),
    decelerateFrom: maybe(fraction),
  }),
  fc.record({
    type: fc.constant("velocity-curve"),
    keys: fc.array(fc.record({ t: fraction, s: fraction }), { minLength: 0, maxLength: 5 }).map((keys) => {
      // Mostly a well-formed time axis (sorted, from 0 to 1); sometimes left as drawn.
      if (keys.length < 2 || keys[0]!.t === 0.5) return keys;
      const sorted = keys.map((k) => ({ ...k })).sort((a, b) => (a.t as number) - (b.t as number));
      sorted[0]!.t = 0;
      sorted[sorted.length - 1]!.t = 1;
      return sorted;
    }),
    tension: maybe(fraction),
  }),
);

export const randomMotionScene = fc
  .record({
    version: fc.constant(1),
    kind: fc.constant("motion"),
    path,
    motion: maybe(
      fc.record({
        duration: maybe(mostly(fc.double({ min: 0.05, max: 8, noNaN: true }), hostileNumber)),
        fps: maybe(mostly(fc.integer({ min: 1, max: 48 }), fc.integer({ min: -1, max: 500 }))),
        profile: maybe(profile),
        distance: maybe(
          fc.record({
            unit: maybe(fc.constantFrom("fraction", "absolute")),
            from: maybe(mostly(fc.double({ min: 0, max: 1, noNaN: true }), hostileNumber)),
            to: maybe(mostly(fc.double({ min: 0, max: 1.2, noNaN: true }), fc.double({ min: 0, max: 1e6 }))),
          }),
        ),
        inversion: maybe(fc.constantFrom("table", "newton", "bisection")),
        orientation: maybe(
          fc.record({
            mode: maybe(fc.constantFrom("rmf", "up")),
            up: maybe(fc.tuple(coordinate, coordinate, coordinate)),
            banking: maybe(fraction),
          }),
        ),
        object: maybe(fc.record({ model: maybe(fc.constantFrom("car", "arrow")), size: maybe(coordinate) })),
      }),
    ),
    display: maybe(fc.record({ markerCount: maybe(fc.integer({ min: 0, max: 60 })) })),
  })
  .map(clean);

const shape = (count: number) =>
  fc.record({
    name: maybe(fc.string({ maxLength: 10 })),
    points: pointsOf(2, count, count, true),
    features: maybe(
      fc.array(mostly(fc.integer({ min: 0, max: count - 1 }), fc.integer({ min: count, max: count + 2 })), {
        maxLength: 3,
      }),
    ),
  });

export const randomMorphScene = fc
  .record({
    count: fc.integer({ min: 3, max: 9 }),
    keys: mostly(fc.integer({ min: 2, max: 4 }), fc.constantFrom(0, 1)),
    sameCount: mostly(fc.constant(true), fc.constant(false)),
    ordered: mostly(fc.constant(true), fc.constant(false)),
  })
  .chain(({ count, keys, sameCount, ordered }) =>
    fc.record({
      version: fc.constant(1),
      kind: fc.constant("morph"),
      closed: maybe(fc.boolean()),
      keyframes: fc
        .array(
          fc.record({
            time: mostly(fc.double({ min: 0, max: 4, noNaN: true }), hostileNumber),
            shape: sameCount ? shape(count) : fc.integer({ min: 2, max: 9 }).chain(shape),
          }),
          { minLength: keys as number, maxLength: keys as number },
        )
        // Mostly increasing times, as an editor writes them.
        .map((frames) => (ordered ? frames.map((f, i) => ({ ...f, time: i })) : frames)),
      morph: maybe(
        fc.record({
          method: maybe(fc.constantFrom("linear", "vector", "intrinsic", "feature-spline")),
          anchor: maybe(fc.oneof(fc.constantFrom("first", "centroid"), fc.integer({ min: 0, max: 10 }))),
          turn: maybe(fc.constantFrom("auto", "flip")),
          timing: maybe(fc.constantFrom("linear", "smooth")),
          inbetweens: maybe(fc.integer({ min: 0, max: 10 })),
          correspondence: maybe(
            fc.record({
              mode: maybe(fc.constantFrom("index", "auto")),
              samples: maybe(fc.integer({ min: 2, max: 40 })),
              hints: maybe(fc.array(fc.tuple(fc.nat({ max: 10 }), fc.nat({ max: 10 })), { maxLength: 2 })),
            }),
          ),
          spline: maybe(
            fc.record({ tension: maybe(fraction), grain: maybe(fc.integer({ min: 1, max: 16 })) }),
          ),
        }),
      ),
    }),
  )
  .map(clean);

const vector3 = fc.tuple(coordinate, coordinate, coordinate);
const smallVector = fc.tuple(
  fc.double({ min: -2, max: 2, noNaN: true }),
  fc.double({ min: -2, max: 2, noNaN: true }),
  fc.double({ min: -2, max: 2, noNaN: true }),
);

export const randomFfdScene = fc
  .record({
    l: fc.integer({ min: 1, max: 4 }),
    m: fc.integer({ min: 1, max: 4 }),
    n: fc.integer({ min: 1, max: 4 }),
  })
  .chain(({ l, m, n }) =>
    fc.record({
      version: fc.constant(1),
      kind: fc.constant("ffd"),
      mesh: maybe(
        fc.record({
          type: fc.constant("builtin"),
          name: fc.constantFrom("cylinder", "plane", "teapot", "bunny"),
          resolution: maybe(fc.integer({ min: 1, max: 8 })),
        }),
      ),
      lattice: maybe(
        fc.record({
          divisions: fc.constant([l, m, n]),
          basis: maybe(fc.constantFrom("bernstein", "bspline")),
          frame: maybe(
            fc.record({
              origin: vector3,
              s: mostly(smallVector, fc.constant([0, 0, 0])),
              t: smallVector,
              u: mostly(smallVector, fc.constant([1, 0, 0])),
            }),
          ),
          outside: maybe(fc.constantFrom("unchanged", "clamp", "falloff")),
          falloff: maybe(mostly(fc.double({ min: 0.01, max: 2, noNaN: true }), hostileNumber)),
        }),
      ),
      animation: maybe(
        fc.record({
          duration: maybe(fc.double({ min: 0.1, max: 2, noNaN: true })),
          fps: maybe(fc.integer({ min: 1, max: 12 })),
          timing: maybe(fc.constantFrom("linear", "smooth")),
          keyframes: maybe(
            fc
              .array(
                fc.record({
                  time: fc.double({ min: 0, max: 3, noNaN: true }),
                  moves: maybe(
                    fc.array(
                      fc.record({
                        point: fc.tuple(fc.nat({ max: l + 1 }), fc.nat({ max: m }), fc.nat({ max: n })),
                        offset: mostly(smallVector, vector3),
                      }),
                      { maxLength: 3 },
                    ),
                  ),
                }),
                { maxLength: 3 },
              )
              .map((keys) => keys.sort((a, b) => a.time - b.time)),
          ),
          deformers: maybe(
            fc.array(
              fc.record({
                type: fc.constantFrom("twist", "taper", "squash", "bend"),
                axis: maybe(fc.constantFrom("s", "t", "u")),
                from: maybe(mostly(fc.double({ min: -4, max: 4, noNaN: true }), hostileNumber)),
                to: mostly(fc.double({ min: -4, max: 4, noNaN: true }), hostileNumber),
              }),
              { maxLength: 2 },
            ),
          ),
        }),
      ),
    }),
  )
  .map(clean);

export const RANDOM_SCENES: Record<Kind, fc.Arbitrary<Json>> = {
  path: randomPathScene,
  motion: randomMotionScene,
  morph: randomMorphScene,
  ffd: randomFfdScene,
};

// ---------------------------------------------------------------------------------------------
// The verdict.

/** Every number in a sample (plain numbers, arrays, typed arrays, nested objects) is finite. */
export function expectFiniteNumbers(value: unknown, where = "sample"): void {
  if (typeof value === "number") {
    if (!Number.isFinite(value)) throw new Error(`${where} is ${value}`);
  } else if (ArrayBuffer.isView(value)) {
    const array = value as unknown as ArrayLike<number>;
    for (let i = 0; i < array.length; i++)
      if (!Number.isFinite(array[i])) throw new Error(`${where}[${i}] is ${array[i]}`);
  } else if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) expectFiniteNumbers(value[i], `${where}[${i}]`);
  } else if (value !== null && typeof value === "object") {
    for (const [key, item] of Object.entries(value)) expectFiniteNumbers(item, `${where}.${key}`);
  }
}

/** A clear rejection: the typed error of a scene issue with its JSON path, or a field-naming input error. */
export function expectClearError(error: unknown): void {
  if (error instanceof SceneValidationError) {
    expect(error.issues.length).toBeGreaterThan(0);
    for (const issue of error.issues) {
      expect(typeof issue.path).toBe("string");
      expect(issue.message.length).toBeGreaterThan(0);
      expect(issue.message).not.toMatch(/\[object Object\]|undefined undefined/);
    }
    expect(error.message.length).toBeLessThan(1000);
    return;
  }
  if (error instanceof AnimlabInputError) {
    expect(error.field.length).toBeGreaterThan(0);
    expect(error.message.length).toBeLessThan(1000);
    return;
  }
  throw error; // anything else is a crash
}

/** A small stand-in for the CLI's teapot and bunny (three.js and npm data, not core). */
function ffdMesh(scene: Extract<Scene, { kind: "ffd" }>) {
  const spec = scene.mesh;
  const resolution = spec.type === "builtin" ? Math.min(spec.resolution, 8) : 4;
  return spec.type === "builtin" && spec.name === "plane"
    ? planeMesh(4, resolution)
    : cylinderMesh(0.5, 4, resolution, resolution);
}

export type Verdict = "rejected" | "accepted" | "refused-later";

/**
 * One fuzz case: parse; a rejection must be clear (and validateScene must agree). An accepted
 * scene is sampled and drawn to SVG (2D kinds) or sampled in summary (FFD); every number out is
 * finite, or the step refuses with a field-naming AnimlabInputError.
 */
export function fuzzCase(document: Json): Verdict {
  let scene: Scene;
  try {
    scene = parseScene(document);
  } catch (error) {
    expectClearError(error);
    expect(validateScene(document).length).toBeGreaterThan(0);
    return "rejected";
  }
  expect(validateScene(document)).toEqual([]);
  try {
    if (scene.kind === "ffd") {
      const sample = sampleFfdScene(scene, ffdMesh(scene), { summary: true });
      expectFiniteNumbers(sample);
      expect(sample.frames.length).toBeGreaterThan(0);
    } else {
      expectFiniteNumbers(sampleScene(scene));
      const svg = drawingToSvg(sceneDrawing(scene), scene.title);
      expect(svg.startsWith("<svg")).toBe(true);
      expect(svg).not.toMatch(/NaN|Infinity/);
    }
  } catch (error) {
    if (error instanceof AnimlabInputError) {
      expectClearError(error);
      return "refused-later";
    }
    throw error;
  }
  return "accepted";
}
