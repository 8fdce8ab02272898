import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { deformerAmountAt, keyedAmountAt } from "../src/ffd/deformerAmount.js";
import { deformersAt } from "../src/ffd/deformerInverse.js";
import { applyDeformer } from "../src/ffd/deformers.js";
import type { FfdAnimationSpec, LatticeKeyframeSpec } from "../src/ffd/ffdAnimationSpec.js";
import { LatticeAnimation } from "../src/ffd/latticeAnimation.js";
import { cylinderMesh } from "../src/ffd/proceduralMeshes.js";
import { parseSceneOfKind, validateScene } from "../src/scene/parseScene.js";
import { EASE_NAMES, type EaseName, easeByName } from "../src/timing/cubicBezierEase.js";

const mesh = cylinderMesh(0.5, 4, 8, 8);
const sine = (x: number) => (1 - Math.cos(Math.PI * x)) / 2;

/** A 2 x 3 x 2 lattice animation (plain options, no scene) with these keys and deformers. */
function spec(
  keyframes: LatticeKeyframeSpec[],
  timing: "linear" | "smooth" = "linear",
  deformers: FfdAnimationSpec["animation"]["deformers"] = [],
): FfdAnimationSpec {
  return {
    lattice: { divisions: [1, 2, 1], basis: "bernstein", outside: "unchanged", falloff: 0.25 },
    animation: { duration: 4, timing, keyframes, deformers },
  };
}

const moveY = (y: number) => [{ point: [1, 2, 1] as const, offset: [0, y, 0] as const }];

describe("per-key ease of lattice keyframes (the interval that starts at the key)", () => {
  it("remaps each interval's local time by its first key's ease (linear timing: exact values)", () => {
    const animation = new LatticeAnimation(
      spec([
        { time: 0, moves: moveY(0), ease: "ease-in" },
        { time: 2, moves: moveY(1), ease: "smooth" },
        { time: 3, moves: moveY(3), ease: "ease-out" },
      ]),
      mesh.positions,
    );
    const c = animation.ffd.index(1, 2, 1) * 3 + 1;
    const rest = animation.ffd.restControlPoints[c]!;
    const offsetAt = (t: number) => animation.setTime(t)[c]! - rest;
    const easeIn = easeByName("ease-in");
    expect(Math.abs(offsetAt(0.5) - easeIn(0.25))).toBeLessThan(1e-12);
    expect(Math.abs(offsetAt(1.5) - easeIn(0.75))).toBeLessThan(1e-12);
    expect(Math.abs(offsetAt(2.25) - (1 + 2 * sine(0.25)))).toBeLessThan(1e-12);
    expect(Math.abs(offsetAt(2.5) - 2)).toBeLessThan(1e-12); // sine(1/2) = 1/2
    // The last key's ease starts no interval: held after it.
    expect(offsetAt(3.5)).toBe(3);
    expect(offsetAt(3)).toBe(3);
    expect(offsetAt(2)).toBe(1);
  });

  it("with the C1 spline, an eased interval is the spline read at t_k + ease(x) h", () => {
    const keys = [
      { time: 0, moves: moveY(0) },
      { time: 1, moves: moveY(2) },
      { time: 3, moves: moveY(1) },
    ];
    const plain = new LatticeAnimation(spec(keys, "smooth"), mesh.positions);
    const eased = new LatticeAnimation(
      spec(
        keys.map((k, i) => (i === 1 ? { ...k, ease: "ease-in-out" as const } : k)),
        "smooth",
      ),
      mesh.positions,
    );
    const easeInOut = easeByName("ease-in-out");
    for (const x of [0.1, 0.3, 0.5, 0.9]) {
      const a = Float64Array.from(eased.setTime(1 + 2 * x));
      const b = plain.setTime(1 + 2 * easeInOut(x));
      for (let i = 0; i < a.length; i++) expect(Math.abs(a[i]! - b[i]!)).toBeLessThan(1e-12);
    }
    // The interval before the eased key is not changed.
    const a = Float64Array.from(eased.setTime(0.4));
    expect(Array.from(a)).toEqual(Array.from(plain.setTime(0.4)));
  });

  it("linear ease and no ease are the same animation (old files keep their meaning)", () => {
    const keys = [
      { time: 0, moves: moveY(0) },
      { time: 2, moves: moveY(1) },
    ];
    const plain = new LatticeAnimation(spec(keys, "smooth"), mesh.positions);
    const linear = new LatticeAnimation(
      spec(
        keys.map((k) => ({ ...k, ease: "linear" as const })),
        "smooth",
      ),
      mesh.positions,
    );
    for (const t of [0, 0.3, 1, 1.7, 2, 5])
      expect(Array.from(linear.setTime(t))).toEqual(Array.from(plain.setTime(t)));
  });

  it("a single eased key holds its state at every time", () => {
    const animation = new LatticeAnimation(
      spec([{ time: 1, moves: moveY(2), ease: "ease-out" }]),
      mesh.positions,
    );
    const c = animation.ffd.index(1, 2, 1) * 3 + 1;
    const rest = animation.ffd.restControlPoints[c]!;
    for (const t of [0, 1, 1.5, 4]) expect(animation.setTime(t)[c]! - rest).toBe(2);
  });

  it("property: at every key's time the lattice is rest + that key's offsets, exactly", () => {
    const ease = fc.option(fc.constantFrom<EaseName>(...EASE_NAMES), { nil: undefined });
    const key = fc.record({
      gap: fc.double({ min: 0.01, max: 2, noNaN: true }),
      y: fc.double({ min: -2, max: 2, noNaN: true }),
      z: fc.double({ min: -2, max: 2, noNaN: true }),
      ease,
    });
    fc.assert(
      fc.property(
        fc.array(key, { minLength: 1, maxLength: 5 }),
        fc.constantFrom<"linear" | "smooth">("linear", "smooth"),
        (drawn, timing) => {
          let time = 0;
          const keys: LatticeKeyframeSpec[] = drawn.map((k, i) => {
            if (i > 0) time += k.gap;
            return {
              time,
              ease: k.ease,
              moves: [
                { point: [1, 2, 1], offset: [0, k.y, 0] },
                { point: [0, 1, 0], offset: [0, 0, k.z] },
              ],
            };
          });
          const animation = new LatticeAnimation(spec(keys, timing), mesh.positions);
          const rest = animation.ffd.restControlPoints;
          const a = animation.ffd.index(1, 2, 1) * 3;
          const b = animation.ffd.index(0, 1, 0) * 3;
          for (const [k, key] of keys.entries()) {
            const points = animation.setTime(key.time);
            expect(points[a + 1]).toBe(rest[a + 1]! + drawn[k]!.y);
            expect(points[b + 2]).toBe(rest[b + 2]! + drawn[k]!.z);
            expect(points[a]).toBe(rest[a]);
          }
        },
      ),
      { numRuns: 200 },
    );
  });
});

