import { AnimlabInputError } from "../errors.js";
import type { TextShape } from "../render/drawing.js";
import { pathSceneDrawing } from "../render/pathDrawing.js";
import { fitView, type ViewTransform } from "../render/viewTransform.js";
import type { PathScene } from "../scene/schema.js";
import { drawingFrameSource, type FrameSource } from "./frameSource.js";
import { type AnimationSettings, validateAnimationSettings } from "./settings.js";

/** Pixels above the fitted picture kept free for the caption. */
const CAPTION_SPACE = 24;
const PADDING = 40;

/** The Cardinal τ shown at `time` of a sweep lasting `duration`: time / duration, clamped to [0, 1]. */
export function sweepTension(time: number, duration: number): number {
  return Math.min(1, Math.max(0, time / duration));
}

/** The caption of a frame: "τ = 0.37" (two decimals). */
export function tensionCaption(tau: number): string {
  return `τ = ${tau.toFixed(2)}`;
}

/**
 * The tension-sweep animation of a path scene: frame i draws the scene's control points with a
 * Cardinal spline of τ = frameTime(i) / duration, so τ runs from 0 (straight segments) to 1 at
 * the end frame of a non-looping animation, with a caption "τ = 0.37" in the top-left corner.
 *
 * The scene's own curve type is replaced by the Cardinal spline (a Catmull–Rom or
 * Kochanek–Bartels scene is swept as a Cardinal one) and compared tensions are not drawn. The
 * picture has the settings' size, and its view is the same in every frame: a point of the
 * curve at fixed (segment, u) is affine in τ (M(τ) is), so the pictures at τ = 0 and τ = 1
 * bound every frame, and the view is fitted to both.
 */
export function pathTensionAnimation(scene: PathScene, settings: AnimationSettings): FrameSource {
  if (scene?.kind !== "path") {
    throw new AnimlabInputError("scene.kind", scene?.kind, '"path" (the tension sweep animates a path)');
  }
  const { width, height, timing } = validateAnimationSettings(settings);
  const base = sweepScene(scene, width, height);
  const view = sweepView(base, width, height);
  return drawingFrameSource({
    settings,
    title: scene.title,
    draw(time) {
      const tau = sweepTension(time, timing.duration);
      const drawing = pathSceneDrawing(withTension(base, tau), { view, padding: PADDING });
      const caption: TextShape = {
        type: "text",
        role: "legend",
        x: 14,
        y: 26,
        text: tensionCaption(tau),
        size: 16,
        fill: "#222222",
      };
      drawing.shapes.push(caption);
      return drawing;
    },
  });
}

/** The scene at the animation's size, without compared tensions. */
function sweepScene(scene: PathScene, width: number, height: number): PathScene {
  const { compareTensions: _notSwept, ...display } = scene.display;
  return { ...scene, display: { ...display, width, height } };
}

function withTension(scene: PathScene, tension: number): PathScene {
  return { ...scene, path: { ...scene.path, curve: { type: "cardinal", tension } } };
}

/** The view fitted to the pictures at τ = 0 and τ = 1 (see pathTensionAnimation). */
function sweepView(scene: PathScene, width: number, height: number): ViewTransform {
  // With scale 1 and no offset, view coordinates are (x, −y) of the projected scene points.
  const identity: ViewTransform = { scale: 1, offsetX: 0, offsetY: 0 };
  const xy: number[] = [];
  for (const tension of [0, 1]) {
    for (const shape of pathSceneDrawing(withTension(scene, tension), { view: identity }).shapes) {
      if (shape.type === "polyline" && shape.role === "curve") {
        for (let i = 0; i + 1 < shape.points.length; i += 2) xy.push(shape.points[i]!, -shape.points[i + 1]!);
      } else if (shape.type === "circle" && shape.role === "control-point") {
        xy.push(shape.cx, -shape.cy);
      }
    }
  }
  const fitted = fitView(xy, width, height - CAPTION_SPACE, PADDING);
  return { ...fitted, offsetY: fitted.offsetY + CAPTION_SPACE };
}
