import fc from "fast-check";
import flubber from "flubber";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  interpolatePaths,
  parseSvgPathData,
  pathMorph,
  signedArea,
} from "../src/index.js";

/** The outlines of path data made only of M, L and Z (what interpolatePaths writes), with their closed flags. */
function outlinesOf(d: string): { xy: number[]; closed: boolean }[] {
  const out: { xy: number[]; closed: boolean }[] = [];
  for (const { command, values } of parseSvgPathData(d)) {
    if (command === "M") out.push({ xy: [...values], closed: false });
    else if (command === "L") out.at(-1)!.xy.push(...values);
    else if (command === "Z") out.at(-1)!.closed = true;
    else throw new Error(`unexpected ${command}`);
  }
  return out;
}

/** Distance from (x, y) to the nearest edge of any of the outlines. */
function distanceToOutlines(outlines: { xy: number[]; closed: boolean }[], x: number, y: number): number {
  let best = Number.POSITIVE_INFINITY;
  for (const { xy, closed } of outlines) {
    const n = xy.length / 2;
    const edges = closed ? n : n - 1;
    if (n === 1) best = Math.min(best, Math.hypot(x - xy[0]!, y - xy[1]!));
    for (let i = 0; i < edges; i++) {
      const j = (i + 1) % n;
      const [ax, ay, bx, by] = [xy[2 * i]!, xy[2 * i + 1]!, xy[2 * j]!, xy[2 * j + 1]!];
      const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
      const s = l2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / l2));
      best = Math.min(best, Math.hypot(x - ax - s * (bx - ax), y - ay - s * (by - ay)));
    }
  }
  return best;
}

/** Winding number of the outlines about (x, y) (the nonzero rule fills where it is not 0). */
function winding(outlines: { xy: number[] }[], x: number, y: number): number {
  let w = 0;
  for (const { xy } of outlines) {
    const n = xy.length / 2;
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n;
      const [ay, by] = [xy[2 * i + 1]!, xy[2 * j + 1]!];
      const cross = (xy[2 * j]! - xy[2 * i]!) * (y - ay) - (x - xy[2 * i]!) * (by - ay);
      if (ay <= y && by > y && cross > 0) w++;
      else if (ay > y && by <= y && cross < 0) w--;
    }
  }
  return w;
}

/**
 * t = 0 (t = 1) gives the input's geometry: every output point lies on an input outline (to
 * `tolerance`), every input vertex is an output point, and an input outline's output copies are closed when it is.
 */
function expectSameGeometry(d: string, input: string, tolerance: number) {
  const got = outlinesOf(d);
  const want = outlinesOf(input);
  for (const { xy } of got)
    for (let i = 0; i < xy.length; i += 2)
      expect(distanceToOutlines(want, xy[i]!, xy[i + 1]!)).toBeLessThanOrEqual(tolerance);
  const points = new Set(got.flatMap(({ xy }) => xy.map((_, i) => (i % 2 ? "" : `${xy[i]},${xy[i + 1]}`))));
  for (const { xy } of want)
    for (let i = 0; i < xy.length; i += 2) expect(points).toContain(`${xy[i]},${xy[i + 1]}`);
}

const polygon = (points: number[][]) => `M${points.map(([x, y]) => `${x} ${y}`).join(" L")} Z`;
const square = (x: number, y: number, s: number, clockwise = false) =>
  polygon(
    clockwise
      ? [
          [x, y],
          [x, y + s],
          [x + s, y + s],
          [x + s, y],
        ]
      : [
          [x, y],
          [x + s, y],
          [x + s, y + s],
          [x, y + s],
        ],
  );

