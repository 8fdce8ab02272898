import { describe, expect, it } from "vitest";
import {
  buildSceneMotion,
  type MotionScene,
  motionSceneDrawing,
  parseScene,
  SceneValidationError,
  sampleMotionScene,
} from "../src/index.js";

// The moving objects of a motion scene (issue 15): the car, an arrow or the user's own outline,
// with its size, and followers on the same path with time offsets.

const POINTS = [
  [0, 0],
  [100, 0],
  [200, 0],
  [300, 0],
];

function scene(motion: object): MotionScene {
  return parseScene({
    version: 2,
    kind: "motion",
    path: { points: POINTS },
    motion: { duration: 4, profile: { type: "constant" }, ...motion },
    display: { showArcLengthMarkers: false, showUniformMarkers: false },
  }) as MotionScene;
}

/** The object shapes' points, in view pixels, and the view's scale (pixels per scene unit). */
function objects(s: MotionScene, time: number) {
  const drawing = motionSceneDrawing(s, { time });
  const shapes = drawing.shapes.filter((shape) => shape.role === "object");
  return {
    shapes: shapes.map((shape) => (shape.type === "polyline" ? shape.points : [])),
    scale: drawing.view.scale,
  };
}

const xExtent = (points: number[]) => {
  const xs = points.filter((_, i) => i % 2 === 0);
  return Math.max(...xs) - Math.min(...xs);
};
const xCentre = (points: number[]) => {
  const xs = points.filter((_, i) => i % 2 === 0);
  return (Math.max(...xs) + Math.min(...xs)) / 2;
};

describe("moving objects", () => {
  it("draws a custom outline centred on the object, its length along the path the object's size", () => {
    // An L-shaped outline 4 long and 2 wide, placed anywhere in its own coordinates.
    const outline = [
      [10, 10],
      [14, 10],
      [14, 11],
      [11, 11],
      [11, 12],
      [10, 12],
    ];
    const s = scene({ object: { model: "arrow", size: 40, outline } });
    const { shapes, scale } = objects(s, 2);
    expect(shapes).toHaveLength(1);
    expect(shapes[0]).toHaveLength(12);
    expect(xExtent(shapes[0]!) / scale).toBeCloseTo(40, 9);
    // At t = 2 of 4 at constant speed the object is at s = L/2: x = 150 on this straight path.
    const car = objects(scene({ object: { model: "arrow", size: 40 } }), 2);
    expect(xCentre(shapes[0]!)).toBeCloseTo(xCentre(car.shapes[0]!), 9);
  });

  it("puts each follower where the first object was `offset` seconds before, held at the ends", () => {
    const s = scene({
      object: { model: "arrow", size: 20 },
      followers: [
        { model: "arrow", size: 20, offset: 1 },
        { model: "car", size: 20, offset: 3 },
      ],
    });
    const { motion } = buildSceneMotion(s);
    const first = objects(s, 2);
    // The arrow (one outline), then the followers: an arrow and a car (body and windscreen).
    expect(first.shapes).toHaveLength(4);
    const at1 = objects(scene({ object: { model: "arrow", size: 20 } }), 1).shapes[0]!;
    expect(first.shapes[1]).toEqual(at1);
    // The car follower at t - 3 = -1 waits at the start (held): its centre is at x = 0.
    const start = objects(scene({ object: { model: "car", size: 20 } }), 0).shapes;
    expect(first.shapes.slice(2)).toEqual(start);
    expect(motion.sampleAt(-1).s).toBe(0);
  });

  it("refuses an outline of fewer than 3 points, naming the field, and keeps old files as they were", () => {
    try {
      scene({
        object: {
          size: 10,
          outline: [
            [0, 0],
            [1, 0],
          ],
        },
      });
      throw new Error("accepted");
    } catch (error) {
      expect(error).toBeInstanceOf(SceneValidationError);
      expect((error as SceneValidationError).issues.map((i) => i.path)).toEqual(["motion.object.outline"]);
    }
    const plain = scene({});
    expect(plain.motion.object).toEqual({ model: "car", size: 0 });
    expect(plain.motion.followers).toBeUndefined();
  });

  it("samples each follower per frame where the first object was offset seconds before", () => {
    const s = scene({ fps: 4, followers: [{ model: "arrow", size: 0, offset: 1.5 }] });
    const result = sampleMotionScene(s);
    expect(result.followers).toHaveLength(1);
    const [follower] = result.followers!;
    expect(follower!.offset).toBe(1.5);
    expect(follower!.frames).toHaveLength(result.frames.length);
    // Frame 10 is t = 2.5: the follower is where the first object was at t = 1 (frame 4).
    expect(follower!.frames[10]!.position).toEqual(result.frames[4]!.position);
    // Before it starts it waits at the start.
    expect(follower!.frames[2]!.s).toBe(0);
    expect(sampleMotionScene(scene({})).followers).toBeUndefined();
  });
});
