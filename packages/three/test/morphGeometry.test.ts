import { Morph, type MorphMethodName } from "@animlab/core";
import { type BufferAttribute, Shape, ShapeGeometry, Vector2 } from "three";
import { describe, expect, it } from "vitest";
import { MorphLineGeometry, MorphShapeGeometry } from "../src/index.js";

/** A square (counter-clockwise) to a concave arrow of the same 6 points (clockwise: turned by the morph). */
const square: [number, number][] = [
  [0, 0],
  [1, 0],
  [2, 0],
  [2, 2],
  [1, 2],
  [0, 2],
];
const arrow: [number, number][] = [
  [0, 0],
  [0, 3],
  [1, 2],
  [3, 3],
  [1.5, 1],
  [3, 0],
];
const keys = [
  { time: 0, points: square },
  { time: 2, points: arrow },
];
const TIMES = [0, 0.3, 1, 1.7, 2];

function shapeGeometryOf(points: Float64Array): ShapeGeometry {
  const vectors: Vector2[] = [];
  for (let i = 0; i < points.length; i += 2) vectors.push(new Vector2(points[i], points[i + 1]));
  return new ShapeGeometry(new Shape(vectors));
}

/** The triangles of an indexed geometry as lists of corner coordinates (x, y), in their order. */
function triangleCorners(geometry: ShapeGeometry | MorphShapeGeometry): number[][] {
  const position = geometry.getAttribute("position") as BufferAttribute;
  const index = geometry.getIndex()!;
  const out: number[][] = [];
  for (let f = 0; f < index.count; f += 3) {
    const corners: number[] = [];
    for (let c = 0; c < 3; c++)
      corners.push(position.getX(index.getX(f + c)), position.getY(index.getX(f + c)));
    out.push(corners);
  }
  return out;
}

describe("MorphLineGeometry", () => {
  for (const method of ["linear", "vector", "intrinsic", "feature-spline"] as MorphMethodName[]) {
    it(`${method}: the vertices are core's frameAt(t) (double in points, float32 in the attribute), z = the plane`, () => {
      const morph = new Morph(keys, { closed: true, method });
      const reference = new Morph(keys, { closed: true, method });
      const geometry = new MorphLineGeometry(morph, 0, { z: 0.5 });
      for (const t of TIMES) {
        geometry.setTime(t);
        const expected = reference.frameAt(t).points;
        expect(geometry.time).toBe(t);
        expect(geometry.points.length).toBe(expected.length);
        for (let i = 0; i < expected.length; i++)
          expect(Math.abs(geometry.points[i]! - expected[i]!)).toBeLessThanOrEqual(1e-12);
        const position = geometry.getAttribute("position") as BufferAttribute;
        expect(position.count).toBe(expected.length / 2);
        for (let v = 0; v < position.count; v++) {
          expect(position.getX(v)).toBe(Math.fround(geometry.points[2 * v]!));
          expect(position.getY(v)).toBe(Math.fround(geometry.points[2 * v + 1]!));
          expect(position.getZ(v)).toBe(0.5);
        }
        expect(geometry.boundingSphere).toBeNull();
      }
    });
  }

  it("an open morph too; the keyframes come back exactly; playback reuses one array (no allocation per frame)", () => {
    const open = new Morph(keys, { closed: false, method: "vector" });
    const geometry = new MorphLineGeometry(open);
    const array = geometry.points;
    geometry.setTime(2);
    expect(geometry.points).toBe(array);
    expect(Array.from(geometry.points)).toEqual(arrow.flat());
    geometry.setTime(0.8);
    expect(geometry.points).toBe(array);
  });
});

describe("MorphShapeGeometry", () => {
  for (const method of ["linear", "intrinsic", "feature-spline"] as MorphMethodName[]) {
    it(`${method}: the triangles three's ShapeGeometry makes of the same in-between, corner for corner`, () => {
      const morph = new Morph(keys, { closed: true, method });
      const geometry = new MorphShapeGeometry(morph);
      for (const t of TIMES) {
        geometry.setTime(t);
        const three = shapeGeometryOf(geometry.points);
        expect(triangleCorners(geometry)).toEqual(triangleCorners(three));
        // Vertex i is point i of the in-between (not reordered as ShapeGeometry's are).
        const position = geometry.getAttribute("position") as BufferAttribute;
        for (let v = 0; v < position.count; v++) {
          expect(position.getX(v)).toBe(Math.fround(geometry.points[2 * v]!));
          expect(position.getY(v)).toBe(Math.fround(geometry.points[2 * v + 1]!));
        }
        const normal = geometry.getAttribute("normal") as BufferAttribute;
        const uv = geometry.getAttribute("uv") as BufferAttribute;
        for (let v = 0; v < position.count; v++) {
          expect([normal.getX(v), normal.getY(v), normal.getZ(v)]).toEqual([0, 0, 1]);
          expect([uv.getX(v), uv.getY(v)]).toEqual([position.getX(v), position.getY(v)]);
        }
      }
    });
  }

  it("fills the whole outline: the triangles' areas add up to the polygon's area", () => {
    // The arrow counter-clockwise like the square: every in-between is a simple polygon.
    const ccwArrow = [arrow[0]!, ...arrow.slice(1).reverse()];
    const geometry = new MorphShapeGeometry(
      new Morph(
        [
          { time: 0, points: square },
          { time: 2, points: ccwArrow },
        ],
        { closed: true, method: "intrinsic" },
      ),
    );
    for (const t of TIMES) {
      geometry.setTime(t);
      const p = geometry.points;
      let polygon = 0;
      for (let i = 0; i < p.length / 2; i++) {
        const j = (i + 1) % (p.length / 2);
        polygon += p[2 * i]! * p[2 * j + 1]! - p[2 * j]! * p[2 * i + 1]!;
      }
      const filled = triangleCorners(geometry).reduce(
        (sum, [ax, ay, bx, by, cx, cy]) =>
          sum + Math.abs((bx! - ax!) * (cy! - ay!) - (cx! - ax!) * (by! - ay!)),
        0,
      );
      expect(Math.abs(filled - Math.abs(polygon))).toBeLessThan(1e-5);
    }
  });

  it("refuses an open morph", () => {
    expect(() => new MorphShapeGeometry(new Morph(keys, { closed: false, method: "linear" }))).toThrow(
      /needs a closed morph/,
    );
  });
});
