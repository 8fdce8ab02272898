import fc from "fast-check";
import svgpath from "svgpath";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  arcToCubics,
  bezierPointAt,
  composeAffine,
  flattenPathSegments,
  type PathSegment,
  parseSvgPathData,
  parseSvgTransform,
  transformPathSegments,
} from "../src/index.js";
import { expectClose } from "./helpers.js";

const flat = (segments: PathSegment[]) => segments.map((s) => [s.command, ...s.values]);

/** svgpath's normal form (abs, unshort, unarc) with H and V written as L, as parseSvgPathData writes them. */
function svgpathReference(d: string): (string | number)[][] {
  const path = svgpath(d).abs().unshort().unarc().abs();
  const out: (string | number)[][] = [];
  let x = 0;
  let y = 0;
  let startX = 0;
  let startY = 0;
  for (const segment of path.segments as (string | number)[][]) {
    const [command, ...v] = segment as [string, ...number[]];
    if (command === "H") {
      x = v[0]!;
      out.push(["L", x, y]);
    } else if (command === "V") {
      y = v[0]!;
      out.push(["L", x, y]);
    } else if (command === "Z") {
      out.push(["Z"]);
      [x, y] = [startX, startY];
    } else {
      out.push([command, ...v]);
      [x, y] = [v[v.length - 2]!, v[v.length - 1]!];
      if (command === "M") [startX, startY] = [x, y];
    }
  }
  return out;
}

/** Without lines of zero length (svgpath writes an arc between equal end points as one, SVG 2 B.2.5 omits it). */
function withoutEmptyLines(segments: (string | number)[][]): (string | number)[][] {
  return segments.filter((s, i) => {
    const before = segments[i - 1];
    return !(s[0] === "L" && before && before.length > 2 && s[1] === before.at(-2) && s[2] === before.at(-1));
  });
}

function expectSameSegments(
  actualIn: (string | number)[][],
  expectedIn: (string | number)[][],
  tolerance: number,
) {
  const actual = withoutEmptyLines(actualIn);
  const expected = withoutEmptyLines(expectedIn);
  expect(actual.map((s) => s[0])).toEqual(expected.map((s) => s[0]));
  actual.forEach((s, i) => {
    expectClose(s.slice(1) as number[], expected[i]!.slice(1) as number[], tolerance);
  });
}

