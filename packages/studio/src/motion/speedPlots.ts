import type { Motion, PlotSpec, SpeedSeries } from "@animlab/core";
import { t } from "../i18n/index.js";
import { formatFixed, formatNumber } from "../ui/format.js";
import { InteractivePlot } from "./interactivePlot.js";
import type { PlotReadout, ReadoutValue } from "./plotReadout.js";

export type PlotName = "s" | "v" | "a";

/** Decimals of the values shown on hover (the readout and the crosshair labels). */
export const TIME_DECIMALS = 3;
export const VALUE_DECIMALS = 2;

interface PlotKind {
  name: PlotName;
  /** The plot's accessible name; its drawn title is "<name>(t) (<unit>)", short enough for a small tile. */
  title: string;
  unit: (length: string) => string;
  color: string;
  values: (series: SpeedSeries) => Float64Array;
}

/** The course's colours for the three curves (distance blue, speed sky blue, acceleration vermilion). */
const PLOTS: readonly PlotKind[] = [
  { name: "s", title: t("motion:plots.s"), unit: (l) => l, color: "#1f4e9c", values: (s) => s.distance },
  { name: "v", title: t("motion:plots.v"), unit: (l) => `${l}/s`, color: "#0072b2", values: (s) => s.speed },
  {
    name: "a",
    title: t("motion:plots.a"),
    unit: (l) => `${l}/s²`,
    color: "#d55e00",
    values: (s) => s.acceleration,
  },
];

export interface SpeedPlotsOptions {
  /** Moves the lab's clock to `time` seconds (a press or drag on a plot). */
  seek(time: number): void;
  /** Where the hovered values are written. */
  readout: PlotReadout;
}

/**
 * Live plots of the motion's distance s(t), speed v(t) and acceleration a(t) in real units
 * (the scene's length units and seconds), drawn by core's plotShapes from core's speedSeries
 * of the built motion, with the current time's cursor. Hovering one shows the crosshair on all
 * three at that time, with t, s, v, a from core's Motion.kinematicsAt (exact, not read off the
 * polyline); pressing or dragging seeks the timeline there.
 */
export class SpeedPlots {
  readonly plots: Map<PlotName, InteractivePlot>;
  private motion: Motion | null = null;
  private length = "units";
  private hoverTime: number | null = null;

  constructor(private readonly options: SpeedPlotsOptions) {
    this.plots = new Map(
      PLOTS.map((kind) => [
        kind.name,
        new InteractivePlot({
          testId: `plot-${kind.name}`,
          label: kind.title,
          hover: (t) => this.hover(t),
          seek: (t) => options.seek(t),
        }),
      ]),
    );
  }

  /** The plots' elements, s, v, a. */
  get elements(): HTMLElement[] {
    return [...this.plots.values()].map((plot) => plot.element);
  }

  render(series: SpeedSeries, motion: Motion, length = "units"): void {
    this.motion = motion;
    this.length = length;
    const { duration } = series;
    for (const kind of PLOTS) {
      const unit = kind.unit(length);
      const spec: PlotSpec = {
        title: `${kind.name}(t) (${unit})`,
        xLabel: "",
        yLabel: "",
        series: [{ x: series.times, y: kind.values(series), color: kind.color, label: kind.name }],
      };
      this.plots
        .get(kind.name)!
        .setSpec(
          spec,
          [0, duration],
          t("motion:plots.label", { title: kind.title, unit, duration: formatNumber(duration) }),
        );
    }
    if (this.hoverTime !== null) this.hover(this.hoverTime);
  }

  setTime(time: number): void {
    for (const plot of this.plots.values()) plot.setCursor(time);
  }

  /** The crosshair on all three plots at time `t` (null: hidden), and the readout. */
  private hover(t: number | null): void {
    this.hoverTime = t;
    const { motion } = this;
    if (t === null || !motion) {
      for (const plot of this.plots.values()) plot.setHover(null);
      this.options.readout.show(null);
      return;
    }
    const at = motion.kinematicsAt(t);
    const values: Record<PlotName, number> = { s: at.s, v: at.speed, a: at.acceleration };
    const readout: ReadoutValue[] = [
      { key: "t", label: "t", value: at.time, text: formatFixed(at.time, TIME_DECIMALS), unit: "s" },
    ];
    for (const kind of PLOTS) {
      const value = values[kind.name];
      const text = formatNumber(value, VALUE_DECIMALS);
      this.plots.get(kind.name)!.setHover({ x: at.time, y: value, text: `${kind.name} = ${text}` });
      readout.push({ key: kind.name, label: kind.name, value, text, unit: kind.unit(this.length) });
    }
    this.options.readout.show(readout);
  }
}
