import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  drawingToSvg,
  parseScene,
  parseSceneOfKind,
  parseSceneText,
  pathSceneDrawing,
  SceneValidationError,
  samplePathScene,
  sceneJsonSchema,
  validateScene,
} from "../src/index.js";

const root = join(__dirname, "../../..");
const examples = readdirSync(join(root, "examples")).filter((f) => f.endsWith(".json"));

function issuesOf(input: unknown) {
  try {
    parseScene(input);
  } catch (error) {
    expect(error).toBeInstanceOf(SceneValidationError);
    return (error as SceneValidationError).issues;
  }
  throw new Error("expected the scene to be rejected");
}

const parsePath = (input: unknown) => parseSceneOfKind(input, "path");

const minimal = {
  version: 1,
  kind: "path",
  path: {
    points: [
      [0, 0],
      [1, 1],
      [2, 0],
    ],
  },
};

describe("scene format v1", () => {
  it.each(examples)("accepts examples/%s", (file) => {
    const scene = parseSceneText(readFileSync(join(root, "examples", file), "utf8"), file);
    expect(scene.version).toBe(2); // the examples are written in format version 2 (issue 13: morph.steps)
    expect(scene.kind).toBe(file.split("-")[0]);
  });

  it("applies documented defaults", () => {
    const scene = parseSceneOfKind(minimal, "path");
    expect(scene.path.curve).toEqual({ type: "cardinal", tension: 0.5 });
    expect(scene.path.grain).toBe(16);
    expect(scene.path.closed).toBe(false);
    expect(scene.path.endpoints).toBe("duplicate");
    expect(scene.display.width).toBe(800);
  });

  it("names the JSON path and the bad value of every problem", () => {
    const issues = issuesOf({
      version: 1,
      kind: "path",
      path: {
        points: [
          [0, 0],
          [1, "x"],
        ],
        curve: { type: "cardinal", tension: 7 },
        grain: 2.5,
      },
    });
    const byPath = Object.fromEntries(issues.map((i) => [i.path, i.message]));
    expect(byPath["path.points[1][1]"]).toMatch(/expected number.*got "x"/);
    expect(byPath["path.curve.tension"]).toMatch(/<=1.*got 7/);
    expect(byPath["path.grain"]).toMatch(/integer.*got 2.5/);
  });

  it("reports unknown fields instead of dropping them", () => {
    const issues = issuesOf({ ...minimal, colour: "red", path: { ...minimal.path, tenison: 0.2 } });
    expect(issues.map((i) => i.path).sort()).toEqual(["colour", "path.tenison"]);
    expect(issues[0]!.message).toMatch(/unknown field/);
  });

  it("checks coordinates against the dimension, closure and key counts", () => {
    expect(
      issuesOf({
        version: 1,
        kind: "path",
        path: {
          dimension: 3,
          points: [
            [0, 0, 0],
            [1, 1],
          ],
        },
      }),
    ).toEqual([{ path: "path.points[1]", message: "expected 3 coordinates (dimension is 3), got 2" }]);
    expect(
      issuesOf({
        version: 1,
        kind: "path",
        path: {
          closed: true,
          points: [
            [0, 0],
            [1, 1],
          ],
        },
      })[0]!.message,
    ).toMatch(/closed path needs at least 3 points/);
    expect(
      issuesOf({
        version: 1,
        kind: "path",
        path: {
          points: [
            [0, 0],
            [1, 1],
          ],
          curve: { type: "kochanek-bartels", keys: [{}] },
        },
      })[0]!.path,
    ).toBe("path.curve.keys");
  });

  it("rejects wrong versions, kinds and curve types with the value named", () => {
    // Version 2 is the current format (issue 13), so the first unknown version is 3.
    expect(issuesOf({ ...minimal, version: 3 })[0]).toMatchObject({
      path: "version",
      message: expect.stringMatching(/got 3/),
    });
    expect(issuesOf({ ...minimal, kind: "teapot" })[0]).toMatchObject({
      path: "kind",
      message: expect.stringMatching(/"teapot"/),
    });
    expect(issuesOf({ ...minimal, path: { ...minimal.path, curve: { type: "bezier" } } })[0]).toMatchObject({
      path: "path.curve.type",
      message: expect.stringMatching(/"bezier"/),
    });
    expect(issuesOf({ version: 1, kind: "path" })[0]).toMatchObject({
      path: "path",
      message: expect.stringMatching(/missing/),
    });
  });

  it("reports JSON syntax errors with the source name", () => {
    expect(() => parseSceneText("{ nope", "broken.json")).toThrow(
      /^broken\.json: invalid scene: not valid JSON/,
    );
  });

  it("validateScene returns the issues without throwing", () => {
    expect(validateScene(minimal)).toEqual([]);
    expect(validateScene({ ...minimal, version: "1" }).length).toBe(1);
  });

  it("exports a JSON Schema that matches docs/scene.schema.json", () => {
    const committed = JSON.parse(readFileSync(join(root, "docs/scene.schema.json"), "utf8"));
    expect(committed).toEqual(sceneJsonSchema());
    expect(JSON.stringify(committed)).toContain('"cardinal"');
  });
});