describe("parseSvgPathData: every command to absolute M, L, Q, C, Z", () => {
  it("reads each command, relative and absolute, with exact values", () => {
    expect(flat(parseSvgPathData("M10 20 l5 5 H0 v-3 h2 V1 z m1 1 L2 2"))).toEqual([
      ["M", 10, 20],
      ["L", 15, 25],
      ["L", 0, 25],
      ["L", 0, 22],
      ["L", 2, 22],
      ["L", 2, 1],
      ["Z"],
      ["M", 11, 21],
      ["L", 2, 2],
    ]);
    // S reflects the previous C's second control point; T the previous Q's control point.
    expect(flat(parseSvgPathData("M0 0 C1 2 3 4 5 6 s1 1 2 2 Q1 1 2 0 t2 0 T6 0"))).toEqual([
      ["M", 0, 0],
      ["C", 1, 2, 3, 4, 5, 6],
      ["C", 7, 8, 6, 7, 7, 8],
      ["Q", 1, 1, 2, 0],
      ["Q", 3, -1, 4, 0],
      ["Q", 5, 1, 6, 0],
    ]);
    // S after a non-C and T after a non-Q take the current point as the first control point.
    expect(flat(parseSvgPathData("M0 0 L1 1 S2 2 3 3 L4 4 T5 5"))).toEqual([
      ["M", 0, 0],
      ["L", 1, 1],
      ["C", 1, 1, 2, 2, 3, 3],
      ["L", 4, 4],
      ["Q", 4, 4, 5, 5],
    ]);
  });

  it("reads the grammar's compact forms: implicit commands, signs, dots, exponents, packed flags", () => {
    expect(flat(parseSvgPathData("M.5.5-1-1 1e1,2E-1"))).toEqual([
      ["M", 0.5, 0.5],
      ["L", -1, -1],
      ["L", 10, 0.2],
    ]);
    expect(flat(parseSvgPathData("m1 1 2 2"))).toEqual([
      ["M", 1, 1],
      ["L", 3, 3],
    ]);
    // "a1 1 0 011 1": flags 0 and 1 written without separators, then the end point (1, 1) relative.
    const packed = parseSvgPathData("M0 0a1 1 0 011 1");
    expect(packed).toHaveLength(2);
    expect(packed[1]!.values.slice(-2)).toEqual([1, 1]);
  });

  it("refuses what is not path data, naming the character", () => {
    const refuse = (d: string, message: RegExp) => {
      expect(() => parseSvgPathData(d)).toThrow(AnimlabInputError);
      expect(() => parseSvgPathData(d)).toThrow(message);
    };
    refuse("M0 0 L NaN 5", /^d at character 7 must be a number; got "NaN 5"$/);
    refuse("L0 0", /^d at character 0 must be a moveto command \(M or m\) first/);
    refuse("M0 0 A1 1 0 2 0 3 3", /^d at character 12 must be an arc flag, 0 or 1/);
    refuse("M0 0 Z 5", /^d at character 7 must be a path command letter/);
    expect(parseSvgPathData("")).toEqual([]);
    expect(parseSvgPathData("M0 0 L1e400 0")[1]!.values[0]).toBe(Number.POSITIVE_INFINITY);
  });

  it("agrees with svgpath (abs, unshort, unarc) on random paths of every command, to 1e-9, property", () => {
    const n = fc.integer({ min: -50, max: 50 });
    // Radius 0 (a line) or large enough never to be scaled up: a scaled arc is an exact half turn,
    // which rounding puts in 2 or 3 pieces (svgpath takes 3 where the 1e-9 margin gives 2); the
    // scaled case is checked exactly in arcToCubics's test.
    const radius = fc.oneof(fc.constant(0), fc.integer({ min: 1000, max: 2000 }));
    const command = fc.oneof(
      fc.tuple(fc.constantFrom("L", "l", "M", "m", "T", "t"), n, n).map(([c, a, b]) => `${c}${a} ${b}`),
      fc.tuple(fc.constantFrom("H", "h", "V", "v"), n).map(([c, a]) => `${c}${a}`),
      fc.tuple(fc.constantFrom("C", "c"), n, n, n, n, n, n).map(([c, ...v]) => `${c}${v.join(" ")}`),
      fc.tuple(fc.constantFrom("S", "s", "Q", "q"), n, n, n, n).map(([c, ...v]) => `${c}${v.join(" ")}`),
      fc
        .tuple(
          fc.constantFrom("A", "a"),
          radius,
          radius,
          fc.integer({ min: -180, max: 360 }),
          fc.boolean(),
          fc.boolean(),
          n,
          n,
        )
        .map(
          ([c, rx, ry, phi, large, sweep, x, y]) => `${c}${rx} ${ry} ${phi} ${+large} ${+sweep} ${x} ${y}`,
        ),
      fc.constant("Z"),
    );
    fc.assert(
      fc.property(n, n, fc.array(command, { minLength: 1, maxLength: 12 }), (x, y, commands) => {
        const d = `M${x} ${y} ${commands.join(" ")}`;
        expectSameSegments(flat(parseSvgPathData(d)), svgpathReference(d), 1e-9);
      }),
    );
  });
});

describe("arcToCubics: SVG 2 B.2.4 endpoint arcs", () => {
  it("a half circle in two quarter cubics ending exactly at the end point, on the circle within 2.7e-4 r", () => {
    const cubics = arcToCubics(0, 0, 10, 10, 0, 0, 1, 20, 0);
    expect(cubics).toHaveLength(2);
    expect(cubics[1]!.slice(4)).toEqual([20, 0]);
    expectClose(cubics[0]!.slice(4), [10, -10], 1e-12);
    const p = [0, 0];
    let start = [0, 0];
    for (const c of cubics) {
      for (let j = 0; j <= 16; j++) {
        bezierPointAt([...start, ...c], j / 16, p);
        expect(Math.abs(Math.hypot(p[0]! - 10, p[1]!) - 10)).toBeLessThan(2.7e-3);
      }
      start = c.slice(4);
    }
    // Sweep 1 runs the positive angle direction (clockwise on screen, y down): through (10, -10).
    // Radii too small are scaled up (B.2.5): the same half circle.
    expectClose(arcToCubics(0, 0, 1, 1, 0, 0, 1, 20, 0)[0]!.slice(4), [10, -10], 1e-12);
    expect(arcToCubics(0, 0, 0, 5, 0, 0, 1, 20, 0)).toEqual([[20, 0]]);
    expect(arcToCubics(3, 4, 5, 5, 0, 1, 1, 3, 4)).toEqual([]);
  });
});

