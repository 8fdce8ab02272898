import type { MotionSample, MotionScene, SceneMotion } from "@animlab/core";
import { t } from "../i18n/index.js";
import { formatFixed, formatNumber } from "../ui/format.js";

/** One line of the Motion lab's numbers panel. */
export interface ReadoutRow {
  /** Stable name (the row's test id is `motion-<id>`). */
  id: string;
  label: string;
  text: string;
  /** The raw number shown, for tests and copy-paste. */
  value: number;
}

const DEGREES = 180 / Math.PI;

function segmentName(scene: MotionScene, segment: number): string {
  const n = scene.path.points.length;
  const next = scene.path.closed ? (segment + 1) % n : segment + 1;
  return `${segment} (P${segment} → P${next})`;
}

/**
 * The numbers of the motion at one instant, all from core: the time, the arc length s the
 * profile asks for, where u = A⁻¹(s) puts it (segment and u), A of that point (the inversion's
 * round trip), speed and acceleration, heading or bank, the path length, and where naive equal
 * steps of u would put the object at the same time.
 */
export function motionReadout(scene: MotionScene, built: SceneMotion, sample: MotionSample): ReadoutRow[] {
  const { arc, motion } = built;
  const L = arc.totalLength;
  const fps = scene.motion.fps;
  const rows: ReadoutRow[] = [
    {
      id: "time",
      label: "t",
      text: t("motion:readout.time", {
        time: formatFixed(sample.time, 3),
        frame: Math.round(sample.time * fps),
        frames: Math.round(motion.duration * fps),
      }),
      value: sample.time,
    },
    {
      id: "s",
      label: t("motion:readout.s"),
      text: `${formatNumber(sample.s, 2)} / ${formatNumber(L, 2)} (${formatFixed(L > 0 ? (100 * sample.s) / L : 0, 1)} %)`,
      value: sample.s,
    },
    {
      id: "segment",
      label: t("motion:readout.segment"),
      text: segmentName(scene, sample.segment),
      value: sample.segment,
    },
    { id: "u", label: "u = A⁻¹(s)", text: formatFixed(sample.u, 4), value: sample.u },
  ];
  const a = arc.arcLengthAt(sample.segment, sample.u);
  rows.push({
    id: "arc-length-at",
    label: "A(i, u)",
    text: `${formatNumber(a, 4)} (|A − s| = ${formatNumber(Math.abs(a - sample.s), 9)})`,
    value: a,
  });
  rows.push(
    {
      id: "speed",
      label: t("motion:readout.speed"),
      text: t("motion:readout.speedValue", { value: formatNumber(sample.speed, 3), unit: t("motion:units") }),
      value: sample.speed,
    },
    {
      id: "acceleration",
      label: t("motion:readout.acceleration"),
      text: t("motion:readout.accelerationValue", {
        value: formatNumber(sample.acceleration, 3),
        unit: t("motion:units"),
      }),
      value: sample.acceleration,
    },
  );
  if (sample.heading !== undefined) {
    const heading = sample.heading * DEGREES;
    rows.push({
      id: "heading",
      label: t("motion:readout.heading"),
      text: `${formatFixed(heading, 1)}°`,
      value: heading,
    });
  }
  if (sample.bank !== undefined) {
    const bank = sample.bank * DEGREES;
    rows.push({ id: "bank", label: t("motion:readout.bank"), text: `${formatFixed(bank, 1)}°`, value: bank });
  }
  return rows;
}

/** The path's length and the error estimate of the quadrature. */
export function lengthRows(built: SceneMotion): ReadoutRow[] {
  const { arc } = built;
  return [
    {
      id: "length",
      label: t("motion:readout.length"),
      text: `${formatNumber(arc.totalLength, 4)} (± ${arc.lengthError.toExponential(1)})`,
      value: arc.totalLength,
    },
    {
      id: "segments",
      label: t("motion:readout.segments"),
      text: String(built.curve.segmentCount),
      value: built.curve.segmentCount,
    },
  ];
}

/**
 * Where naive sampling puts the object at normalised time x: equal steps of the global curve
 * parameter (segment + u) over [0, segmentCount], as core's uniformParameterPositions spaces
 * them, and the arc length there (core's A).
 */
export function naiveRows(built: SceneMotion, x: number): ReadoutRow[] {
  const { curve, arc } = built;
  const { segment, u } = curve.locate(Math.min(1, Math.max(0, x)) * curve.segmentCount, { segment: 0, u: 0 });
  const s = arc.arcLengthAt(segment, u);
  return [
    {
      id: "naive-u",
      label: t("motion:readout.naiveSegment"),
      text: `${segment}, ${formatFixed(u, 4)}`,
      value: segment + u,
    },
    { id: "naive-s", label: t("motion:readout.naiveA"), text: formatNumber(s, 3), value: s },
  ];
}