describe("samplePathScene", () => {
  it("lists the emitted points and per-segment data, phantom indices included", () => {
    const scene = parsePath({
      version: 1,
      kind: "path",
      path: {
        points: [
          [0, 0],
          [1, 2],
          [3, 3],
          [4, 0],
        ],
        grain: 4,
      },
    });
    const sample = samplePathScene(scene);
    expect(sample.sampleCount).toBe(13);
    expect(sample.points.length).toBe(13);
    expect(sample.points[0]).toEqual([0, 0]);
    expect(sample.points[12]).toEqual([4, 0]);
    expect(sample.segments.map((s) => s.controlIndices)).toEqual([
      [-1, 0, 1, 2],
      [0, 1, 2, 3],
      [1, 2, 3, 4],
    ]);
    expect(sample.segments[0]!.controlPoints[0]).toEqual([0, 0]); // duplicated phantom point
    expect(sample.segments[2]!.firstSample).toBe(8);
    // d of the power form is the segment's first control point.
    expect(sample.segments[1]!.coefficients.map((c) => c[3])).toEqual([1, 2]);
  });
});

describe("pathSceneDrawing", () => {
  const scene = parseSceneOfKind(
    JSON.parse(readFileSync(join(root, "examples/path-reference.json"), "utf8")),
    "path",
  );

  it("draws the curve through the control points, the grain points and the control points", () => {
    const drawing = pathSceneDrawing(scene);
    const byRole = (role: string) => drawing.shapes.filter((s) => s.role === role);
    expect(byRole("control-point").length).toBe(8);
    expect(byRole("sample").length).toBe(7 * 10 + 1);
    const curve = byRole("curve")[0]!;
    expect(curve.type).toBe("polyline");
    if (curve.type !== "polyline") return;
    // Every control point's view position is a vertex of the drawn curve.
    for (const c of byRole("control-point")) {
      if (c.type !== "circle") continue;
      const hit = curve.points.some(
        (_, i) => i % 2 === 0 && Math.hypot(curve.points[i]! - c.cx, curve.points[i + 1]! - c.cy) < 1e-9,
      );
      expect(hit).toBe(true);
    }
    // Everything fits in the picture.
    for (let i = 0; i < curve.points.length; i += 2) {
      expect(curve.points[i]).toBeGreaterThanOrEqual(0);
      expect(curve.points[i]).toBeLessThanOrEqual(drawing.width);
      expect(curve.points[i + 1]).toBeGreaterThanOrEqual(0);
      expect(curve.points[i + 1]).toBeLessThanOrEqual(drawing.height);
    }
  });

  it("overlays one coloured curve per compared tension, with a legend", () => {
    const sweep = parsePath({
      ...scene,
      display: { ...scene.display, compareTensions: [0, 0.25, 0.5, 0.75, 1] },
    });
    const drawing = pathSceneDrawing(sweep);
    const curves = drawing.shapes.filter((s) => s.role === "compare-curve");
    expect(curves.length).toBe(5);
    expect(new Set(curves.map((c) => (c.type === "polyline" ? c.stroke : ""))).size).toBe(5);
    const legendText = drawing.shapes
      .filter((s) => s.role === "legend" && s.type === "text")
      .map((s) => (s.type === "text" ? s.text : ""));
    expect(legendText).toEqual(["τ = 0", "τ = 0.25", "τ = 0.5", "τ = 0.75", "τ = 1"]);
  });

  it("serialises to SVG with escaped text", () => {
    const svg = drawingToSvg(pathSceneDrawing(scene), 'a <b> & "c"');
    expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
    expect(svg).toContain('<title id="animlab-title">a &#60;b&#62; &#38; &#34;c&#34;</title>');
    expect(svg).toContain('role="img" aria-labelledby="animlab-title"');
    expect(svg.match(/<circle class="control-point"/g)?.length).toBe(8);
    expect(svg.trimEnd().endsWith("</svg>")).toBe(true);
  });

  it("keeps a given view transform (the studio holds the view still while dragging)", () => {
    const first = pathSceneDrawing(scene);
    const moved = parsePath({
      ...scene,
      path: { ...scene.path, points: scene.path.points.map((p, i) => (i === 0 ? [p[0]! - 500, p[1]!] : p)) },
    });
    const held = pathSceneDrawing(moved, { view: first.view });
    expect(held.view).toEqual(first.view);
    const refit = pathSceneDrawing(moved);
    expect(refit.view.scale).toBeLessThan(first.view.scale);
  });
});