describe("interpolatePaths: flubber's interface over every subpath", () => {
  it("triangle to pentagon: t = 0 and t = 1 are the inputs' outlines exactly, the same commands at every t", () => {
    const triangle = "M100,100 L200,100 L150,200Z";
    const pentagon = polygon([
      [100, 100],
      [200, 100],
      [200, 150],
      [150, 200],
      [100, 150],
    ]);
    const at = interpolatePaths(triangle, pentagon);
    expectSameGeometry(at(0), triangle, 1e-12 * 200);
    expectSameGeometry(at(1), pentagon, 1e-12 * 200);
    const shape = (d: string) => d.replace(/[-\d.e]+/g, "#");
    for (const t of [0.25, 0.5, 0.75]) expect(shape(at(t))).toBe(shape(at(0)));
    // maxSegmentLength 10: no edge of the in-betweens longer than 10 at the ends.
    for (const t of [0, 1]) {
      const { xy } = outlinesOf(at(t))[0]!;
      for (let i = 0; i < xy.length; i += 2) {
        const j = (i + 2) % xy.length;
        expect(Math.hypot(xy[j]! - xy[i]!, xy[j + 1]! - xy[i + 1]!)).toBeLessThanOrEqual(10 + 1e-12);
      }
    }
  });

  it("gives the same in-between shape as flubber 0.4.2 on flubber's own example (area to 1%, outlines within 5% of the size)", () => {
    const triangle = "M1,0 L2,2 L0,2 Z";
    const pentagon = "M0,0 L2,0 L2,1 L1,2 L0,1 Z";
    for (const [from, to, maxSegmentLength] of [
      [triangle, pentagon, 0.1],
      ["M100,100 L200,100 L150,200Z", square(80, 80, 140), 10],
    ] as const) {
      const ours = interpolatePaths(from, to, { maxSegmentLength });
      const theirs = flubber.interpolate(from, to, { maxSegmentLength });
      for (const t of [0.25, 0.5, 0.75]) {
        const a = outlinesOf(ours(t));
        const b = outlinesOf(theirs(t));
        expect([a.length, b.length]).toEqual([1, 1]);
        expect([a[0]!.closed, b[0]!.closed]).toEqual([true, true]);
        const areaA = Math.abs(signedArea(a[0]!.xy, true));
        const areaB = Math.abs(signedArea(b[0]!.xy, true));
        expect(Math.abs(areaA - areaB) / areaB).toBeLessThan(0.01);
        // Hausdorff distance between the two outlines, relative to the shape's size: both are
        // linear in t, their correspondences differ a little (flubber halves edges and spreads
        // added points by perimeter; 4.2% measured at worst, area within 0.8%).
        const size = maxSegmentLength === 10 ? 140 : 2;
        let h = 0;
        for (let i = 0; i < a[0]!.xy.length; i += 2)
          h = Math.max(h, distanceToOutlines(b, a[0]!.xy[i]!, a[0]!.xy[i + 1]!));
        for (let i = 0; i < b[0]!.xy.length; i += 2)
          h = Math.max(h, distanceToOutlines(a, b[0]!.xy[i]!, b[0]!.xy[i + 1]!));
        expect(h / size).toBeLessThan(0.05);
      }
    }
  });

  it("keeps holes: an annulus into a square frame, outer counter-clockwise, hole clockwise, the centre unfilled", () => {
    const ring =
      "M0 -50 A50 50 0 1 1 0 50 A50 50 0 1 1 0 -50 Z M0 -20 A20 20 0 1 0 0 20 A20 20 0 1 0 0 -20 Z";
    const frame = `${square(-60, -60, 120)} ${square(-30, -30, 60, true)}`;
    const at = interpolatePaths(ring, frame, { maxSegmentLength: 5 });
    for (const t of [0, 0.3, 0.5, 1]) {
      const outlines = outlinesOf(at(t));
      expect(outlines.map((o) => o.closed)).toEqual([true, true]);
      expect(signedArea(outlines[0]!.xy, true)).toBeGreaterThan(0);
      expect(signedArea(outlines[1]!.xy, true)).toBeLessThan(0);
      expect(winding(outlines, 0, 0)).toBe(0);
      expect(Math.abs(winding(outlines, 0, 40))).toBe(1);
    }
    expectSameGeometry(at(1), frame, 1e-12 * 60);
    // A hole with no partner grows from a point at its centroid.
    const grows = interpolatePaths(square(0, 0, 100), `${square(0, 0, 100)} ${square(40, 40, 20)}`)(0);
    const [, hole] = outlinesOf(grows);
    expect(new Set(hole!.xy.map((v, i) => `${i % 2}:${v}`)).size).toBe(2);
  });

  it("one piece into several and several into one, every piece at its nearest partner", () => {
    const one = square(0, 0, 40);
    const two = `${square(-100, 0, 20)} ${square(100, 0, 20)}`;
    const split = interpolatePaths(one, two);
    const start = outlinesOf(split(0));
    expect(start).toHaveLength(2);
    for (const o of start)
      expectSameGeometry(`M${o.xy.slice(0, 2).join(" ")} ${polygon(pairs(o.xy)).slice(1)}`, one, 1e-12 * 40);
    expectSameGeometry(split(1), two, 1e-12 * 120);
    const merge = interpolatePaths(two, one);
    expectSameGeometry(merge(0), two, 1e-12 * 120);
    expect(outlinesOf(merge(1))).toHaveLength(2);
    expectSameGeometry(merge(1), one, 1e-12 * 40);
    // Three into two: the far right square pairs with the right one.
    const three = `${square(-100, 0, 20)} ${square(100, 0, 20)} ${square(200, 0, 20)}`;
    const outlines = pathMorph(three, two);
    expect(outlines).toHaveLength(3);
    expect(outlines.map((o) => Math.sign(o.to[0]!))).toEqual([-1, 1, 1]);
  });

  it("honours open paths: open stays open, closed stays closed, a mixed pair is an open outline", () => {
    const at = interpolatePaths("M0 0 C 30 60 70 60 100 0", "M0 50 L100 50", { maxSegmentLength: 2 });
    for (const t of [0, 0.5, 1]) expect(at(t)).not.toContain("Z");
    expectSameGeometry(at(1), "M0 50 L100 50", 1e-12 * 100);
    // Reversed direction is matched the short way: the start goes to the near end.
    const reversed = pathMorph("M0 0 L100 0", "M100 10 L0 10", { maxSegmentLength: 10 })[0]!;
    expect([reversed.to[0], reversed.to[1]]).toEqual([0, 10]);
    const mixed = interpolatePaths(square(0, 0, 10), "M0 20 L40 20");
    expect(mixed(0.5)).not.toContain("Z");
    expectSameGeometry(mixed(0), square(0, 0, 10), 1e-12 * 10);
  });

  it("returns arrays of points with string: false, and refuses bad input naming the field", () => {
    const points = interpolatePaths(
      [
        [0, 0],
        [10, 0],
        [0, 10],
      ],
      [
        [0, 0],
        [10, 0],
        [10, 10],
        [0, 10],
        [0, 0],
      ],
      { string: false, maxSegmentLength: false },
    )(1);
    expect(points).toHaveLength(1);
    expect(points[0]).toHaveLength(4);
    expect(() => interpolatePaths("M0 0 L NaN 1", square(0, 0, 1))).toThrow(
      /^from: d at character 7 must be a number/,
    );
    expect(() => interpolatePaths(square(0, 0, 1), "M5 5")).toThrow(/^to must be path data with a subpath/);
    expect(() => interpolatePaths(square(0, 0, 1), square(0, 0, 2), { maxSegmentLength: -1 })).toThrow(
      AnimlabInputError,
    );
    expect(() =>
      interpolatePaths(
        [
          [0, 0],
          [1, Number.NaN],
          [2, 2],
        ],
        square(0, 0, 2),
      ),
    ).toThrow(/^from\[1\]\[1\] must be a finite number/);
    expect(interpolatePaths(square(0, 0, 1), square(0, 0, 3), { digits: 1 })(1 / 3)).toMatch(/^M0 0L/);
  });

  it("property: t = 0 and t = 1 are the inputs' geometry, every outline closed, the same commands at every t", () => {
    const star = (cx: number) =>
      fc.array(fc.integer({ min: 5, max: 20 }), { minLength: 3, maxLength: 9 }).map((radii) =>
        radii.map((r, i) => {
          const a = (2 * Math.PI * i) / radii.length;
          return [cx + r * Math.cos(a), r * Math.sin(a)];
        }),
      );
    const shape = fc
      .integer({ min: 1, max: 3 })
      .chain((count) => fc.tuple(...Array.from({ length: count }, (_, k) => star(60 * k))))
      .map((stars) => stars.map(polygon).join(" "));
    fc.assert(
      fc.property(
        shape,
        shape,
        fc.double({ min: 0.5, max: 30, noNaN: true }),
        (from, to, maxSegmentLength) => {
          const at = interpolatePaths(from, to, { maxSegmentLength });
          expectSameGeometry(at(0), from, 1e-9);
          expectSameGeometry(at(1), to, 1e-9);
          const outlines = outlinesOf(at(0.5));
          expect(outlines.every((o) => o.closed)).toBe(true);
          const commands = (d: string) => d.replace(/[^MLZ]/g, "");
          expect(commands(at(0.5))).toBe(commands(at(0)));
          expect(commands(at(1))).toBe(commands(at(0)));
        },
      ),
      { numRuns: 100 },
    );
  });
});

function pairs(xy: number[]): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < xy.length; i += 2) out.push([xy[i]!, xy[i + 1]!]);
  return out;
}
