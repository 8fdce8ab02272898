import { buildSceneMorph, buildSceneMorphStyle, morphFrameStyle } from "../build/morphBuild.js";
import { buildSceneMotion } from "../build/motionBuild.js";
import { AnimlabInputError } from "../errors.js";
import { wrapAngle } from "../morph/polygon.js";
import type { MotionSample } from "../motion/motion.js";
import type { Drawing, PolylineShape, Shape } from "../render/drawing.js";
import { morphSceneDrawing } from "../render/morphDrawing.js";
import { motionSceneDrawing, objectOutlines } from "../render/motionDrawing.js";
import { escapeXml, shapeToSvg, svgNumber } from "../render/svg.js";
import { projectPoints, toView, toViewFlat } from "../render/viewTransform.js";
import type { MorphScene, MotionScene } from "../scene/schema.js";
import { frameTimes, frameTiming } from "../timing/frameTiming.js";
import { morphAnimationSettings } from "./morphAnimation.js";
import { motionAnimationSettings } from "./motionAnimation.js";
import type { AnimationSettings } from "./settings.js";
import { validateAnimationSettings } from "./settings.js";

/**
 * One animated SVG document of a morph or motion scene that plays by itself in a browser: no
 * script, only SMIL animation elements (SVG 1.1, chapter 19; SVG Animations Level 2), so it
 * also plays where scripts are off (an <img>, a mail, a slide).
 *
 * - Morph: the scene's picture at its first frame without the moving outline, then one <path>
 *   whose `d` is animated by <animate attributeName="d" values="d0; d1; ..." keyTimes="...">:
 *   one value per frame of frameTiming (the in-between shape of core's Morph at that frame's
 *   time, in view pixels), calcMode linear. Every value has the same commands (M, then
 *   n − 1 L, Z for a closed outline), so the browser interpolates point by point between frames.
 * - Motion: the path picture without the objects, then each object (the first, then each of
 *   motion.followers) drawn about the origin in a <g class="moving-object" data-object="i">
 *   of its own, moved by <animateMotion values="x0,y0; x1,y1; ..."> (its position at each
 *   frame's time, core's arc-length timing: equal time steps are the distances the speed
 *   profile gives, not equal steps of the curve parameter; a follower's at t − offset, held at
 *   the ends) and turned by <animateTransform type="rotate"> (the heading of the path's tangent
 *   there, unwrapped so the interpolation never turns the long way round).
 *
 * keyTimes are the frame times over the duration, frame i at i / fps (the last at the duration).
 * A looping animation repeats forever; otherwise it plays once and holds the last frame
 * (fill="freeze"). Coordinates have 3 decimals (svgNumber), angles 4.
 */
export interface AnimatedSvg {
  svg: string;
  /** Frames written (values per animation element). */
  frames: number;
  /** Seconds the animation lasts. */
  duration: number;
}

/** The default settings of a scene's animated SVG: its own size, fps and duration, looping. */
export function animatedSvgSettings(scene: MorphScene | MotionScene): AnimationSettings {
  const settings = scene.kind === "morph" ? morphAnimationSettings(scene) : motionAnimationSettings(scene);
  return { ...settings, loop: true };
}

/** The animated SVG of a morph or motion scene (see AnimatedSvg); settings default to animatedSvgSettings. */
export function animatedSceneSvg(scene: MorphScene | MotionScene, chosen?: AnimationSettings): AnimatedSvg {
  if (scene?.kind !== "morph" && scene?.kind !== "motion")
    throw new AnimlabInputError(
      "scene.kind",
      (scene as { kind?: unknown })?.kind,
      '"morph" or "motion" (an animated SVG shows a shape or an object in motion)',
    );
  const settings = chosen ?? animatedSvgSettings(scene);
  validateAnimationSettings(settings);
  // Every frame to the end inclusive: the browser interpolates between them, and a loop wraps.
  const times = frameTimes(frameTiming({ duration: settings.duration, fps: settings.fps }));
  return scene.kind === "morph" ? morphSvg(scene, settings, times) : motionSvg(scene, settings, times);
}

/** The SMIL timing attributes shared by every animation element of the document. */
function timingAttributes(times: Float64Array, settings: AnimationSettings): string {
  const keyTimes = Array.from(times, (t) => svgKeyTime(t / settings.duration)).join(";");
  const repeat = settings.loop ? ' repeatCount="indefinite"' : ' repeatCount="1" fill="freeze"';
  return `dur="${svgNumber(settings.duration)}s" keyTimes="${keyTimes}" calcMode="linear"${repeat}`;
}