describe("deformer amount keys", () => {
  it("interpolate each interval with its first key's ease (smooth when absent), held outside", () => {
    const keys = [
      { time: 0.5, amount: 1, ease: "linear" as const },
      { time: 1.5, amount: 3 },
      { time: 3.5, amount: -1, ease: "ease-out" as const },
    ];
    expect(keyedAmountAt(keys, 0)).toBe(1);
    expect(keyedAmountAt(keys, 0.5)).toBe(1);
    expect(Math.abs(keyedAmountAt(keys, 0.75) - 1.5)).toBeLessThan(1e-12);
    expect(keyedAmountAt(keys, 1.5)).toBe(3);
    expect(Math.abs(keyedAmountAt(keys, 2) - (3 - 4 * sine(0.25)))).toBeLessThan(1e-12);
    expect(Math.abs(keyedAmountAt(keys, 2.5) - 1)).toBeLessThan(1e-12);
    expect(keyedAmountAt(keys, 3.5)).toBe(-1);
    expect(keyedAmountAt(keys, 100)).toBe(-1);
  });

  it("one key, equal amounts, keys at 0 and at the end: constant or exact", () => {
    expect(keyedAmountAt([{ time: 2, amount: 0.7, ease: "ease-in" }], 0)).toBe(0.7);
    expect(keyedAmountAt([{ time: 2, amount: 0.7 }], 9)).toBe(0.7);
    const flat = [
      { time: 0, amount: 1.25 },
      { time: 4, amount: 1.25, ease: "ease" as const },
      { time: 5, amount: 1.25 },
    ];
    for (const t of [0, 0.1, 1, 3.9, 4, 4.5, 5, 6]) expect(keyedAmountAt(flat, t)).toBe(1.25);
    const ends = [
      { time: 0, amount: 0 },
      { time: 4, amount: 2 },
    ];
    expect(keyedAmountAt(ends, 0)).toBe(0);
    expect(keyedAmountAt(ends, 4)).toBe(2);
    expect(Math.abs(keyedAmountAt(ends, 2) - 1)).toBeLessThan(1e-12); // the sine ease at 1/2
    expect(() => keyedAmountAt([], 0)).toThrow(/keys/);
  });

  it("from/to is the keys (0, from, smooth), (duration, to)", () => {
    const old = { type: "twist" as const, axis: "t" as const, from: 0.2, to: 1.4 };
    const keyed = {
      type: "twist" as const,
      axis: "t" as const,
      from: 0,
      keys: [
        { time: 0, amount: 0.2 },
        { time: 4, amount: 1.4 },
      ],
    };
    for (const t of [-1, 0, 0.7, 2, 3.3, 4, 5])
      expect(Math.abs(deformerAmountAt(old, 4, t) - deformerAmountAt(keyed, 4, t))).toBeLessThan(1e-15);
    expect(() => deformerAmountAt({ type: "twist", axis: "t", from: 0 }, 4, 1)).toThrow(/to/);
  });

  it("LatticeAnimation applies keyed amounts in order (deformersAt gives the same)", () => {
    const deformers = [
      {
        type: "twist" as const,
        axis: "t" as const,
        from: 0,
        keys: [
          { time: 0, amount: 0, ease: "ease-in-out" as const },
          { time: 2, amount: Math.PI / 2 },
        ],
      },
      { type: "squash" as const, axis: "t" as const, from: 1, to: 0.5 },
    ];
    const scene = spec([], "linear", deformers);
    const animation = new LatticeAnimation(scene, mesh.positions);
    const t = 1.2;
    const amounts = deformersAt(scene.animation, t);
    expect(Math.abs(amounts[0]!.amount - (Math.PI / 2) * easeByName("ease-in-out")(0.6))).toBeLessThan(1e-12);
    expect(Math.abs(amounts[1]!.amount - (1 - 0.5 * sine(0.3)))).toBeLessThan(1e-12);
    const expected = applyDeformer(
      animation.lattice,
      amounts[1]!,
      applyDeformer(animation.lattice, amounts[0]!, animation.ffd.restControlPoints),
    );
    const shown = animation.setTime(t);
    for (let c = 0; c < expected.length; c++) expect(Math.abs(shown[c]! - expected[c]!)).toBeLessThan(1e-12);
  });
});

