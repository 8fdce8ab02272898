import { type PlotFrame, plotDataX, plotDataY } from "@animlab/core";
import { t } from "../i18n/index.js";
import { formatNumber } from "../ui/format.js";
import { setSvgAttributes, svgEl } from "../ui/svg.js";
import type { InteractivePlot } from "./interactivePlot.js";

// The edit the handles make, with them: fetched with the first velocity curve (SpeedPanel).
export { withKeySpeed } from "./keySpeedEdit.js";

/** One key of the velocity curve as the v(t) plot shows it, in real units. */
export interface VelocityKeyHandle {
  /** Seconds. */
  time: number;
  /** The speed there (length units per second): core's v at the key. */
  speed: number;
}

export interface VelocityKeyHandlesOptions {
  /**
   * Sets the speed at key `index` to `speed` (length units per second; one undo step per
   * `mergeKey`); false when refused.
   */
  setSpeed(index: number, speed: number, mergeKey: string): boolean;
  /** A double click on the plot: a key at `time` seconds on the curve as it is. */
  addKey(time: number): void;
  /** A drag or a run of key presses ended: the next edit is a new undo step. */
  endGesture(): void;
}

const RADIUS = 5.5;
/** Decimals of a dragged speed (length units per second). */
const SPEED_DECIMALS = 2;
let gestureCounter = 0;

/**
 * The velocity curve's keys on the v(t) plot, as handles to drag up and down: a key's height is
 * the speed there, and dragging it sets that speed (core's keysWithKeySpeed keeps the key times
 * and both ends, so the object still arrives on time; the other intervals take up the change).
 * The pointer is read through the plot's frame as it was when the drag began, so the plot's
 * axes rescaling under the drag does not make the key run away. Arrow keys on a focused handle
 * nudge it (Shift: ten times as much); a double click on the plot adds a key there.
 */
export class VelocityKeyHandles {
  private readonly layer: SVGGElement;
  private handles: VelocityKeyHandle[] = [];
  private drag: {
    pointerId: number;
    index: number;
    frame: PlotFrame;
    offset: number;
    mergeKey: string;
  } | null = null;
  /** A step of the arrow keys, length units per second (set with the keys: 2% of the plot's height). */
  private step = 0.1;

  constructor(
    private readonly plot: InteractivePlot,
    private readonly options: VelocityKeyHandlesOptions,
  ) {
    this.layer = svgEl("g", { class: "velocity-keys", "data-testid": "velocity-keys" });
    plot.overlay.append(this.layer);
    plot.onLayout(() => this.place());
    plot.svg.addEventListener("dblclick", (event) => {
      if (this.handles.length === 0 || !plot.frame) return;
      const box = plot.svg.getBoundingClientRect();
      const time = plotDataX(plot.frame, event.clientX - box.left);
      const last = this.handles[this.handles.length - 1]!.time;
      if (time > 0 && time < last) options.addKey(time);
    });
  }

  /** Shows `handles` (none: the profile has no keys to drag). */
  setKeys(handles: readonly VelocityKeyHandle[]): void {
    this.handles = [...handles];
    const count = handles.length;
    if (this.layer.childElementCount !== count) {
      this.layer.replaceChildren(...handles.map((_, index) => this.handleElement(index)));
    }
    this.plot.svg.classList.toggle("velocity-editable", count > 0);
    this.place();
  }

  private handleElement(index: number): SVGCircleElement {
    const circle = svgEl("circle", {
      class: "velocity-key",
      r: RADIUS,
      tabindex: 0,
      role: "slider",
      "data-testid": `velocity-key-${index}`,
      "data-index": index,
    });
    circle.addEventListener("pointerdown", (event) => this.onPointerDown(event, index));
    circle.addEventListener("pointermove", (event) => this.onPointerMove(event));
    circle.addEventListener("pointerup", (event) => this.endDrag(event.pointerId));
    circle.addEventListener("pointercancel", (event) => this.endDrag(event.pointerId));
    circle.addEventListener("keydown", (event) => this.onKeyDown(event, index));
    circle.addEventListener("keyup", (event) => {
      if (event.key === "ArrowUp" || event.key === "ArrowDown") this.options.endGesture();
    });
    // A double click on a key is not "add a key here".
    circle.addEventListener("dblclick", (event) => event.stopPropagation());
    return circle;
  }

