import { type DistanceTimeFunction, type SpeedProfileSpec, speedProfileFunction } from "@animlab/core";
import { t } from "../i18n/index.js";
import type { TimingKey } from "./timingKeyEdits.js";

export type ProfileType = SpeedProfileSpec["type"];

export interface SpeedPreset {
  type: ProfileType;
  label: string;
  /** The normalised distance-time function, as the course writes it. */
  formula: string;
}

/** The preset of `type`, its label and formula from the motion catalog. */
function preset(type: ProfileType): SpeedPreset {
  return {
    type,
    label: t(`motion:speed.presets.${type}.label`),
    formula: t(`motion:speed.presets.${type}.formula`),
  };
}

/** The speed profiles of core's scene format, in the order the preset menu lists them. */
export const SPEED_PRESETS: readonly SpeedPreset[] = [
  preset("constant"),
  preset("sine"),
  preset("sine-cruise"),
  preset("accelerate-cruise-decelerate"),
  preset("velocity-curve"),
  preset("ease"),
  preset("path-keys"),
];

/**
 * What a switch of preset may need from the motion as built: its normalised distance-time
 * function (path keys have no profile function of their own), and the timing keys that keep
 * its start and end (timingKeyEdits.seedTimingKeys).
 */
export interface PresetContext {
  fn?: DistanceTimeFunction;
  seedKeys?: () => TimingKey[];
}

/** Times at which a new velocity curve takes its keys from the previous profile. */
const SEED_TIMES = [0, 0.25, 0.5, 0.75, 1];

const round3 = (value: number) => Math.round(value * 1000) / 1000;

/**
 * The profile of `type` to switch to from `current`, so the motion changes as little as the
 * new type allows: the two ease times carry over between the two eased profiles, and a new
 * velocity curve gets keys on the current profile's distance-time curve (core's
 * speedProfileFunction, or the built motion's, sampled at t = 0, ¼, ½, ¾, 1); a standard ease
 * starts as ease-in-out, and timing keys start with the motion's start and end.
 */
export function presetProfile(
  type: ProfileType,
  current: SpeedProfileSpec,
  context: PresetContext = {},
): SpeedProfileSpec {
  if (type === current.type) return current;
  const eased =
    current.type === "sine-cruise"
      ? { first: current.easeIn, second: current.easeOut }
      : current.type === "accelerate-cruise-decelerate"
        ? { first: current.accelerateUntil, second: current.decelerateFrom }
        : undefined;
  switch (type) {
    case "constant":
      return { type: "constant" };
    case "sine":
      return { type: "sine" };
    case "sine-cruise":
      return { type: "sine-cruise", easeIn: eased?.first ?? 0.2, easeOut: eased?.second ?? 0.8 };
    case "accelerate-cruise-decelerate":
      return {
        type: "accelerate-cruise-decelerate",
        accelerateUntil: eased?.first ?? 0.25,
        decelerateFrom: eased?.second ?? 0.75,
      };
    case "ease":
      return { type: "ease", ease: "ease-in-out" };
    case "path-keys":
      return { type: "path-keys", keys: context.seedKeys?.() ?? [{ time: 0, point: 0 }] };
    case "velocity-curve": {
      const f = context.fn ?? speedProfileFunction(current);
      const keys = SEED_TIMES.map((t) => ({ t, s: round3(Math.min(1, Math.max(0, f.distance(t)))) }));
      return { type: "velocity-curve", keys, tension: 0.5 };
    }
  }
}

export function presetOf(type: ProfileType): SpeedPreset {
  return SPEED_PRESETS.find((preset) => preset.type === type) ?? SPEED_PRESETS[0]!;
}
