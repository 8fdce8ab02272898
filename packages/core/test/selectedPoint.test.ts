import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  type CircleShape,
  CONTROL_POINT_COLOR,
  parseSceneOfKind,
  pathSceneDrawing,
  SELECTED_POINT_FILL,
} from "../src/index.js";

const root = join(__dirname, "../../..");
const scene = parseSceneOfKind(
  JSON.parse(readFileSync(join(root, "examples/path-reference.json"), "utf8")),
  "path",
);

describe("the selected control point", () => {
  it("is filled in the selection orange inside a dark ring, larger than the others", () => {
    const points = pathSceneDrawing(scene, { selectedPoint: 2 }).shapes.filter(
      (s): s is CircleShape => s.type === "circle" && s.role === "control-point",
    );
    const selected = points.find((p) => p.index === 2)!;
    const other = points.find((p) => p.index === 3)!;
    expect(SELECTED_POINT_FILL).toBe("#ff8c1a");
    expect(selected.fill).toBe(SELECTED_POINT_FILL);
    expect(selected.stroke).not.toBe(selected.fill);
    expect(selected.r).toBeGreaterThan(other.r);
    expect(other.fill).toBe(CONTROL_POINT_COLOR);
  });
});
