import {
  ArcLengthParameterization,
  arcLengthSamples,
  buildPathCurve,
  buildSceneMotion,
  type CurveLocation,
  chordTableLength,
  INVERSION_MODES,
  type MotionScene,
  motionSceneDrawing,
  type PlotSpec,
  plotDrawing,
  type SpeedProfileSpec,
  speedSeries,
} from "@animlab/core";
import { type AnimationSettings, drawingFrameSource, type FrameSource } from "@animlab/core/animation";
import { readExample } from "./examples.js";
import { type FigureSection, type FigureTable, formatNumber, lazyTable } from "./figureSet.js";
import { type FiguresMessages, sceneTitle, translateCoreTexts } from "./locales/index.js";

/** The car GIF: 8 frames per second over the scene's duration at this size. */
export const CAR_GIF = { fps: 8, width: 480, height: 360 } as const;
/** Samples of each s(t), v(t), a(t) curve. */
const PLOT_SAMPLES = 241;
/** Arc lengths at which the inversion is checked, evenly spaced over [0, L]. */
const INVERSION_CHECKS = 1001;
/** Chords per segment of the polyline length tables compared with adaptive Gauss–Legendre. */
const CHORD_TABLES = [4, 16, 64] as const;

export function carGifFrames(scene: MotionScene): number {
  return Math.round(scene.motion.duration * CAR_GIF.fps) + 1;
}

/** Lab 4, arc length: uniform u against arc length, s/v/a of each profile, the car, the error table. */
export function arcLengthSection(examples: string, m: FiguresMessages): FigureSection {
  const uniform = readExample(examples, "motion-uniform-vs-arclength.json", "motion");
  const car = readExample(examples, "motion-car-road.json", "motion");
  const drawn = readExample(examples, "motion-velocity-curve.json", "motion");
  const flight = readExample(examples, "motion-flight-3d.json", "motion");
  const drawnProfile = drawn.motion.profile;
  const profiles: { name: string; label: string; profile: SpeedProfileSpec }[] = [
    { name: "constant", label: m("arclength.profileConstant"), profile: { type: "constant" } },
    { name: "sine", label: m("arclength.profileSine"), profile: { type: "sine" } },
    {
      name: "sine-cruise",
      label: m("arclength.profileSineCruise"),
      profile: { type: "sine-cruise", easeIn: 0.2, easeOut: 0.8 },
    },
    {
      name: "accelerate-cruise-decelerate",
      label: m("arclength.profileAccelerate"),
      profile: { type: "accelerate-cruise-decelerate", accelerateUntil: 0.25, decelerateFrom: 0.75 },
    },
    { name: "velocity-curve", label: m("arclength.profileDrawn"), profile: drawnProfile },
  ];
  const settings: AnimationSettings = {
    width: CAR_GIF.width,
    height: CAR_GIF.height,
    fps: CAR_GIF.fps,
    duration: car.motion.duration,
    loop: false,
  };
  return {
    id: "arclength",
    title: m("arclength.title"),
    reportTitle: m("arclength.reportTitle"),
    discuss: m("arclength.discuss", { returnObjects: true }),
    figures: [
      {
        kind: "picture",
        name: "arclength/uniform-vs-arclength",
        title: sceneTitle(m, uniform.title),
        caption: m("arclength.uniformCaption", {
          title: sceneTitle(m, uniform.title),
          markers: String(uniform.display.markerCount),
        }),
        draw: () => translateCoreTexts(motionSceneDrawing(uniform), m),
      },
      {
        kind: "picture",
        name: "arclength/arc-length-function",
        title: m("arclength.functionTitle"),
        caption: m("arclength.functionCaption", { title: sceneTitle(m, uniform.title) }),
        draw: () => arcLengthFunctionPlot(uniform, m),
      },
      ...profiles.map(({ name, label, profile }) => ({
        kind: "picture" as const,
        name: `arclength/speed-${name}`,
        title: m("arclength.speedTitle", { label }),
        caption: m("arclength.speedCaption", {
          label,
          duration: String(car.motion.duration),
          samples: String(PLOT_SAMPLES),
        }),
        draw: () => speedPlots({ ...car, motion: { ...car.motion, profile } }, label, m),
      })),
      {
        kind: "animation",
        name: "arclength/car",
        title: sceneTitle(m, car.title),
        caption: m("arclength.carCaption", {
          title: sceneTitle(m, car.title),
          duration: String(car.motion.duration),
          fps: String(CAR_GIF.fps),
          width: String(CAR_GIF.width),
          height: String(CAR_GIF.height),
        }),
        frameCount: carGifFrames(car),
        source: () => motionFrameSource(car, settings, m),
      },
    ],
    tables: [arcLengthErrorTable([car, uniform, drawn, flight], m)],
  };
}

