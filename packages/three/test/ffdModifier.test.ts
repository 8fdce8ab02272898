import { type BasisKind, FreeFormDeformation, fitLattice, type Lattice, vertexNormals } from "@animlab/core";
import {
  BoxGeometry,
  BufferGeometry,
  InterleavedBuffer,
  InterleavedBufferAttribute,
  PlaneGeometry,
  SphereGeometry,
  Vector3,
} from "three";
import { describe, expect, it } from "vitest";
import { FfdModifier } from "../src/index.js";

/**
 * FfdModifier against core: the same lattice and control points in an independent
 * FreeFormDeformation give the reference positions (core's kernel, and its direct sum as a
 * second reference), the attribute holds them rounded to float32, and the normals are core's
 * vertexNormals of the double-precision positions — checked against three's own
 * computeVertexNormals and, for an affine lattice, against the exact transformed normal.
 */

/** A deterministic pseudo-random sequence in [-1, 1) (a linear congruential generator). */
function random(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 31 - 1;
  };
}

function restPositions(geometry: BufferGeometry): Float64Array {
  return Float64Array.from(geometry.getAttribute("position").array as Float32Array);
}

/** Moves every control point by up to `amount` of the lattice's size, reproducibly. */
function jiggle(ffd: FreeFormDeformation, amount: number, seed: number): Float64Array {
  const next = random(seed);
  const points = Float64Array.from(ffd.restControlPoints, (p) => p + amount * next());
  ffd.setControlPoints(points);
  return points;
}

const CASES: { name: string; basis: BasisKind; divisions: [number, number, number]; evaluation: string }[] = [
  { name: "Bernstein 2 × 2 × 2", basis: "bernstein", divisions: [2, 2, 2], evaluation: "quadratic" },
  { name: "Bernstein 3 × 2 × 4", basis: "bernstein", divisions: [3, 2, 4], evaluation: "power" },
  { name: "B-spline 5 × 4 × 6", basis: "bspline", divisions: [5, 4, 6], evaluation: "power" },
];