/** A key time in [0, 1] with 6 decimals (keyTimes must increase; frames are at least 1/240 s apart). */
function svgKeyTime(value: number): string {
  return String(Math.round(Math.min(1, Math.max(0, value)) * 1e6) / 1e6);
}

function documentSvg(drawing: Drawing, title: string, body: string[]): string {
  const lines = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${drawing.width}" height="${drawing.height}" viewBox="0 0 ${drawing.width} ${drawing.height}" role="img" aria-labelledby="animlab-title">`,
    `<title id="animlab-title">${escapeXml(title)}</title>`,
    `<rect class="background" x="0" y="0" width="${drawing.width}" height="${drawing.height}" fill="${escapeXml(drawing.background)}"/>`,
    ...body,
    "</svg>",
  ];
  return `${lines.join("\n")}\n`;
}

/** Path data of view points (flat): "M x y L x y ... Z". */
function pathData(points: ArrayLike<number>, closed: boolean): string {
  let d = "";
  for (let i = 0; i + 1 < points.length; i += 2)
    d += `${i === 0 ? "M" : "L"}${svgNumber(points[i]!)} ${svgNumber(points[i + 1]!)}`;
  return closed ? `${d}Z` : d;
}

function morphSvg(scene: MorphScene, settings: AnimationSettings, times: Float64Array): AnimatedSvg {
  const sized: MorphScene = {
    ...scene,
    display: { ...scene.display, width: settings.width, height: settings.height },
  };
  const built = buildSceneMorph(sized);
  const { view } = morphSceneDrawing(sized, { built });
  const t0 = scene.keyframes[0]!.time;
  const span = scene.keyframes[scene.keyframes.length - 1]!.time - t0;
  // The same content time as morphAnimation: the keyframes' span over the export's duration.
  const contentTime = (time: number) => t0 + (span * time) / settings.duration;
  const first = morphSceneDrawing(sized, { built, view, time: contentTime(0) });
  // The frame's own outline (drawn last among the outlines) becomes the animated path; the
  // frame's point markers are left out (they would stand still).
  const frameTag = (shape: Shape) => shape.type === "polyline" && shape.tag?.startsWith("t = ") === true;
  const moving = first.shapes.find(frameTag) as PolylineShape | undefined;
  const still = first.shapes.filter((shape) => !frameTag(shape) && shape.role !== "sample");
  const values = Array.from(times, (time) =>
    pathData(toViewFlat(view, built.frameAt(contentTime(time)).points), scene.closed),
  );
  const stroke = moving?.stroke ?? "#222222";
  const width = moving?.strokeWidth ?? 2.5;
  const fill = moving?.fill ?? "none";
  const body = still.map(shapeToSvg);
  body.push(
    `<path class="morph-shape" d="${values[0]}" fill="${escapeXml(fill)}" stroke="${escapeXml(stroke)}" stroke-width="${svgNumber(width)}" stroke-linejoin="round" stroke-linecap="round">`,
    `<animate attributeName="d" values="${values.join(";")}" ${timingAttributes(times, settings)}/>`,
  );
  // Pens and brushes: the frame's stroke, width and fill (core's OKLab blend), animated only
  // where a keyframe sets them, with the same key times as the outline.
  const style = buildSceneMorphStyle(sized);
  const styles = Array.from(times, (time) => morphFrameStyle(sized, style, contentTime(time), null, true));
  const animated: [string, boolean, (s: (typeof styles)[number]) => string][] = [
    ["stroke", style.set.stroke, (s) => s.stroke],
    ["stroke-width", style.set.strokeWidth, (s) => svgNumber(s.strokeWidth)],
    ["fill", style.set.fill && scene.closed, (s) => s.fill ?? "none"],
  ];
  for (const [attribute, set, value] of animated) {
    if (!set) continue;
    body.push(
      `<animate attributeName="${attribute}" values="${styles.map((s) => escapeXml(value(s))).join(";")}" ${timingAttributes(times, settings)}/>`,
    );
  }
  body.push("</path>");
  return { svg: documentSvg(first, scene.title, body), frames: times.length, duration: settings.duration };
}