/**
 * A motion scene's animation as core's motionAnimation draws it (the motion built once, one view
 * fitted at time 0, content time over the scene's duration), with core's legend texts in the
 * catalog's language.
 */
export function motionFrameSource(
  scene: MotionScene,
  settings: AnimationSettings,
  m: FiguresMessages,
): FrameSource {
  const sized: MotionScene = {
    ...scene,
    display: { ...scene.display, width: settings.width, height: settings.height },
  };
  const built = buildSceneMotion(sized);
  const { view } = motionSceneDrawing(sized, { built, time: 0 });
  const timeScale = scene.motion.duration / settings.duration;
  return drawingFrameSource({
    settings,
    title: sceneTitle(m, scene.title),
    draw: (time) => translateCoreTexts(motionSceneDrawing(sized, { built, view, time: time * timeScale }), m),
  });
}

/** s(t), v(t), a(t) of a motion, sampled from core's Motion (real units). */
export function speedPlots(scene: MotionScene, label: string, m: FiguresMessages) {
  const series = speedSeries(buildSceneMotion(scene).motion, PLOT_SAMPLES);
  const plot = (title: string, yLabel: string, values: Float64Array): PlotSpec => ({
    title,
    xLabel: m("arclength.axisTime"),
    yLabel,
    series: [{ x: series.times, y: values }],
  });
  return plotDrawing(
    [
      plot(m("arclength.plotDistance", { label }), m("arclength.axisDistance"), series.distance),
      plot(m("arclength.plotSpeed"), m("arclength.axisSpeed"), series.speed),
      plot(m("arclength.plotAcceleration"), m("arclength.axisAcceleration"), series.acceleration),
    ],
    { width: 640, panelHeight: 190 },
  );
}

/** A(U) against U = i + u for a motion's path, beside the line a uniform parameterization would be. */
function arcLengthFunctionPlot(scene: MotionScene, m: FiguresMessages) {
  const arc = new ArcLengthParameterization(buildPathCurve(scene.path));
  const samples = arcLengthSamples(arc, 64);
  const u: number[] = [];
  const a: number[] = [];
  for (let i = 0; i < samples.length; i += 2) {
    u.push(samples[i]!);
    a.push(samples[i + 1]!);
  }
  const n = arc.curve.segmentCount;
  return plotDrawing(
    [
      {
        title: m("arclength.functionPlotTitle"),
        xLabel: m("arclength.functionAxisU", { segments: String(n) }),
        yLabel: m("arclength.functionAxisA"),
        series: [
          { x: u, y: a, label: m("arclength.functionSeries") },
          {
            x: [0, n],
            y: [0, arc.totalLength],
            label: m("arclength.functionLine"),
            dash: "6 4",
            color: "#9a9a9a",
          },
        ],
      },
    ],
    { width: 640, panelHeight: 380 },
  );
}

/** Per path: L, its error estimate, chord tables against L, and max |A(u(s)) − s| per inversion mode. */
export function arcLengthErrorTable(
  scenes: MotionScene[],
  m: FiguresMessages,
  id = "arclength-error",
): FigureTable {
  return lazyTable(id, () => ({
    title: m("arclength.errorTitle"),
    caption: m("arclength.errorCaption", {
      chords: CHORD_TABLES.join(", "),
      checks: String(INVERSION_CHECKS),
    }),
    header: [
      ...m("arclength.errorHeaderStart", { returnObjects: true }),
      ...CHORD_TABLES.map((n) => m("arclength.errorHeaderChord", { n: String(n) })),
      ...INVERSION_MODES.map((mode) => m("arclength.errorHeaderInversion", { mode })),
    ],
    rows: errorRows(scenes, m),
  }));
}

/** The error table's rows: per path L, its error estimate, the chord tables' errors and the inversions'. */
function errorRows(scenes: MotionScene[], m: FiguresMessages): string[][] {
  const location: CurveLocation = { segment: 0, u: 0 };
  return scenes.map((scene) => {
    const curve = buildPathCurve(scene.path);
    const arc = new ArcLengthParameterization(curve);
    const L = arc.totalLength;
    const chords = CHORD_TABLES.map((steps) => {
      const table = chordTableLength(curve, steps);
      return formatNumber((L - table) / L, 3);
    });
    const inversion = INVERSION_MODES.map((mode) => {
      let worst = 0;
      for (let i = 0; i < INVERSION_CHECKS; i++) {
        const s = (L * i) / (INVERSION_CHECKS - 1);
        arc.parameterAtLength(s, location, mode);
        worst = Math.max(worst, Math.abs(arc.arcLengthAt(location.segment, location.u) - s));
      }
      return formatNumber(worst / L, 3);
    });
    return [
      sceneTitle(m, scene.title),
      formatNumber(L, 7),
      formatNumber(arc.lengthError, 3),
      ...chords,
      ...inversion,
    ];
  });
}