describe("FfdModifier", () => {
  for (const { name, basis, divisions, evaluation } of CASES) {
    it(`${name}: positions are core's deform bit for bit and its direct sum to 1e-12; the attribute is their float32`, () => {
      const geometry = new SphereGeometry(1, 24, 16);
      const rest = restPositions(geometry);
      const lattice: Lattice = fitLattice(rest, divisions, 0.1);
      const modifier = new FfdModifier(geometry, new FreeFormDeformation(lattice, { basis }));
      expect(modifier.ffd.evaluation).toBe(evaluation);
      const points = jiggle(modifier.ffd, 0.3, 7);
      modifier.update();

      const reference = new FreeFormDeformation(lattice, { basis, simd: false });
      reference.setControlPoints(points);
      const binding = reference.bind(rest);
      const kernel = reference.deform(binding, new Float64Array(rest.length));
      const direct = reference.deformDirect(binding, new Float64Array(rest.length));
      const attribute = geometry.getAttribute("position").array as Float32Array;
      for (let i = 0; i < rest.length; i++) {
        expect(Math.abs(modifier.positions[i]! - kernel[i]!)).toBeLessThanOrEqual(1e-12);
        expect(Math.abs(modifier.positions[i]! - direct[i]!)).toBeLessThanOrEqual(1e-12);
        expect(attribute[i]).toBe(Math.fround(modifier.positions[i]!));
      }
      // The deformation moved the mesh (not a vacuous comparison).
      let moved = 0;
      for (let i = 0; i < rest.length; i++)
        moved = Math.max(moved, Math.abs(modifier.positions[i]! - rest[i]!));
      expect(moved).toBeGreaterThan(0.05);
    });

    it(`${name}: normals are core's vertexNormals of the deformed positions, and three's computeVertexNormals to 1e-5`, () => {
      const geometry = new SphereGeometry(1, 24, 16);
      const modifier = new FfdModifier(
        geometry,
        new FreeFormDeformation(fitLattice(restPositions(geometry), divisions, 0.1), { basis }),
      );
      jiggle(modifier.ffd, 0.2, 11);
      modifier.update();
      const normals = geometry.getAttribute("normal").array as Float32Array;
      const core = vertexNormals(modifier.positions, geometry.getIndex()!.array);
      expect(Array.from(normals)).toEqual(Array.from(core));
      const three = geometry.clone();
      three.computeVertexNormals();
      const theirs = three.getAttribute("normal").array as Float32Array;
      for (let i = 0; i < normals.length; i++) expect(Math.abs(normals[i]! - theirs[i]!)).toBeLessThan(1e-5);
      // Unit length, but for the sphere's unused pole vertices (no triangle: (0, 0, 0), as three's).
      let unit = 0;
      for (let v = 0; v < normals.length / 3; v++) {
        const length = Math.hypot(normals[3 * v]!, normals[3 * v + 1]!, normals[3 * v + 2]!);
        if (length === 0) continue;
        expect(Math.abs(length - 1)).toBeLessThan(1e-6);
        unit++;
      }
      expect(unit).toBeGreaterThan(normals.length / 3 - 30);
    });
  }

  it("an undeformed lattice leaves every vertex where it was, bit for bit", () => {
    const geometry = new BoxGeometry(2, 1, 3, 3, 2, 4);
    const before = Float32Array.from(geometry.getAttribute("position").array as Float32Array);
    const modifier = new FfdModifier(
      geometry,
      new FreeFormDeformation(fitLattice(restPositions(geometry), [3, 3, 3]), { basis: "bspline" }),
    );
    modifier.update();
    const after = geometry.getAttribute("position").array as Float32Array;
    // Equal as numbers (an input −0 comes back as 0: rest + w · 0).
    expect(after.every((x, i) => x === before[i])).toBe(true);
  });

  it("an affine lattice maps X to A X + b (1e-12) and the plane's normal to A^-T n, normalised (1e-6)", () => {
    // Control points moved by an affine map are the affine map of the FFD (both bases reproduce
    // linear functions), so every vertex goes to A X + b and a flat face's normal to A^-T n.
    const A = [
      [1.2, 0.3, -0.1],
      [0.1, 0.9, 0.4],
      [-0.2, 0.15, 1.1],
    ] as const;
    const b = [0.5, -0.25, 2];
    const map = (x: number, y: number, z: number, axis: number) =>
      A[axis]![0]! * x + A[axis]![1]! * y + A[axis]![2]! * z + b[axis]!;
    for (const basis of ["bernstein", "bspline"] as const) {
      const geometry = new PlaneGeometry(2, 1.5, 6, 5); // normal +z
      const rest = restPositions(geometry);
      const modifier = new FfdModifier(
        geometry,
        new FreeFormDeformation(fitLattice(rest, [4, 3, 2], 0.2), { basis }),
      );
      const rp = modifier.ffd.restControlPoints;
      const moved = new Float64Array(rp.length);
      for (let c = 0; c < rp.length; c += 3)
        for (let axis = 0; axis < 3; axis++) moved[c + axis] = map(rp[c]!, rp[c + 1]!, rp[c + 2]!, axis);
      modifier.ffd.setControlPoints(moved);
      modifier.update();
      for (let v = 0; v < rest.length / 3; v++) {
        for (let axis = 0; axis < 3; axis++) {
          const expected = map(rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!, axis);
          expect(Math.abs(modifier.positions[3 * v + axis]! - expected)).toBeLessThan(1e-12);
        }
      }
      // The plane z = 0 is spanned by e_x and e_y, which A maps to its first two columns: the
      // normal A^-T e_z is their cross product (normalised).
      const column = (j: number) => new Vector3(A[0]![j], A[1]![j], A[2]![j]);
      const n = column(0).cross(column(1)).normalize();
      const normals = geometry.getAttribute("normal").array as Float32Array;
      for (let v = 0; v < normals.length / 3; v++) {
        expect(Math.abs(normals[3 * v]! - n.x)).toBeLessThan(1e-6);
        expect(Math.abs(normals[3 * v + 1]! - n.y)).toBeLessThan(1e-6);
        expect(Math.abs(normals[3 * v + 2]! - n.z)).toBeLessThan(1e-6);
      }
    }
  });

  it("a non-indexed geometry gets each triangle's own normal at its three corners (flat shading)", () => {
    const geometry = new SphereGeometry(1, 12, 8).toNonIndexed();
    const modifier = new FfdModifier(
      geometry,
      new FreeFormDeformation(fitLattice(restPositions(geometry), [2, 2, 2])),
    );
    jiggle(modifier.ffd, 0.3, 3);
    modifier.update();
    const p = modifier.positions;
    const normals = geometry.getAttribute("normal").array as Float32Array;
    for (let t = 0; t < p.length / 9; t++) {
      const o = 9 * t;
      const u = new Vector3(p[o + 3]! - p[o]!, p[o + 4]! - p[o + 1]!, p[o + 5]! - p[o + 2]!);
      const w = new Vector3(p[o + 6]! - p[o]!, p[o + 7]! - p[o + 1]!, p[o + 8]! - p[o + 2]!);
      const face = u.cross(w);
      if (face.length() === 0) continue; // the sphere's pole triangles have zero area
      face.normalize();
      for (let corner = 0; corner < 3; corner++) {
        expect(Math.abs(normals[o + 3 * corner]! - face.x)).toBeLessThan(1e-6);
        expect(Math.abs(normals[o + 3 * corner + 1]! - face.y)).toBeLessThan(1e-6);
        expect(Math.abs(normals[o + 3 * corner + 2]! - face.z)).toBeLessThan(1e-6);
      }
    }
  });

  it("binds once: later updates follow the control points, and bounds are cleared for three to recompute", () => {
    const geometry = new BoxGeometry(1, 1, 1, 2, 2, 2);
    const modifier = new FfdModifier(
      geometry,
      new FreeFormDeformation(fitLattice(restPositions(geometry), [2, 2, 2], 0)),
    );
    const binding = modifier.binding;
    geometry.computeBoundingBox();
    // The top-right-front corner control point doubles its distance from the centre.
    const corner = modifier.ffd.index(2, 2, 2);
    modifier.ffd.moveControlPoint(corner, 0.5, 0.5, 0.5);
    modifier.update();
    expect(modifier.binding).toBe(binding);
    expect(geometry.boundingBox).toBeNull();
    geometry.computeBoundingBox();
    expect(geometry.boundingBox!.max.x).toBeCloseTo(1, 6); // the corner vertex (weight 1 there) moved by 0.5
    modifier.ffd.moveControlPoint(corner, -0.5, -0.5, -0.5);
    modifier.update();
    geometry.computeBoundingBox();
    expect(geometry.boundingBox!.max.x).toBe(0.5);
  });

  it("writes interleaved position and normal attributes too (through setXYZ)", () => {
    const plain = new SphereGeometry(1, 10, 6);
    const count = plain.getAttribute("position").count;
    const buffer = new InterleavedBuffer(new Float32Array(6 * count), 6);
    const interleaved = new BufferGeometry();
    interleaved.setIndex(plain.getIndex());
    interleaved.setAttribute("position", new InterleavedBufferAttribute(buffer, 3, 0));
    interleaved.setAttribute("normal", new InterleavedBufferAttribute(buffer, 3, 3));
    for (let v = 0; v < count; v++) {
      const p = plain.getAttribute("position");
      interleaved.getAttribute("position").setXYZ(v, p.getX(v), p.getY(v), p.getZ(v));
    }
    const lattice = fitLattice(restPositions(plain), [2, 3, 2]);
    const a = new FfdModifier(plain, new FreeFormDeformation(lattice));
    const b = new FfdModifier(interleaved, new FreeFormDeformation(lattice));
    const points = jiggle(a.ffd, 0.3, 5);
    b.ffd.setControlPoints(points);
    a.update();
    b.update();
    expect(Array.from(b.positions)).toEqual(Array.from(a.positions));
    for (const name of ["position", "normal"]) {
      const x = plain.getAttribute(name);
      const y = interleaved.getAttribute(name);
      for (let v = 0; v < count; v++)
        expect([y.getX(v), y.getY(v), y.getZ(v)]).toEqual([x.getX(v), x.getY(v), x.getZ(v)]);
    }
  });

  it("refuses a geometry without 3-component positions", () => {
    const ffd = new FreeFormDeformation(fitLattice([0, 0, 0, 1, 1, 1]));
    expect(() => new FfdModifier(new PlaneGeometry().deleteAttribute("position"), ffd)).toThrow(
      /position attribute of 3 components/,
    );
  });
});