function motionSvg(scene: MotionScene, settings: AnimationSettings, times: Float64Array): AnimatedSvg {
  const sized: MotionScene = {
    ...scene,
    display: { ...scene.display, width: settings.width, height: settings.height },
  };
  const built = buildSceneMotion(sized);
  const { view } = motionSceneDrawing(sized, { built, time: 0 });
  const first = motionSceneDrawing(sized, { built, view, time: 0 });
  const dim = scene.path.dimension;
  const { motion } = built;
  const timeScale = scene.motion.duration / settings.duration;
  const viewPoint = (point: ArrayLike<number>): [number, number] => {
    const projected = projectPoints(point, dim, scene.display.view);
    const out = toView(view, projected[0]!, projected[1]!);
    return [out[0]!, out[1]!];
  };
  const timing = timingAttributes(times, settings);
  // The drawing's object shapes come in one run per object (objectOutlines): the first object,
  // then each follower, each drawn at time 0 (a follower at 0 − offset, held at the start).
  const objectShapes = first.shapes.filter((shape) => shape.role === "object") as PolylineShape[];
  const movers = [
    { object: scene.motion.object, offset: 0 },
    ...(scene.motion.followers ?? []).map((follower) => ({ object: follower, offset: follower.offset })),
  ];
  const groups: string[] = [];
  let next = 0;
  movers.forEach(({ object, offset }, index) => {
    const shapes = objectShapes.slice(next, next + objectOutlines(object).length);
    next += shapes.length;
    const track = objectTrack(times, (time) => motion.sampleAt(time * timeScale - offset), dim, viewPoint);
    groups.push(...movingObjectSvg(index, offset, shapes, track, timing));
  });
  const still = first.shapes.filter((shape) => shape.role !== "object");
  const body = [...still.map(shapeToSvg), ...groups];
  return { svg: documentSvg(first, scene.title, body), frames: times.length, duration: settings.duration };
}

/** An object's place on screen per frame: view position and unwrapped heading (radians, y down). */
interface ScreenTrack {
  positions: [number, number][];
  angles: number[];
}

/**
 * Position and heading on screen per frame (heading in radians, y down, so positive turns
 * clockwise on screen), the headings unwrapped: each within half a turn of the previous one.
 */
function objectTrack(
  times: Float64Array,
  sampleAt: (time: number) => MotionSample,
  dim: number,
  viewPoint: (point: ArrayLike<number>) => [number, number],
): ScreenTrack {
  const positions: [number, number][] = [];
  const angles: number[] = [];
  const ahead = new Float64Array(dim);
  for (const time of times) {
    const sample = sampleAt(time);
    const [x, y] = viewPoint(sample.position);
    for (let axis = 0; axis < dim; axis++) ahead[axis] = sample.position[axis]! + sample.tangent[axis]!;
    const [ax, ay] = viewPoint(ahead);
    const raw = Math.atan2(ay - y, ax - x);
    const angle =
      angles.length === 0 ? raw : angles[angles.length - 1]! + wrapAngle(raw - angles[angles.length - 1]!);
    angles.push(angle);
    positions.push([x, y]);
  }
  return { positions, angles };
}

/**
 * One moving object of the animated SVG: its outlines as drawn at the first frame, moved back
 * to the origin and turned to heading 0, in a <g> moved by <animateMotion> and turned by
 * <animateTransform type="rotate">, so each object (the first, then each follower) moves on its own.
 */
function movingObjectSvg(
  index: number,
  offset: number,
  shapes: readonly PolylineShape[],
  track: ScreenTrack,
  timing: string,
): string[] {
  const [x0, y0] = track.positions[0]!;
  const cos = Math.cos(-track.angles[0]!);
  const sin = Math.sin(-track.angles[0]!);
  const local = shapes.map((shape) => {
    const points: number[] = [];
    for (let i = 0; i < shape.points.length; i += 2) {
      const dx = shape.points[i]! - x0;
      const dy = shape.points[i + 1]! - y0;
      points.push(cos * dx - sin * dy, sin * dx + cos * dy);
    }
    return shapeToSvg({ ...shape, points });
  });
  const positions = track.positions.map(([x, y]) => `${svgNumber(x)},${svgNumber(y)}`);
  const degrees = track.angles.map((a) => String(Math.round(((a * 180) / Math.PI) * 1e4) / 1e4));
  return [
    `<g class="moving-object" data-object="${index}" data-offset="${svgNumber(offset)}">`,
    `<animateMotion values="${positions.join(";")}" ${timing}/>`,
    `<g>`,
    `<animateTransform attributeName="transform" type="rotate" values="${degrees.join(";")}" ${timing}/>`,
    ...local,
    "</g>",
    "</g>",
  ];
}
