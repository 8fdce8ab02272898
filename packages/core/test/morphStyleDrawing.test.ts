import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { sampleMorphScene } from "../src/build/sampleMorph.js";
import { mixColorsOklab } from "../src/color/oklab.js";
import { morphSceneDrawing } from "../src/render/morphDrawing.js";
import { drawingToSvg } from "../src/render/svg.js";
import { type MorphScene, morphSceneSchema } from "../src/scene/schema.js";

/**
 * Pens and brushes in core's morph drawing (render/morphDrawing.ts): keyframes drawn with their
 * own stroke, width and fill, in-betweens with the OKLab blend at their time, every fill under
 * every outline, and scenes that set none drawn as the course's figure always was.
 */

function scene(keyframes: Record<string, unknown>[], extra: Record<string, unknown> = {}): MorphScene {
  const square = (x: number) => [
    [x, 0],
    [x + 100, 0],
    [x + 100, 100],
    [x, 100],
  ];
  return morphSceneSchema.parse({
    version: 2,
    kind: "morph",
    keyframes: keyframes.map((key, k) => ({ time: k, shape: { points: square(300 * k) }, ...key })),
    morph: { method: "linear", steps: 2 },
    ...extra,
  });
}

const polylines = (drawing: ReturnType<typeof morphSceneDrawing>) =>
  drawing.shapes.flatMap((shape) => (shape.type === "polyline" ? [shape] : []));

