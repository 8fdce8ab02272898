import { describe, expect, it } from "vitest";
import { fileStem } from "../src/io/fileName.js";

describe("fileStem", () => {
  it.each([
    [
      "Cardinal spline through eight control points (tau = 0.5)",
      "cardinal-spline-through-eight-control-points-tau-0-5",
    ],
    ["<img src=x onerror=window.__pwned=1>", "img-src-x-onerror-window-pwned-1"],
    ["../../etc/passwd", "etc-passwd"],
    ["Courbe : τ = 0,3 — été", "courbe-τ-0-3-été"],
    ["   ", "scene"],
    ["***", "scene"],
    ["CON", "con"],
  ])("%j -> %j", (title, stem) => {
    expect(fileStem(title)).toBe(stem);
  });

  it("is at most 80 characters and never ends with a hyphen", () => {
    const stem = fileStem(`${"a".repeat(79)} b c d`);
    expect(stem.length).toBeLessThanOrEqual(80);
    expect(stem.endsWith("-")).toBe(false);
  });
});