describe("the scene format's ease and amount keys (optional: version-2 files unchanged)", () => {
  it("parses a version-2 file without the new fields as before (no fields added)", () => {
    const scene = parseSceneOfKind(
      {
        version: 2,
        kind: "ffd",
        animation: {
          keyframes: [{ time: 0, moves: [] }],
          deformers: [{ type: "twist", to: 1 }],
        },
      },
      "ffd",
    );
    expect(scene.animation.keyframes).toEqual([{ time: 0, moves: [] }]);
    expect(scene.animation.deformers).toEqual([{ type: "twist", axis: "t", from: 0, to: 1 }]);
  });

  it("keeps eases and keys, and names every bad field by its path", () => {
    const scene = parseSceneOfKind(
      {
        version: 2,
        kind: "ffd",
        animation: {
          keyframes: [{ time: 0, moves: [], ease: "ease-out" }],
          deformers: [
            {
              type: "bend",
              keys: [
                { time: 0, amount: 0, ease: "smooth" },
                { time: 1, amount: 1 },
              ],
            },
          ],
        },
      },
      "ffd",
    );
    expect(scene.animation.keyframes[0]!.ease).toBe("ease-out");
    expect(scene.animation.deformers[0]!.keys).toHaveLength(2);
    const issues = validateScene({
      version: 2,
      kind: "ffd",
      animation: {
        keyframes: [{ time: 0, moves: [], ease: "bounce" }],
        deformers: [
          { type: "twist" },
          { type: "twist", to: 1, keys: [{ time: 0, amount: 0 }] },
          {
            type: "taper",
            keys: [
              { time: 1, amount: 1 },
              { time: 1, amount: 2 },
            ],
          },
        ],
      },
    });
    const paths = issues.map((i) => i.path);
    expect(paths).toContain("animation.keyframes[0].ease");
    expect(paths).toContain("animation.deformers[0].to");
    expect(paths).toContain("animation.deformers[1].keys");
    expect(paths).toContain("animation.deformers[2].keys[1].time");
  });
});