  /** Puts every handle at its key (after a new layout of the plot or new keys). */
  private place(): void {
    const frame = this.plot.frame;
    if (frame) this.step = Math.max(1e-6, (frame.yRange.max - frame.yRange.min) / 50);
    this.handles.forEach((handle, index) => {
      const circle = this.layer.children[index] as SVGCircleElement | undefined;
      if (!circle) return;
      const at = this.plot.pixel(handle.time, handle.speed);
      setSvgAttributes(circle, {
        cx: at ? round(at[0]) : -100,
        cy: at ? round(at[1]) : -100,
        "data-time": handle.time,
        "data-speed": handle.speed,
        "aria-label": t("motionKeys:speedKeys.key", {
          index,
          time: formatNumber(handle.time, 3),
          speed: formatNumber(handle.speed, SPEED_DECIMALS),
        }),
        "aria-valuenow": handle.speed,
      });
    });
  }

  private onPointerDown(event: PointerEvent, index: number): void {
    const frame = this.plot.frame;
    const handle = this.handles[index];
    if (event.button !== 0 || !frame || !handle) return;
    // The plot's own press seeks the timeline; a press on a key drags the key instead.
    event.stopPropagation();
    event.preventDefault();
    const target = event.currentTarget as SVGCircleElement;
    target.setPointerCapture(event.pointerId);
    target.focus({ preventScroll: true });
    gestureCounter += 1;
    const y = event.clientY - this.plot.svg.getBoundingClientRect().top;
    this.drag = {
      pointerId: event.pointerId,
      index,
      frame: { ...frame },
      offset: plotDataY(frame, y) - handle.speed,
      mergeKey: `velocity-key:${gestureCounter}`,
    };
    this.plot.svg.classList.add("dragging-key");
  }

  private onPointerMove(event: PointerEvent): void {
    const drag = this.drag;
    if (!drag || drag.pointerId !== event.pointerId) return;
    const y = event.clientY - this.plot.svg.getBoundingClientRect().top;
    const speed = roundTo(Math.max(0, plotDataY(drag.frame, y) - drag.offset), SPEED_DECIMALS);
    if (speed !== roundTo(this.handles[drag.index]?.speed ?? Number.NaN, SPEED_DECIMALS))
      this.options.setSpeed(drag.index, speed, drag.mergeKey);
  }

  private endDrag(pointerId: number): void {
    const drag = this.drag;
    if (!drag || drag.pointerId !== pointerId) return;
    const circle = this.layer.children[drag.index] as SVGCircleElement | undefined;
    if (circle?.hasPointerCapture(pointerId)) circle.releasePointerCapture(pointerId);
    this.drag = null;
    this.plot.svg.classList.remove("dragging-key");
    this.options.endGesture();
  }

  private onKeyDown(event: KeyboardEvent, index: number): void {
    if (event.key !== "ArrowUp" && event.key !== "ArrowDown") return;
    const handle = this.handles[index];
    if (!handle) return;
    event.preventDefault();
    event.stopPropagation();
    const step = (event.shiftKey ? 10 : 1) * this.step * (event.key === "ArrowUp" ? 1 : -1);
    const speed = roundTo(Math.max(0, handle.speed + step), SPEED_DECIMALS);
    this.options.setSpeed(index, speed, `velocity-key-nudge:${index}`);
  }
}

function roundTo(value: number, decimals: number): number {
  return Math.round(value * 10 ** decimals) / 10 ** decimals;
}

function round(value: number): number {
  return Math.round(value * 100) / 100;
}
