import {
  cylinderMesh,
  type FfdScene,
  LatticeAnimation,
  latticeFrameCentre,
  multiplyMat3,
  parseSceneOfKind,
  pointsCentre,
  rotationMat3,
  scaleMat3,
  shearMat3,
  transformLatticeFrame,
  transformPointsAbout,
} from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  latticeFrameOf,
  selectionTransformChanges,
  withLatticeFrame,
  withShownLatticeChange,
} from "../src/ffd/ffdEdits.js";
import { TransformSession } from "../src/ffd/selectionTransform.js";

/** The FFD lab's lattice placement and selection transforms (ffdEdits.ts), checked by core's schema. */

const mesh = cylinderMesh(12);

function scene(
  extra: { lattice?: Record<string, unknown>; animation?: Record<string, unknown> } = {},
): FfdScene {
  return parseSceneOfKind(
    {
      version: 2,
      kind: "ffd",
      mesh: { type: "builtin", name: "cylinder", resolution: 12 },
      lattice: { divisions: [2, 1, 3], ...extra.lattice },
      animation: {
        duration: 2,
        keyframes: [
          { time: 0, moves: [{ point: [1, 0, 2], offset: [0.1, 0.2, -0.05] }] },
          {
            time: 2,
            moves: [
              { point: [2, 1, 3], offset: [-0.3, 0.1, 0.2] },
              { point: [0, 0, 0], offset: [0.05, 0, 0.1] },
            ],
          },
        ],
        ...extra.animation,
      },
    },
    "ffd",
  );
}

function pointsAt(s: FfdScene, time: number): Float64Array {
  return Float64Array.from(new LatticeAnimation(s, mesh.positions).setTime(time));
}

const vec = fc.tuple(
  fc.double({ min: -2, max: 2, noNaN: true }),
  fc.double({ min: -2, max: 2, noNaN: true }),
  fc.double({ min: -2, max: 2, noNaN: true }),
);
const axis = vec.filter((v) => Math.hypot(...v) > 0.1);

describe("lattice placement (withLatticeFrame)", () => {
  it("a fitted lattice's frame is core's fit; placing it there changes no control point", () => {
    const s = scene();
    const frame = latticeFrameOf(s, mesh.positions);
    const animation = new LatticeAnimation(s, mesh.positions);
    expect(frame).toEqual({
      origin: animation.lattice.origin,
      s: animation.lattice.s,
      t: animation.lattice.t,
      u: animation.lattice.u,
    });
    const placed = parseSceneOfKind(withLatticeFrame(s, mesh.positions, frame), "ffd");
    expect(placed.lattice.fit).toBeUndefined();
    expect(placed.lattice.frame).toEqual(frame);
    expect(Array.from(pointsAt(placed, 0.7))).toEqual(Array.from(pointsAt(s, 0.7)));
  });

  it("moved, rotated, scaled and sheared, the deformed lattice follows the box at every time (1e-12)", () => {
    fc.assert(
      fc.property(
        axis,
        fc.double({ min: -3, max: 3, noNaN: true }),
        vec,
        fc.double({ min: -1, max: 1, noNaN: true }),
        (a, angle, d, shear) => {
          const s = scene();
          const frame = latticeFrameOf(s, mesh.positions);
          const centre = latticeFrameCentre(frame);
          const linear = multiplyMat3(
            rotationMat3(a, angle),
            multiplyMat3(shearMat3(0, 2, shear), scaleMat3(1.5, 0.7, 1.2)),
          );
          const placed = parseSceneOfKind(
            withLatticeFrame(s, mesh.positions, transformLatticeFrame(frame, centre, linear, d)),
            "ffd",
          );
          for (const time of [0, 0.5, 1.3, 2]) {
            const before = pointsAt(s, time);
            const all = Array.from({ length: before.length / 3 }, (_, i) => i);
            const expected = transformPointsAbout(before, all, centre, linear, d);
            const after = pointsAt(placed, time);
            for (let c = 0; c < after.length; c++)
              expect(Math.abs(after[c]! - expected[c]!)).toBeLessThan(1e-12 * 20);
          }
        },
      ),
      { numRuns: 40 },
    );
  });

  it("with a twist, a rigid move and turn of the box carries the twisted lattice with it (1e-12)", () => {
    const s = scene({ animation: { deformers: [{ type: "twist", axis: "u", from: 0, to: 1.2 }] } });
    const frame = latticeFrameOf(s, mesh.positions);
    const centre = latticeFrameCentre(frame);
    const linear = rotationMat3([0.3, 1, -0.2], 0.9);
    const d = [0.4, -0.25, 1];
    const placed = parseSceneOfKind(
      withLatticeFrame(s, mesh.positions, transformLatticeFrame(frame, centre, linear, d)),
      "ffd",
    );
    for (const time of [0.4, 1.5]) {
      const before = pointsAt(s, time);
      const all = Array.from({ length: before.length / 3 }, (_, i) => i);
      const expected = transformPointsAbout(before, all, centre, linear, d);
      const after = pointsAt(placed, time);
      for (let c = 0; c < after.length; c++)
        expect(Math.abs(after[c]! - expected[c]!)).toBeLessThan(1e-12 * 20);
    }
  });

  it("a flat frame is refused by core's schema check of the lattice", () => {
    const s = scene();
    const frame = latticeFrameOf(s, mesh.positions);
    const flat = {
      ...frame,
      u: [frame.s[0] * 2, frame.s[1] * 2, frame.s[2] * 2] as [number, number, number],
    };
    expect(() => new LatticeAnimation(withLatticeFrame(s, mesh.positions, flat), mesh.positions)).toThrow(
      /span space/,
    );
  });
});

