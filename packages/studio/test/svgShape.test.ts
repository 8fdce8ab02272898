import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  bezierSubdivisions,
  checkSvgText,
  chooseShape,
  elementOutlines,
  fitIntoBox,
  type Point,
  SVG_IMPORT_LIMITS,
  SvgImportError,
  type SvgShapeElement,
} from "../src/morph/svgShape.js";

const shape = (
  tag: string,
  attributes: Record<string, string>,
  transforms: string[] = [],
  label = `<${tag}>`,
): SvgShapeElement => ({ tag, attributes, transforms, label });

const close = (actual: readonly Point[], expected: readonly Point[]) => {
  expect(actual.length).toBe(expected.length);
  actual.forEach((p, i) => {
    expect(p[0]).toBeCloseTo(expected[i]![0], 9);
    expect(p[1]).toBeCloseTo(expected[i]![1], 9);
  });
};

describe("elementOutlines: one shape element to flattened outlines", () => {
  it("reads a polygon, applying the ancestors' transform before the element's own", () => {
    const [outline] = elementOutlines(
      shape("polygon", { points: "0,0 10,0 10,5" }, ["translate(100 200)", "scale(2)"]),
    );
    // The element's scale(2) first, then the ancestor's translate.
    close(outline!.points, [
      [100, 200],
      [120, 200],
      [120, 210],
    ]);
    expect(outline!.closed).toBe(true);
    expect(outline!.corners).toEqual([0, 1, 2]);
  });

  it("flattens a cubic Bézier through its exact points, keeping the segment ends as corners", () => {
    const [outline] = elementOutlines(shape("path", { d: "M0 0 C 0 100 100 100 100 0 Z" }));
    const { points, corners, closed } = outline!;
    expect(closed).toBe(true);
    expect(corners).toEqual([0, points.length - 1]);
    expect(points[0]).toEqual([0, 0]);
    expect(points[points.length - 1]).toEqual([100, 0]);
    // Interior samples lie on B(t) = (300 t^2 - 200 t^3, 300 t (1 - t)) at t = j / n.
    const n = points.length - 1;
    expect(n).toBe(bezierSubdivisions([0, 0, 0, 100, 100, 100, 100, 0], 1e-3 * Math.hypot(100, 100)));
    for (let j = 1; j < n; j++) {
      const t = j / n;
      expect(points[j]![0]).toBeCloseTo(300 * t * t - 200 * t * t * t, 9);
      expect(points[j]![1]).toBeCloseTo(300 * t * (1 - t), 9);
    }
  });

  it("bounds the flattening error by the tolerance (Wang's formula), property", () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 8, maxLength: 8 }),
        fc.double({ min: 0.05, max: 5, noNaN: true }),
        (c, tolerance) => {
          const n = bezierSubdivisions(c, tolerance);
          fc.pre(n < 64);
          const at = (t: number): Point => {
            const u = 1 - t;
            return [
              u * u * u * c[0]! + 3 * u * u * t * c[2]! + 3 * u * t * t * c[4]! + t * t * t * c[6]!,
              u * u * u * c[1]! + 3 * u * u * t * c[3]! + 3 * u * t * t * c[5]! + t * t * t * c[7]!,
            ];
          };
          // Distance from the curve to the chord of its parameter interval, sampled finely.
          for (let j = 0; j < n; j++) {
            const a = at(j / n);
            const b = at((j + 1) / n);
            for (let k = 1; k < 8; k++) {
              const s = k / 8;
              const p = at((j + s) / n);
              const q = [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])];
              expect(Math.hypot(p[0] - q[0]!, p[1] - q[1]!)).toBeLessThanOrEqual(tolerance * (1 + 1e-9));
            }
          }
        },
      ),
    );
  });

  it("turns arcs (core arcToCubics) and circles into curves through the right points", () => {
    const [circle] = elementOutlines(shape("circle", { cx: "50", cy: "50", r: "20" }));
    expect(circle!.closed).toBe(true);
    expect(circle!.corners).toHaveLength(4);
    for (const [x, y] of circle!.points) expect(Math.abs(Math.hypot(x - 50, y - 50) - 20)).toBeLessThan(0.05);
    // The four arc ends, exact up to rounding.
    close(
      circle!.corners.map((c) => circle!.points[c]!),
      [
        [70, 50],
        [50, 70],
        [30, 50],
        [50, 30],
      ],
    );
  });

  it("makes shorthand curves explicit (core parseSvgPathData), and relative commands absolute", () => {
    const [outline] = elementOutlines(shape("path", { d: "m10 10 h10 v10 q5 5 10 0 t10 0" }));
    expect(outline!.closed).toBe(false);
    const ends = outline!.corners.map((c) => outline!.points[c]!);
    close(ends, [
      [10, 10],
      [20, 10],
      [20, 20],
      [30, 20],
      [40, 20],
    ]);
    // The T segment reflects the Q control point (25, 25) about (30, 20): (35, 15), so its
    // samples lie on x = 30 + 10 t, y = 20 - 10 t (1 - t).
    const inside = outline!.points.filter(([x]) => x > 30 && x < 40);
    expect(inside.length).toBeGreaterThan(0);
    for (const [x, y] of inside) {
      const t = (x - 30) / 10;
      expect(y).toBeCloseTo(20 - 10 * t * (1 - t), 9);
    }
  });

  it("reads rect (rounded too), ellipse and line", () => {
    close(elementOutlines(shape("rect", { x: "1", y: "2", width: "10", height: "4" }))[0]!.points, [
      [1, 2],
      [11, 2],
      [11, 6],
      [1, 6],
    ]);
    const rounded = elementOutlines(shape("rect", { width: "10", height: "10", rx: "2" }))[0]!;
    expect(rounded.corners).toHaveLength(8);
    const ellipse = elementOutlines(shape("ellipse", { rx: "30", ry: "10" }))[0]!;
    for (const [x, y] of ellipse.points)
      expect(Math.abs((x / 30) ** 2 + (y / 10) ** 2 - 1)).toBeLessThan(0.01);
    const line = elementOutlines(shape("line", { x1: "0", y1: "0", x2: "3", y2: "4" }))[0]!;
    expect(line).toEqual({
      points: [
        [0, 0],
        [3, 4],
      ],
      closed: false,
      corners: [0, 1],
    });
  });

  it("keeps every subpath; the chosen one of an element is its largest closed subpath", () => {
    const chosen = chooseShape([
      shape(
        "path",
        { d: "M0 0 L1 0 L1 1 Z M10 10 L40 10 L40 40 L10 40 Z M0 100 L500 100" },
        [],
        '<path id="p">',
      ),
    ]);
    expect(chosen.subpaths).toBe(3);
    expect(chosen.outline.points).toEqual([
      [10, 10],
      [40, 10],
      [40, 40],
      [10, 40],
    ]);
  });

  it("chooses the element with the largest extent among several", () => {
    const chosen = chooseShape([
      shape("rect", { width: "10", height: "10" }, [], "<rect> #1"),
      shape("circle", { r: "30" }, [], "<circle> #2"),
      shape("polygon", { points: "0,0 5,0 5,5" }, ["scale(3)"], "<polygon> #3"),
    ]);
    expect(chosen.label).toBe("<circle> #2");
    expect(chosen.of).toBe(3);
    expect(chosen.index).toBe(1);
    expect(chosen.candidates.map((c) => [c.label, c.outline.points.length])).toEqual([
      ["<rect> #1", 4],
      ["<circle> #2", chosen.outline.points.length],
      ["<polygon> #3", 3],
    ]);
  });

  it("refuses NaN and infinite coordinates, bad transforms, empty paths and too many points, naming the element", () => {
    const refuse = (element: SvgShapeElement, message: RegExp) => {
      expect(() => chooseShape([element])).toThrow(SvgImportError);
      expect(() => chooseShape([element])).toThrow(message);
    };
    refuse(
      shape("path", { d: "M0 0 L NaN 5" }, [], "<path> #1"),
      /^<path> #1: path data: d at character 7 must be a number; got "NaN 5"/,
    );
    refuse(shape("path", { d: "M0 0 L 1e400 5" }), /not a finite number/);
    refuse(shape("polygon", { points: "0,0 NaN,3 4,4" }), /points: "NaN" is not a finite number/);
    refuse(shape("polygon", { points: "0,0 1" }), /odd count/);
    refuse(shape("circle", { r: "NaN" }), /r="NaN" is not a finite number/);
    refuse(shape("path", { d: "" }), /empty path/);
    refuse(shape("path", { d: "M 5 5" }), /empty path/);
    refuse(shape("path", { d: "M0 0 L1 1" }, ["rotate(nan)"]), /transform="rotate\(nan\)"/);
    refuse(shape("path", { d: "M0 0 L1 1" }, ["wobble(2)"]), /cannot be read/);
    const many = Array.from({ length: 20 }, (_, i) => `${i},${i % 3}`).join(" ");
    expect(() =>
      elementOutlines(shape("polyline", { points: many }), { ...SVG_IMPORT_LIMITS, maxPoints: 10 }),
    ).toThrow(/more than 10 points/);
    expect(() => chooseShape([])).toThrow(/no <path>/);
  });
});

