/**
 * Core's drawings write a few English texts (the Motion lab's legend); the studio shows them in
 * its language through the `studio:coreTexts` catalog, looked up by their English message
 * (render/coreTexts.ts). These tests pin the catalog to core: every non-label text core draws for
 * the motion examples is catalogued, so a text changed in core fails here instead of showing
 * untranslated in 简体中文.
 */
import { readFileSync } from "node:fs";
import { drawingToSvg, parseSceneText, sceneDrawing } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";
import { coreText, translatedDrawing, translatedSvg } from "../src/render/coreTexts.js";

const EXAMPLES = new URL("../../../examples/", import.meta.url);
const MOTION_EXAMPLES = [
  "motion-car-road.json",
  "motion-flight-3d.json",
  "motion-uniform-vs-arclength.json",
  "motion-velocity-curve.json",
];

/** The texts of a motion example's drawing that are words, not point labels or numbers. */
function wordsDrawn(file: string): string[] {
  const scene = parseSceneText(readFileSync(new URL(file, EXAMPLES), "utf8"), file);
  return sceneDrawing(scene)
    .shapes.flatMap((shape) => (shape.type === "text" ? [shape.text] : []))
    .filter((text) => /[A-Za-z]{3,}/.test(text));
}

describe("core's drawing texts in the studio's catalogs", () => {
  it("every word core draws for the motion examples is a studio:coreTexts message", () => {
    const english = new Set(Object.values(enCatalogs.studio.coreTexts));
    const drawn = new Set(MOTION_EXAMPLES.flatMap(wordsDrawn));
    expect(drawn.size).toBeGreaterThanOrEqual(2);
    for (const text of drawn) expect(english.has(text), text).toBe(true);
  });

  it("has a Chinese message for each, in the course's terms", () => {
    expect(Object.keys(zhCatalogs.studio.coreTexts).sort()).toEqual(
      Object.keys(enCatalogs.studio.coreTexts).sort(),
    );
    expect(zhCatalogs.studio.coreTexts.arcLengthMarkers).toContain("弧长");
  });

  it("in English leaves drawings and SVG as core wrote them; other texts are never touched", () => {
    const scene = parseSceneText(
      readFileSync(new URL("motion-uniform-vs-arclength.json", EXAMPLES), "utf8"),
      "motion-uniform-vs-arclength.json",
    );
    const drawing = sceneDrawing(scene);
    expect(translatedDrawing(drawing)).toEqual(drawing);
    const svg = drawingToSvg(drawing, scene.title);
    expect(translatedSvg(svg)).toBe(svg);
    expect(coreText("P3")).toBe("P3");
    expect(coreText(enCatalogs.studio.coreTexts.uniformMarkers)).toBe(
      enCatalogs.studio.coreTexts.uniformMarkers,
    );
  });
});
