import { FreeFormDeformation, latticeEdges } from "@animlab/core";
import { type BufferAttribute, PerspectiveCamera, Raycaster, Vector2, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { FfdLatticeHelper } from "../src/index.js";

/** A sheared, non-cubic lattice: no two control points line up along the test camera's rays. */
const lattice = {
  origin: [-1, -0.5, -0.75] as const,
  s: [2, 0.2, 0] as const,
  t: [0.1, 1, 0.3] as const,
  u: [0, -0.2, 1.5] as const,
  l: 3,
  m: 2,
  n: 2,
};

function camera(): PerspectiveCamera {
  const c = new PerspectiveCamera(40, 1, 0.1, 100);
  c.position.set(4.1, 3.3, 5.7);
  c.lookAt(0, 0, 0);
  c.updateMatrixWorld();
  return c;
}

/** The ray through control point c's place on screen. */
function rayThrough(helper: FfdLatticeHelper, c: number, view: PerspectiveCamera): Raycaster {
  const p = helper.ffd.controlPoints;
  const world = new Vector3(p[3 * c], p[3 * c + 1], p[3 * c + 2]).applyMatrix4(helper.matrixWorld);
  const ndc = world.project(view);
  const raycaster = new Raycaster();
  raycaster.setFromCamera(new Vector2(ndc.x, ndc.y), view);
  return raycaster;
}

describe("FfdLatticeHelper", () => {
  it("draws the control points (float32 of core's) and core's lattice edges", () => {
    const ffd = new FreeFormDeformation(lattice);
    const helper = new FfdLatticeHelper(ffd);
    const drawn = helper.points.geometry.getAttribute("position").array as Float32Array;
    expect(Array.from(drawn)).toEqual(Array.from(ffd.controlPoints, Math.fround));
    const { l, m, n } = lattice;
    expect(Array.from(helper.edges.geometry.getIndex()!.array)).toEqual(Array.from(latticeEdges(l, m, n)));
    expect(helper.edges.geometry.getAttribute("position")).toBe(
      helper.points.geometry.getAttribute("position"),
    );
    expect(helper.children).toEqual([helper.edges, helper.points]);
  });

  it("update() follows moved control points; the edges move with them", () => {
    const ffd = new FreeFormDeformation(lattice, { basis: "bspline" });
    const helper = new FfdLatticeHelper(ffd);
    const c = ffd.index(1, 2, 0);
    ffd.moveControlPoint(c, 0.25, -0.5, 1);
    helper.update();
    const drawn = helper.points.geometry.getAttribute("position").array as Float32Array;
    expect([drawn[3 * c], drawn[3 * c + 1], drawn[3 * c + 2]]).toEqual(
      Array.from(ffd.controlPoints.subarray(3 * c, 3 * c + 3), Math.fround),
    );
    expect((helper.points.geometry.getAttribute("position") as BufferAttribute).version).toBeGreaterThan(0);
  });

  it("pick(raycaster) returns the index of the control point under the ray, for every control point", () => {
    const helper = new FfdLatticeHelper(new FreeFormDeformation(lattice));
    const view = camera();
    for (let c = 0; c < helper.ffd.controlPointCount; c++)
      expect(helper.pick(rayThrough(helper, c, view))).toBe(c);
  });

  it("pick follows the helper's placement in the scene, and finds nothing away from the lattice", () => {
    const helper = new FfdLatticeHelper(new FreeFormDeformation(lattice));
    helper.position.set(0.5, -1, 2);
    helper.updateMatrixWorld();
    const view = camera();
    const c = helper.ffd.index(3, 0, 2);
    expect(helper.pick(rayThrough(helper, c, view))).toBe(c);
    const away = new Raycaster(new Vector3(50, 50, 50), new Vector3(0, 1, 0));
    expect(helper.pick(away)).toBeNull();
    // The raycaster's own threshold is left as it was.
    expect(away.params.Points.threshold).toBe(1);
  });

  it("selected colours one control point and refuses an index outside the lattice", () => {
    const helper = new FfdLatticeHelper(new FreeFormDeformation(lattice), {
      pointColor: "#ff0000",
      selectedColor: "#0000ff",
    });
    helper.selected = 4;
    const colors = helper.points.geometry.getAttribute("color").array as Float32Array;
    expect(Array.from(colors.subarray(12, 15))).toEqual([0, 0, 1]);
    expect(Array.from(colors.subarray(0, 3))).toEqual([1, 0, 0]);
    helper.selected = null;
    expect(Array.from(colors.subarray(12, 15))).toEqual([1, 0, 0]);
    expect(() => {
      helper.selected = 36;
    }).toThrow(/control point index in \[0, 35\]; got 36/);
  });
});