describe("checkSvgText: size and nesting caps before parsing", () => {
  it("refuses deep nesting, many elements and big files; comments and quotes do not count", () => {
    const deep = `<svg>${"<g>".repeat(10_000)}${"</g>".repeat(10_000)}</svg>`;
    expect(() => checkSvgText(deep, deep.length)).toThrow(/nested deeper than 64 levels/);
    const wide = `<svg>${"<path d='M0 0'/>".repeat(30)}</svg>`;
    expect(() => checkSvgText(wide, wide.length, { ...SVG_IMPORT_LIMITS, maxElements: 20 })).toThrow(
      /more than 20 elements/,
    );
    expect(() => checkSvgText("<svg/>", 3_000_000)).toThrow(/3000000 bytes, more than the 2000000/);
    const fine = `<?xml version="1.0"?><!-- <g><g><g> --><svg a="<g>"><g><path d="M0 0 L1 1"/></g><![CDATA[<g><g>]]></svg>`;
    expect(() => checkSvgText(fine, fine.length, { ...SVG_IMPORT_LIMITS, maxDepth: 2 })).not.toThrow();
  });
});

describe("checkSvgText: active content is refused before parsing", () => {
  it("refuses <script> and on… handlers anywhere, but not the same words inside values or comments", () => {
    const refused = (text: string, message: RegExp) =>
      expect(() => checkSvgText(text, text.length)).toThrow(message);
    refused("<svg><script>alert(1)</script></svg>", /contains a <script> element/);
    refused('<svg><svg:script xlink:href="x.js"/></svg>', /contains a <script> element/);
    refused('<svg onload="x()"><path d="M0 0"/></svg>', /<svg> has an event handler \(onload\)/);
    refused(
      '<svg>\n<image href="a.png"\n  ONERROR = "x()"/></svg>',
      /<image> has an event handler \(ONERROR\)/,
    );
    refused('<svg><g id="a"onclick="x()"/></svg>', /\(onclick\)/);
    const inert = `<svg><!-- <script> onload="x" --><path id="onion" d="M0 0 L1 1" data-note=' onclick=no'/><desc>the onload= text</desc></svg>`;
    expect(() => checkSvgText(inert, inert.length)).not.toThrow();
  });
});

describe("fitIntoBox: SVG (y down) into the keyframe's box (y up)", () => {
  it("scales uniformly to fit, centres and mirrors y", () => {
    const out = fitIntoBox(
      [
        [0, 0],
        [20, 0],
        [20, 10],
      ],
      { minX: 100, minY: 100, maxX: 140, maxY: 200 },
    );
    // s = min(40 / 20, 100 / 10) = 2; centre (10, 5) -> (120, 150); y mirrored.
    expect(out).toEqual([
      [100, 160],
      [140, 160],
      [140, 140],
    ]);
  });
});
