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
import { type AnimationSettings, findSceneAnimation } from "@animlab/core/animation";
import { readExample } from "./examples.js";
import { type FigureSection, type FigureTable, formatNumber } from "./figureSet.js";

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
export function arcLengthSection(examples: string): FigureSection {
  const uniform = readExample(examples, "motion-uniform-vs-arclength.json", "motion");
  const car = readExample(examples, "motion-car-road.json", "motion");
  const drawn = readExample(examples, "motion-velocity-curve.json", "motion");
  const flight = readExample(examples, "motion-flight-3d.json", "motion");
  const drawnProfile = drawn.motion.profile;
  const profiles: { name: string; label: string; profile: SpeedProfileSpec }[] = [
    { name: "constant", label: "constant speed", profile: { type: "constant" } },
    { name: "sine", label: "sine ease in / ease out", profile: { type: "sine" } },
    {
      name: "sine-cruise",
      label: "sine ease with cruise (0.2, 0.8)",
      profile: { type: "sine-cruise", easeIn: 0.2, easeOut: 0.8 },
    },
    {
      name: "accelerate-cruise-decelerate",
      label: "accelerate, cruise, decelerate (0.25, 0.75)",
      profile: { type: "accelerate-cruise-decelerate", accelerateUntil: 0.25, decelerateFrom: 0.75 },
    },
    { name: "velocity-curve", label: "drawn distance–time curve", profile: drawnProfile },
  ];
  const carAnimation = findSceneAnimation(car, "motion");
  const settings: AnimationSettings = {
    width: CAR_GIF.width,
    height: CAR_GIF.height,
    fps: CAR_GIF.fps,
    duration: car.motion.duration,
    loop: false,
  };
  return {
    id: "arclength",
    title: "Arc-length parameterization and speed control",
    reportTitle: "路径曲线弧长参数化 Arc-length parameterization",
    discuss: [
      "Why equal steps of the curve parameter u are not equal distances (the markers bunch where the curve is slow in u).",
      "How s = A(u) is integrated (adaptive Gauss–Legendre) and inverted (bisection or Newton), with the corrected signs of the course's formulas.",
      "What each speed profile does to s(t), v(t) and a(t), and how large the arc-length errors are.",
    ],
    figures: [
      {
        kind: "picture",
        name: "arclength/uniform-vs-arclength",
        title: uniform.title,
        caption: `${uniform.title}: on the same path, ${uniform.display.markerCount} markers at equal steps of u (orange rings) and the object at ${uniform.display.markerCount} equal time steps at constant speed, which are equal arc-length steps (blue dots).`,
        draw: () => motionSceneDrawing(uniform),
      },
      {
        kind: "picture",
        name: "arclength/arc-length-function",
        title: "The arc length A(u) against the curve parameter u",
        caption: `${uniform.title}: the arc length A(U) from the start against the global curve parameter U = i + u (segment i), from animlab's adaptive Gauss–Legendre integral, with the straight line A = L·U/n that equal steps of u would need. Where A is steeper than the line, a step of u covers more distance.`,
        draw: () => arcLengthFunctionPlot(uniform),
      },
      ...profiles.map(({ name, label, profile }) => ({
        kind: "picture" as const,
        name: `arclength/speed-${name}`,
        title: `s(t), v(t), a(t): ${label}`,
        caption: `Speed profile “${label}” on the car's road (${car.motion.duration} s): distance s(t), speed v(t) and acceleration a(t), from the motion computed by animlab (${PLOT_SAMPLES} samples).`,
        draw: () => speedPlots({ ...car, motion: { ...car.motion, profile } }, label),
      })),
      {
        kind: "animation",
        name: "arclength/car",
        title: car.title,
        caption: `${car.title}: the car animation, ${car.motion.duration} s at ${CAR_GIF.fps} fps (${CAR_GIF.width} × ${CAR_GIF.height} px).`,
        frameCount: carGifFrames(car),
        source: () => carAnimation.create(car, settings),
      },
    ],
    tables: [arcLengthErrorTable([car, uniform, drawn, flight])],
  };
}

/** s(t), v(t), a(t) of a motion, sampled from core's Motion (real units). */
function speedPlots(scene: MotionScene, label: string) {
  const series = speedSeries(buildSceneMotion(scene).motion, PLOT_SAMPLES);
  const plot = (title: string, yLabel: string, values: Float64Array): PlotSpec => ({
    title,
    xLabel: "t (s)",
    yLabel,
    series: [{ x: series.times, y: values }],
  });
  return plotDrawing(
    [
      plot(`s(t): distance along the path — ${label}`, "s (units)", series.distance),
      plot("v(t): speed", "v (units/s)", series.speed),
      plot("a(t): acceleration", "a (units/s²)", series.acceleration),
    ],
    { width: 640, panelHeight: 190 },
  );
}

/** A(U) against U = i + u for a motion's path, beside the line a uniform parameterization would be. */
function arcLengthFunctionPlot(scene: MotionScene) {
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
        title: "A(U): arc length against the curve parameter",
        xLabel: `U = i + u (segment i of ${n})`,
        yLabel: "A (units)",
        series: [
          { x: u, y: a, label: "A(U), adaptive Gauss–Legendre" },
          {
            x: [0, n],
            y: [0, arc.totalLength],
            label: "L·U / n (if u were arc length)",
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
function arcLengthErrorTable(scenes: MotionScene[]): FigureTable {
  const location: CurveLocation = { segment: 0, u: 0 };
  const rows = scenes.map((scene) => {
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
    return [scene.title, formatNumber(L, 7), formatNumber(arc.lengthError, 3), ...chords, ...inversion];
  });
  return {
    id: "arclength-error",
    title: "Arc-length error",
    caption: `For each example path: the length L = A(1) by adaptive Gauss–Legendre quadrature and its error estimate; the relative error (L − L_table) / L of a chord table (a polyline of ${CHORD_TABLES.join(", ")} chords per segment), and the largest |A(u(s)) − s| / L over ${INVERSION_CHECKS} evenly spaced s by each inversion of u = A⁻¹(s).`,
    header: [
      "path",
      "L (adaptive GL)",
      "error estimate of L",
      ...CHORD_TABLES.map((n) => `chord table, ${n}/segment: (L − L_n) / L`),
      ...INVERSION_MODES.map((mode) => `max |A(u(s)) − s| / L, ${mode}`),
    ],
    rows,
  };
}