describe("selection transforms (selectionTransformChanges)", () => {
  it("a rotation of three control points about their centre, stored at a keyframe's time, keeps their distances to it", () => {
    const s = scene();
    const shown = pointsAt(s, 2);
    const animation = new LatticeAnimation(s, mesh.positions);
    const pointIndex = (index: number) => {
      const { m, n } = animation.lattice;
      return [
        Math.floor(index / ((m + 1) * (n + 1))),
        Math.floor(index / (n + 1)) % (m + 1),
        index % (n + 1),
      ] as const;
    };
    const indices = [0, 5, 13];
    const centre = pointsCentre(shown, indices);
    const changes = selectionTransformChanges(
      shown,
      indices,
      pointIndex,
      centre,
      rotationMat3([0, 1, 0], Math.PI / 3),
      [0, 0, 0],
    );
    expect(changes).toHaveLength(3);
    const stored = parseSceneOfKind(withShownLatticeChange(s, mesh.positions, 2, changes), "ffd");
    const after = pointsAt(stored, 2);
    for (const i of indices) {
      const r0 = Math.hypot(...[0, 1, 2].map((a) => shown[3 * i + a]! - centre[a]!));
      const r1 = Math.hypot(...[0, 1, 2].map((a) => after[3 * i + a]! - centre[a]!));
      // Offsets are stored to 1e-6 (the lab's rule), so the distance holds to that.
      expect(Math.abs(r1 - r0)).toBeLessThan(2e-6);
    }
    // The other points stay.
    for (let i = 0; i < shown.length / 3; i++)
      if (!indices.includes(i)) for (let a = 0; a < 3; a++) expect(after[3 * i + a]).toBe(shown[3 * i + a]);
    // Scale 1: nothing to store.
    expect(
      selectionTransformChanges(shown, indices, pointIndex, centre, scaleMat3(1, 1, 1), [0, 0, 0]),
    ).toEqual([]);
  });
});

describe("a gesture's session (selectionTransform.ts)", () => {
  function session(target: "points" | "frame") {
    const s = scene();
    const animation = new LatticeAnimation(s, mesh.positions);
    const points = Float64Array.from(animation.setTime(0));
    const { m, n } = animation.lattice;
    return new TransformSession({
      target,
      scene: s,
      time: 0,
      rest: mesh.positions,
      points,
      indices: [0, 1, 2],
      pointIndex: (index) =>
        [
          Math.floor(index / ((m + 1) * (n + 1))),
          Math.floor(index / (n + 1)) % (m + 1),
          index % (n + 1),
        ] as const,
      frame: latticeFrameOf(s, mesh.positions),
    });
  }

  it("the box turns about its centre; a map that flattens it makes no scene", () => {
    const box = session("frame");
    expect(box.centre).toEqual(latticeFrameCentre(box.start.frame));
    const turned = box.sceneFor(rotationMat3([0, 0, 1], 0.5), [0, 0, 0])!;
    expect(
      latticeFrameCentre(turned.lattice.frame!).map((v, a) => Math.abs(v - box.centre[a]!) < 1e-12),
    ).toEqual([true, true, true]);
    expect(box.sceneFor(scaleMat3(1, 0, 1), [0, 0, 0])).toBeNull();
  });

  it("the points' identity map leaves the scene as it is (the same object: nothing to store)", () => {
    const points = session("points");
    expect(points.centre).toEqual(pointsCentre(points.start.points, [0, 1, 2]));
    expect(points.sceneFor(scaleMat3(1, 1, 1), [0, 0, 0])).toBe(points.start.scene);
    expect(points.sceneFor(scaleMat3(2, 2, 2), [0, 0, 0])).not.toBe(points.start.scene);
  });
});