describe("parseSvgTransform and transformPathSegments", () => {
  it("composes the list left to right (the rightmost applies first), rotate about a centre", () => {
    expectClose(parseSvgTransform("translate(100 200) scale(2)"), [2, 0, 0, 2, 100, 200], 1e-15);
    expectClose(parseSvgTransform("matrix(1 2 3 4 5 6)"), [1, 2, 3, 4, 5, 6], 0);
    // rotate(90, 10, 0) maps (20, 0) to (10, 10).
    const m = parseSvgTransform("rotate(90 10 0)");
    const [segment] = transformPathSegments([{ command: "M", values: [20, 0] }], m);
    expectClose(segment!.values, [10, 10], 1e-12);
    expectClose(parseSvgTransform("skewX(45)"), [1, 0, 1, 1, 0, 0], 1e-15);
    expect(parseSvgTransform(" ")).toEqual([1, 0, 0, 1, 0, 0]);
    expect(() => parseSvgTransform("rotate(nan)")).toThrow(
      /^transform rotate\(nan\) must be 1 or 3 finite numbers/,
    );
    expect(() => parseSvgTransform("wobble(2)")).toThrow(/^transform must be a list of matrix/);
  });

  it("agrees with svgpath's transform on path points, property", () => {
    const v = fc.integer({ min: -20, max: 20 });
    fc.assert(
      fc.property(v, v, v, v, fc.integer({ min: -180, max: 180 }), (a, b, c, d, angle) => {
        const transform = `translate(${a} ${b}) rotate(${angle} ${c} ${d}) scale(${(a % 3) + 4} 2) skewY(${b})`;
        const path = `M${a} ${b} L${c} ${d} C1 2 3 4 5 6 Q7 8 9 10`;
        const ours = transformPathSegments(parseSvgPathData(path), parseSvgTransform(transform));
        expectSameSegments(flat(ours), svgpathReference(svgpath(path).transform(transform).toString()), 1e-9);
        // composeAffine is associative with the list's order.
        const m = composeAffine(
          parseSvgTransform(`translate(${a} ${b})`),
          parseSvgTransform(`rotate(${angle} ${c} ${d})`),
        );
        expectClose(m, parseSvgTransform(`translate(${a} ${b}) rotate(${angle} ${c} ${d})`), 1e-12);
      }),
    );
  });
});

describe("flattenPathSegments", () => {
  it("keeps segment ends as corners, samples Béziers at j / N, closes on Z or on return to the start", () => {
    const [outline] = flattenPathSegments(parseSvgPathData("M0 0 Q50 100 100 0 Z"), { tolerance: 0.1 });
    const n = outline!.xy.length / 2 - 1;
    expect(outline!.closed).toBe(true);
    expect(outline!.corners).toEqual([0, n]);
    // B(t) = (100 t, 200 t (1 - t)) at t = j / n.
    for (let j = 0; j <= n; j++)
      expectClose(outline!.xy.slice(2 * j, 2 * j + 2), [(100 * j) / n, 200 * (j / n) * (1 - j / n)], 1e-12);
    const square = flattenPathSegments(parseSvgPathData("M0 0 L1 0 L1 1 L0 0 M5 5 L5 5 M7 7 L8 8"), {
      tolerance: 1,
    });
    expect(square.map((s) => [s.xy, s.closed, s.corners])).toEqual([
      [[0, 0, 1, 0, 1, 1], true, [0, 1, 2]],
      [[7, 7, 8, 8], false, [0, 1]],
    ]);
    expect(() => flattenPathSegments(parseSvgPathData("M0 0 L1e400 0"), { tolerance: 1 })).toThrow(
      /^segments\[1\] \(L\) must be a finite number; got Infinity/,
    );
    expect(() =>
      flattenPathSegments(parseSvgPathData("M0 0 L1 0 L2 0"), { tolerance: 1, maxPoints: 2 }),
    ).toThrow(AnimlabInputError);
  });
});
