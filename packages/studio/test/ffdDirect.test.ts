import { cylinderMesh, type FfdScene, LatticeAnimation, parseSceneOfKind } from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { withShownLatticeChange } from "../src/ffd/ffdEdits.js";

// The FFD lab's direct manipulation as it stores a drag: core's ΔP = B⁺ΔX for the dragged
// vertex at the current time, then every control point's change stored in the scene
// (withShownLatticeChange). Evaluating the stored scene again must put the vertex on its target.

const mesh = cylinderMesh(0.5, 4, 12, 12);
const count = mesh.positions.length / 3;

function scene(animation: object): FfdScene {
  return parseSceneOfKind(
    {
      version: 1,
      kind: "ffd",
      mesh: { type: "builtin", name: "cylinder", resolution: 12 },
      lattice: { divisions: [2, 3, 2] },
      animation,
    },
    "ffd",
  );
}

/** The deformed position of `vertex` in `s` at `time` (core's LatticeAnimation and deform). */
function deformedAt(s: FfdScene, time: number, vertex: number): number[] {
  const animation = new LatticeAnimation(s, mesh.positions);
  const binding = animation.ffd.bind(mesh.positions);
  animation.setTime(time);
  const out = new Float64Array(mesh.positions.length);
  animation.ffd.deform(binding, out);
  return [out[3 * vertex]!, out[3 * vertex + 1]!, out[3 * vertex + 2]!];
}

/** What the lab does on release: the solve at `time`, then the stored change. */
function dragged(s: FfdScene, time: number, vertex: number, target: number[]): FfdScene {
  const animation = new LatticeAnimation(s, mesh.positions);
  const binding = animation.ffd.bind(mesh.positions);
  const before = Float64Array.from(animation.setTime(time));
  const from = deformedAt(s, time, vertex);
  animation.ffd.directManipulation(
    binding,
    [vertex],
    target.map((c, a) => c - from[a]!),
  );
  const { m, n } = animation.lattice;
  const changes = [];
  for (let index = 0; index < before.length / 3; index++) {
    const delta = [0, 1, 2].map(
      (a) => animation.ffd.controlPoints[3 * index + a]! - before[3 * index + a]!,
    ) as [number, number, number];
    const point = [
      Math.floor(index / ((n + 1) * (m + 1))),
      Math.floor(index / (n + 1)) % (m + 1),
      index % (n + 1),
    ] as [number, number, number];
    if (delta.some((d) => d !== 0)) changes.push({ point, delta });
  }
  return parseSceneOfKind(withShownLatticeChange(s, mesh.positions, time, changes), "ffd");
}

describe("direct manipulation stored in the scene", () => {
  it("a static scene: the vertex is at its target after the stored change, one keyframe at t = 0", () => {
    const start = scene({});
    const target = [0.9, 2.2, -0.3];
    const next = dragged(start, 1.5, 40, target);
    expect(next.animation.keyframes).toHaveLength(1);
    expect(next.animation.keyframes[0]!.time).toBe(0);
    const reached = deformedAt(next, 1.5, 40);
    for (let a = 0; a < 3; a++) expect(reached[a]!).toBeCloseTo(target[a]!, 12);
    // The solve is the smallest change: a vertex at the other end of the rod moves less.
    const from = deformedAt(start, 1.5, 40);
    const far = deformedAt(next, 0, count - 1);
    const rest = [0, 1, 2].map((a) => mesh.positions[3 * (count - 1) + a]!);
    expect(Math.hypot(...far.map((c, a) => c - rest[a]!))).toBeLessThan(
      Math.hypot(...target.map((c, a) => c - from[a]!)),
    );
  });

  it("between keyframes: a keyframe is inserted, the vertex reaches its target there, the other keyframes stay", () => {
    const start = scene({
      timing: "linear",
      keyframes: [{ time: 0 }, { time: 2, moves: [{ point: [2, 3, 2], offset: [0.4, 0.2, 0] }] }],
    });
    const target = [0.2, 1.8, 0.7];
    const next = dragged(start, 1, 77, target);
    expect(next.animation.keyframes.map((k) => k.time)).toEqual([0, 1, 2]);
    expect(next.animation.keyframes[2]).toEqual(start.animation.keyframes[1]);
    const reached = deformedAt(next, 1, 77);
    // Offsets kept in the scene are rounded to 1e-6 (ffdEdits), hence the tolerance.
    for (let a = 0; a < 3; a++) expect(Math.abs(reached[a]! - target[a]!)).toBeLessThan(1e-5);
  });

  it("property: any vertex inside the lattice, any target, reaches it in a static scene", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: count - 1 }),
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
        ),
        (vertex, delta) => {
          const start = scene({});
          const from = deformedAt(start, 0, vertex);
          const target = from.map((c, a) => c + delta[a]!);
          const reached = deformedAt(dragged(start, 0, vertex, target), 0, vertex);
          return reached.every((c, a) => Math.abs(c - target[a]!) < 1e-9);
        },
      ),
      { numRuns: 40 },
    );
  });

  it("where deformers act (a twisting, bending rod at t = 2 s), the vertex still reaches its target", () => {
    const start = scene({
      duration: 4,
      deformers: [
        { type: "twist", axis: "t", from: 0, to: Math.PI },
        { type: "bend", axis: "t", from: 0, to: 1.0471975511965976 },
      ],
    });
    const from = deformedAt(start, 2, 100);
    const target = [from[0]! + 0.3, from[1]! - 0.2, from[2]! + 0.25];
    const next = dragged(start, 2, 100, target);
    const reached = deformedAt(next, 2, 100);
    // Offsets kept in the scene are rounded to 1e-6 (ffdEdits), hence the tolerance.
    for (let a = 0; a < 3; a++) expect(Math.abs(reached[a]! - target[a]!)).toBeLessThan(1e-5);
  });

  it("a gizmo move under deformers leaves the control point where it was dropped", () => {
    const start = scene({ duration: 4, deformers: [{ type: "twist", axis: "t", from: 0, to: 2 }] });
    const shown = Float64Array.from(new LatticeAnimation(start, mesh.positions).setTime(3));
    const animation = new LatticeAnimation(start, mesh.positions);
    const c = animation.ffd.index(2, 3, 0) * 3;
    const next = parseSceneOfKind(
      withShownLatticeChange(start, mesh.positions, 3, [{ point: [2, 3, 0], delta: [0.5, 0.1, -0.2] }]),
      "ffd",
    );
    const after = new LatticeAnimation(next, mesh.positions).setTime(3);
    const expected = [shown[c]! + 0.5, shown[c + 1]! + 0.1, shown[c + 2]! - 0.2];
    for (let a = 0; a < 3; a++) expect(Math.abs(after[c + a]! - expected[a]!)).toBeLessThan(1e-5);
    // The other control points stay where they were shown.
    for (let k = 0; k < shown.length; k++)
      if (k < c || k >= c + 3) expect(Math.abs(after[k]! - shown[k]!)).toBeLessThan(1e-12);
  });
});
