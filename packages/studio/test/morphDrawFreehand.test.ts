import { simplifyPolyline } from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { freehandOutline } from "../src/morph/drawFreehand.js";

// Freehand strokes (drawFreehand.ts) are simplified by core's simplifyPolyline to the point
// budget: the studio keeps the indices core chose, in stroke order, of the pointer's positions.

type Point = [number, number];

/** A circle of radius 50 sampled at n positions, as a pointer drawing it would report. */
const circle = (n: number): Point[] =>
  Array.from({ length: n }, (_, i) => [
    50 * Math.cos((2 * Math.PI * i) / n),
    50 * Math.sin((2 * Math.PI * i) / n),
  ]);

describe("freehandOutline", () => {
  it("keeps the points core's simplifyPolyline chooses, at most the budget", () => {
    const stroke = circle(200);
    const outline = freehandOutline(stroke, { budget: 12, closed: true })!;
    expect(outline).toHaveLength(12);
    const kept = simplifyPolyline(stroke.flat(), { closed: true, maxPoints: 12 });
    expect(outline).toEqual(Array.from(kept, (i) => stroke[i]));
  });

  it("drops a pointer at rest (repeated positions) and a closed stroke's return to its start", () => {
    const stroke: Point[] = [
      [0, 0],
      [0, 0],
      [10, 0],
      [10, 0],
      [10, 10],
      [0, 10],
      [0, 0],
    ];
    expect(freehandOutline(stroke, { budget: 24, closed: true })).toEqual([
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ]);
  });

  it("a tolerance drops points on a straight stretch; a click is no outline", () => {
    const line: Point[] = Array.from({ length: 50 }, (_, i) => [i, 0]);
    expect(freehandOutline(line, { budget: 24, closed: false, tolerance: 0.01 })).toEqual([
      [0, 0],
      [49, 0],
    ]);
    expect(freehandOutline([[3, 4]], { budget: 24, closed: true })).toBeNull();
    expect(
      freehandOutline(
        [
          [3, 4],
          [3, 4],
        ],
        { budget: 24, closed: false },
      ),
    ).toBeNull();
  });

  it("any stroke: at most the budget, every kept point a sample, in stroke order (property)", () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -500, max: 500 }), fc.integer({ min: -500, max: 500 })), {
          minLength: 3,
          maxLength: 120,
        }),
        fc.integer({ min: 3, max: 40 }),
        fc.boolean(),
        (samples, budget, closed) => {
          const stroke = samples as Point[];
          const outline = freehandOutline(stroke, { budget, closed });
          if (outline === null) return;
          expect(outline.length).toBeLessThanOrEqual(budget);
          expect(outline.length).toBeGreaterThanOrEqual(closed ? 3 : 2);
          let from = 0;
          for (const p of outline) {
            const at = stroke.findIndex((q, i) => i >= from && q[0] === p[0] && q[1] === p[1]);
            expect(at).toBeGreaterThanOrEqual(from);
            from = at + 1;
          }
        },
      ),
    );
  });
});
