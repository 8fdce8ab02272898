import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { AnimlabInputError, nearestEdge } from "../src/index.js";

/** The unit square's corners, counter-clockwise: edges 0 bottom, 1 right, 2 top, 3 left (closing). */
const SQUARE = [0, 0, 10, 0, 10, 10, 0, 10];

describe("nearestEdge", () => {
  it("finds the edge under a point near each side of a closed square, with u and the foot point", () => {
    expect(nearestEdge(SQUARE, true, [5, -1])).toEqual({ edge: 0, u: 0.5, point: [5, 0], distance: 1 });
    expect(nearestEdge(SQUARE, true, [10.5, 2])).toEqual({ edge: 1, u: 0.2, point: [10, 2], distance: 0.5 });
    expect(nearestEdge(SQUARE, true, [7.5, 9])).toEqual({ edge: 2, u: 0.25, point: [7.5, 10], distance: 1 });
    // The closing edge (point 3 back to point 0) exists only for a closed outline.
    expect(nearestEdge(SQUARE, true, [-2, 4])).toEqual({ edge: 3, u: 0.6, point: [0, 4], distance: 2 });
    const open = nearestEdge(SQUARE, false, [-2, 4]);
    expect(open.edge).toBe(0);
    expect(open.point).toEqual([0, 0]);
    expect(open.distance).toBeCloseTo(Math.hypot(2, 4), 14);
  });

  it("clamps to the segment: past an end the nearest point is the end vertex", () => {
    const line = [0, 0, 4, 0];
    expect(nearestEdge(line, false, [-3, 4])).toEqual({ edge: 0, u: 0, point: [0, 0], distance: 5 });
    expect(nearestEdge(line, false, [7, -4])).toEqual({ edge: 0, u: 1, point: [4, 0], distance: 5 });
  });

  it("takes the first of equally near edges (a query at a shared vertex gets the edge ending there)", () => {
    expect(nearestEdge(SQUARE, true, [11, -1]).edge).toBe(0);
    expect(nearestEdge(SQUARE, true, [10, 0])).toEqual({ edge: 0, u: 1, point: [10, 0], distance: 0 });
  });

  it("handles a zero-length edge (u = 0 at its point)", () => {
    const xy = [0, 0, 0, 0, 6, 0];
    expect(nearestEdge(xy, false, [0, 2])).toEqual({ edge: 0, u: 0, point: [0, 0], distance: 2 });
  });

  it("refuses fewer than two points, an odd coordinate count and a non-finite query", () => {
    expect(() => nearestEdge([1, 2], true, [0, 0])).toThrow(AnimlabInputError);
    expect(() => nearestEdge([0, 0, 1, 1, 2], true, [0, 0])).toThrow(AnimlabInputError);
    expect(() => nearestEdge(SQUARE, true, [Number.NaN, 0])).toThrow(/query/);
  });

  it("is no farther than any point of any edge, and its point is on its edge at u (random outlines)", () => {
    const coordinate = fc.double({ min: -1000, max: 1000, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate), { minLength: 2, maxLength: 12 }),
        fc.boolean(),
        fc.tuple(coordinate, coordinate),
        (points, closed, query) => {
          const xy = points.flat();
          const found = nearestEdge(xy, closed, query);
          const n = points.length;
          const edges = closed ? n : n - 1;
          expect(found.edge).toBeGreaterThanOrEqual(0);
          expect(found.edge).toBeLessThan(edges);
          expect(found.u).toBeGreaterThanOrEqual(0);
          expect(found.u).toBeLessThanOrEqual(1);
          const [ax, ay] = points[found.edge]!;
          const [bx, by] = points[(found.edge + 1) % n]!;
          const scale = 1e-9 * (1 + Math.hypot(bx - ax, by - ay) + Math.hypot(query[0], query[1]));
          expect(Math.abs(found.point[0] - (ax + found.u * (bx - ax)))).toBeLessThanOrEqual(scale);
          expect(Math.abs(found.point[1] - (ay + found.u * (by - ay)))).toBeLessThanOrEqual(scale);
          expect(found.distance).toBeCloseTo(
            Math.hypot(found.point[0] - query[0], found.point[1] - query[1]),
            9,
          );
          // Brute force: no point of 65 along every edge is nearer.
          let nearest = Number.POSITIVE_INFINITY;
          for (let i = 0; i < edges; i++) {
            const [px, py] = points[i]!;
            const [qx, qy] = points[(i + 1) % n]!;
            for (let k = 0; k <= 64; k++) {
              const t = k / 64;
              nearest = Math.min(
                nearest,
                Math.hypot(px + t * (qx - px) - query[0], py + t * (qy - py) - query[1]),
              );
            }
          }
          expect(nearest).toBeGreaterThanOrEqual(found.distance - scale);
        },
      ),
      { numRuns: 200 },
    );
  });
});
