import { applyMat3, pointsCentre, transformPointsAbout } from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type GestureState,
  gestureTransform,
  typedAfterKey,
  typedNumber,
} from "../src/ffd/grabRotateScaleMath.js";
import { boxSelection, clickedSelection, FfdSelection } from "../src/state/ffdSelection.js";

const base: GestureState = {
  kind: "grab",
  axis: null,
  typed: "",
  motion: [0.25, -0.5, 1],
  turn: 0,
  factor: 1,
  view: [0, 0, -1],
};

describe("FFD selection model (state/ffdSelection.ts)", () => {
  it("click, shift-click and the primary point", () => {
    const selection = new FfdSelection();
    selection.set(clickedSelection(selection.indices, 4, false));
    selection.set(clickedSelection(selection.indices, 7, true));
    expect(selection.indices).toEqual([4, 7]);
    expect(selection.primary).toBe(7);
    selection.set(clickedSelection(selection.indices, 4, true));
    expect(selection.indices).toEqual([7]);
    expect(clickedSelection([1, 2], null, true)).toEqual([1, 2]);
    expect(clickedSelection([1, 2], null, false)).toEqual([]);
    selection.set([3, 3, 5]);
    expect(selection.indices).toEqual([3, 5]);
  });

  it("a box picks the points inside it (edges included, hidden points never), Shift adds", () => {
    const screen: ([number, number] | null)[] = [[10, 10], [50, 50], [100, 20], null, [30, 70]];
    expect(boxSelection([], screen, { x0: 0, y0: 0, x1: 50, y1: 50 }, false)).toEqual([0, 1]);
    // Corners in any order.
    expect(boxSelection([], screen, { x0: 50, y0: 50, x1: 0, y1: 0 }, false)).toEqual([0, 1]);
    expect(boxSelection([2], screen, { x0: 20, y0: 40, x1: 60, y1: 80 }, true)).toEqual([2, 1, 4]);
    expect(boxSelection([1], screen, { x0: 20, y0: 40, x1: 60, y1: 80 }, true)).toEqual([1, 4]);
    expect(boxSelection([2], screen, { x0: 200, y0: 200, x1: 300, y1: 300 }, false)).toEqual([]);
  });

  it("a box selection is exactly the points inside (property)", () => {
    const point = fc.option(fc.tuple(fc.integer({ min: 0, max: 400 }), fc.integer({ min: 0, max: 400 })), {
      nil: null,
    });
    fc.assert(
      fc.property(
        fc.array(point, { maxLength: 30 }),
        fc.record({
          x0: fc.integer({ min: 0, max: 400 }),
          y0: fc.integer({ min: 0, max: 400 }),
          x1: fc.integer({ min: 0, max: 400 }),
          y1: fc.integer({ min: 0, max: 400 }),
        }),
        (screen, box) => {
          const picked = boxSelection([], screen, box, false);
          screen.forEach((p, i) => {
            const inside =
              p !== null &&
              p[0] >= Math.min(box.x0, box.x1) &&
              p[0] <= Math.max(box.x0, box.x1) &&
              p[1] >= Math.min(box.y0, box.y1) &&
              p[1] <= Math.max(box.y0, box.y1);
            expect(picked.includes(i)).toBe(inside);
          });
        },
      ),
    );
  });
});

describe("G, R, S (grabRotateScaleMath.ts)", () => {
  it("typed text: digits, one point, '-' toggles the sign, Backspace", () => {
    let text = "";
    for (const key of ["0", ".", "5", ".", "-"]) text = typedAfterKey(text, key)!;
    expect(text).toBe("-0.5");
    expect(typedNumber(text)).toBe(-0.5);
    expect(typedAfterKey(text, "-")).toBe("0.5");
    expect(typedAfterKey(text, "Backspace")).toBe("-0.");
    expect(typedNumber("-0.")).toBe(-0);
    expect(typedNumber("-")).toBeNull();
    expect(typedNumber("")).toBeNull();
    expect(typedAfterKey("", "q")).toBeNull();
  });

  it("G X typed 0.5 moves by exactly 0.5 along x; without typing the mouse's motion, projected on the axis", () => {
    expect(gestureTransform({ ...base, axis: 0, typed: "0.5" }).translation).toEqual([0.5, 0, 0]);
    expect(gestureTransform({ ...base, axis: 2, typed: "-2" }).translation).toEqual([-0, -0, -2]);
    expect(gestureTransform(base).translation).toEqual([0.25, -0.5, 1]);
    expect(gestureTransform({ ...base, axis: 1 }).translation).toEqual([0, -0.5, 0]);
  });

  it("R Z typed 90 turns x into y about the centre; a free turn is about the view direction", () => {
    const { linear } = gestureTransform({ ...base, kind: "rotate", axis: 2, typed: "90" });
    const x = applyMat3(linear, [1, 0, 0]);
    expect(x[0]).toBeCloseTo(0, 15);
    expect(x[1]).toBeCloseTo(1, 15);
    // A free turn: the view direction is fixed by it.
    const free = gestureTransform({ ...base, kind: "rotate", turn: 0.7, view: [0.6, 0, -0.8] }).linear;
    const v = applyMat3(free, [0.6, 0, -0.8]);
    expect(v[0]).toBeCloseTo(0.6, 14);
    expect(v[2]).toBeCloseTo(-0.8, 14);
  });

  it("rotations about the selection's centre keep every distance to it (1e-12), scale 1 is the identity", () => {
    const vec = fc.tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
    );
    fc.assert(
      fc.property(
        fc.array(vec, { minLength: 1, maxLength: 8 }),
        fc.constantFrom<0 | 1 | 2 | null>(0, 1, 2, null),
        fc.double({ min: -720, max: 720, noNaN: true }),
        (list, axis, degrees) => {
          const points = list.flat();
          const all = list.map((_, i) => i);
          const centre = pointsCentre(points, all);
          const { linear, translation } = gestureTransform({
            ...base,
            kind: "rotate",
            axis,
            typed: String(Math.round(degrees * 1000) / 1000),
          });
          const out = transformPointsAbout(points, all, centre, linear, translation);
          for (const i of all) {
            const before = Math.hypot(...[0, 1, 2].map((a) => points[3 * i + a]! - centre[a]!));
            const after = Math.hypot(...[0, 1, 2].map((a) => out[3 * i + a]! - centre[a]!));
            expect(Math.abs(after - before)).toBeLessThanOrEqual(1e-12 * (1 + before));
          }
          const one = gestureTransform({ ...base, kind: "scale", axis, typed: "1" });
          const same = transformPointsAbout(points, all, centre, one.linear, one.translation);
          expect(same.every((v, i) => v === points[i])).toBe(true);
        },
      ),
    );
  });

  it("S Y typed 2 scales y alone; S from the mouse is uniform", () => {
    expect(gestureTransform({ ...base, kind: "scale", axis: 1, typed: "2" }).linear).toEqual([
      1, 0, 0, 0, 2, 0, 0, 0, 1,
    ]);
    expect(gestureTransform({ ...base, kind: "scale", factor: 1.5 }).linear).toEqual([
      1.5, 0, 0, 0, 1.5, 0, 0, 0, 1.5,
    ]);
  });
});