describe("morphSceneDrawing with pens and brushes", () => {
  it("draws a scene that sets none exactly as the course's figure: keys 2.5 px in their role colours, in-betweens grey 1.2 px, nothing filled", () => {
    const examples = join(__dirname, "../../../examples");
    for (const file of readdirSync(examples).filter((f) =>
      /^morph-(arm|car|pencil|rectangles|walk-cycle)/.test(f),
    )) {
      const plain = morphSceneSchema.parse(JSON.parse(readFileSync(join(examples, file), "utf8")));
      const lines = polylines(morphSceneDrawing(plain)).filter((p) => p.role === "curve");
      const last = plain.keyframes.length - 1;
      for (const line of lines) {
        expect(line.fill, file).toBeUndefined();
        expect(line.tag?.startsWith("fill "), file).toBe(false);
        const key = /^keyframe (\d+)$/.exec(line.tag ?? "");
        if (key) {
          const k = Number(key[1]);
          const role = k === 0 ? "#e377c2" : k === last ? "#1f77b4" : "#9467bd";
          expect([line.stroke, line.strokeWidth], file).toEqual([role, 2.5]);
        } else expect([line.stroke, line.strokeWidth], file).toEqual(["#8c8c8c", 1.2]);
      }
      const frame = polylines(morphSceneDrawing(plain, { time: plain.keyframes[0]!.time + 0.1 })).at(-1)!;
      expect([frame.stroke, frame.strokeWidth, frame.fill]).toEqual(["#222222", 2.5, undefined]);
    }
  });

  it("fills keyframes with their own colour and the in-between at t = 0.5 with the OKLab blend, fills under outlines", () => {
    const drawing = morphSceneDrawing(
      scene([
        { fill: "#ff0000", stroke: "#000000", strokeWidth: 4 },
        { fill: "#0000ff", stroke: "#ffffff", strokeWidth: 8 },
      ]),
    );
    const lines = polylines(drawing);
    const byTag = new Map(lines.map((p) => [p.tag, p]));
    expect(byTag.get("fill keyframe 0")?.fill).toBe("#ff0000");
    expect(byTag.get("fill keyframe 1")?.fill).toBe("#0000ff");
    expect(byTag.get("fill t = 0.5")?.fill).toBe("#8c53a2"); // color-mix(in oklab, red, blue)
    expect(byTag.get("fill t = 0.5")?.fill).toBe(mixColorsOklab("#ff0000", "#0000ff", 0.5));
    expect(byTag.get("t = 0.5")).toMatchObject({
      stroke: mixColorsOklab("#000000", "#ffffff", 0.5),
      strokeWidth: 6,
    });
    expect(byTag.get("keyframe 0")).toMatchObject({ stroke: "#000000", strokeWidth: 4 });
    expect(byTag.get("keyframe 1")).toMatchObject({ stroke: "#ffffff", strokeWidth: 8 });
    // Order: the in-between's fill, the keys' fills, then the outlines (in-between first).
    expect(lines.filter((p) => p.role === "curve").map((p) => p.tag)).toEqual([
      "fill t = 0.5",
      "fill keyframe 0",
      "fill keyframe 1",
      "t = 0.5",
      "keyframe 0",
      "keyframe 1",
    ]);
    // The outlines draw no fill of their own; the fill shapes no stroke.
    for (const p of lines) {
      if (p.tag?.startsWith("fill ")) expect([p.stroke, p.strokeWidth]).toEqual(["none", 0]);
      else expect(p.fill).toBeUndefined();
    }
    // Key point markers take the key's pen.
    const markers = drawing.shapes.flatMap((s) =>
      s.type === "circle" && s.role === "sample" ? [s.fill] : [],
    );
    expect(new Set(markers)).toEqual(new Set(["#000000", "#ffffff"]));
  });

  it("writes the fills and pens as SVG attributes", () => {
    const svg = drawingToSvg(
      morphSceneDrawing(scene([{ fill: "#ff0000" }, { fill: "#0000ff", strokeWidth: 5 }])),
      "styled",
    );
    expect(svg).toMatch(
      /<polygon class="curve" data-tag="fill t = 0.5" points="[^"]+" fill="#8c53a2" stroke="none" stroke-width="0"/,
    );
    expect(svg).toMatch(
      /<polygon class="curve" data-tag="keyframe 1" points="[^"]+" fill="none" stroke="#1f77b4" stroke-width="5"/,
    );
    // The in-between's width is halfway between the default 2.5 and 5; its stroke stays grey (no key sets one).
    expect(svg).toMatch(/data-tag="t = 0.5" points="[^"]+" fill="none" stroke="#8c8c8c" stroke-width="3.75"/);
  });

  it("draws an animation frame with the blended pen and brush, the keyframes faint behind it", () => {
    const styled = scene([
      { fill: "#ffffff", stroke: "#ff0000" },
      { fill: "#000000", stroke: "#00ff00" },
    ]);
    const lines = polylines(morphSceneDrawing(styled, { time: 0.5 }));
    const frame = lines.at(-1)!;
    expect(frame).toMatchObject({
      tag: "t = 0.5",
      fill: "#636363",
      stroke: mixColorsOklab("#ff0000", "#00ff00", 0.5),
      strokeWidth: 2.5,
    });
    expect(lines.slice(0, 2).map((p) => [p.stroke, p.dash, p.fill])).toEqual([
      ["#ff0000", "4 4", undefined],
      ["#00ff00", "4 4", undefined],
    ]);
    // At a key time the frame is the key's own style.
    expect(polylines(morphSceneDrawing(styled, { time: 1 })).at(-1)).toMatchObject({
      fill: "#000000",
      stroke: "#00ff00",
    });
  });

  it("fades a fill in from a keyframe with fill none, and fills nothing of an open outline", () => {
    const fading = polylines(morphSceneDrawing(scene([{ fill: "none" }, { fill: "#1f77b4" }])));
    expect(fading.find((p) => p.tag === "fill t = 0.5")?.fill).toBe("#1f77b480");
    expect(fading.some((p) => p.tag === "fill keyframe 0")).toBe(false);
    const open = polylines(
      morphSceneDrawing(scene([{ fill: "#ff0000" }, { fill: "#0000ff" }], { closed: false })),
    );
    expect(open.some((p) => p.fill !== undefined)).toBe(false);
    expect(open.filter((p) => p.role === "curve").every((p) => !p.tag?.startsWith("fill "))).toBe(true);
  });

  it("reports each frame's pen and brush in animlab sample when a keyframe sets one, and none otherwise", () => {
    const styled = sampleMorphScene(scene([{ fill: "#ff0000", strokeWidth: 4 }, { fill: "#0000ff" }]));
    expect(styled.frames.map((f) => f.style)).toEqual([
      { stroke: "#e377c2", strokeWidth: 4, fill: "#ff0000" },
      { stroke: "#8c8c8c", strokeWidth: 3.25, fill: "#8c53a2" },
      { stroke: "#1f77b4", strokeWidth: 2.5, fill: "#0000ff" },
    ]);
    const plain = sampleMorphScene(scene([{}, {}]));
    expect(plain.frames.every((f) => !("style" in f))).toBe(true);
  });

  it("refuses a bad pen in the scene file with its JSON path", () => {
    const bad = (key: Record<string, unknown>) =>
      morphSceneSchema.safeParse({
        version: 2,
        kind: "morph",
        keyframes: [
          {
            time: 0,
            shape: {
              points: [
                [0, 0],
                [1, 0],
                [0, 1],
              ],
            },
            ...key,
          },
          {
            time: 1,
            shape: {
              points: [
                [0, 0],
                [2, 0],
                [0, 2],
              ],
            },
          },
        ],
      });
    expect(bad({ fill: "red" }).error?.issues[0]?.path).toEqual(["keyframes", 0, "fill"]);
    expect(bad({ stroke: "none" }).error?.issues[0]?.path).toEqual(["keyframes", 0, "stroke"]);
    expect(bad({ strokeWidth: -1 }).error?.issues[0]?.path).toEqual(["keyframes", 0, "strokeWidth"]);
    expect(bad({ strokeWidth: 65 }).error?.issues[0]?.path).toEqual(["keyframes", 0, "strokeWidth"]);
    expect(bad({ fill: "none", stroke: "#123456", strokeWidth: 0 }).success).toBe(true);
  });
});
