import type { DistanceTimeFunction, DistanceTimeKey, SpeedProfileSpec } from "@animlab/core";
import { t } from "../i18n/index.js";
import { setSvgAttributes, svgEl, svgText } from "../ui/svg.js";
import { clientToDrawing, drawingUnitsPerPixel } from "../view2d/pointerMapping.js";
import { LinearScale, polylinePoints } from "./plotScale.js";

/** The editor's picture size (SVG user units; the element scales to its box). */
const WIDTH = 224;
const HEIGHT = 172;
const PLOT = { left: 34, right: 216, top: 8, bottom: 138 };
const CURVE_SAMPLES = 201;
const GRAB_RADIUS = 10;
const CLICK_SLOP_PX = 4;
const GRID = [0, 0.25, 0.5, 0.75, 1];

/** The two ease times of the eased profiles, as handle 0 and handle 1. */
export type EaseHandle = 0 | 1;

export interface SpeedCurveEditorOptions {
  /** Moves velocity-curve key `index` (one undo step per `mergeKey`); false when refused. */
  moveKey(index: number, key: DistanceTimeKey, mergeKey: string): boolean;
  addKey(key: DistanceTimeKey): void;
  deleteKey(index: number): void;
  selectKey(index: number | null): void;
  /**
   * Retimes timing key `index` (path keys) to normalised time `t` (one undo step per
   * `mergeKey`); false when refused.
   */
  moveTimingKey(index: number, t: number, mergeKey: string): boolean;
  /** Moves the end of the ease in (0) or the start of the ease out (1) to time `t`. */
  moveHandle(handle: EaseHandle, t: number, mergeKey: string): boolean;
  /** A drag or a run of key presses ended: the next edit is a new undo step. */
  endGesture(): void;
}

export interface SpeedCurveState {
  profile: SpeedProfileSpec;
  /** core's distance-time function of the profile. */
  fn: DistanceTimeFunction;
  selectedKey: number | null;
  /**
   * Path keys: each key's place on the graph, (t_k / T, s_k / L); dragged along t only (a
   * key's place is a control point or a distance, edited in the Timing keys panel).
   */
  timingKeys?: readonly DistanceTimeKey[];
}

type Drag =
  | { kind: "key"; pointerId: number; index: number; offset: [number, number]; mergeKey: string }
  | { kind: "handle"; pointerId: number; handle: EaseHandle; offset: number; mergeKey: string };

let gestureCounter = 0;
const round = (value: number, decimals: number) => Math.round(value * 10 ** decimals) / 10 ** decimals;
const clamp01 = (value: number) => Math.min(1, Math.max(0, value));

/** The ease times of an eased profile, or null for the others. */
export function easeTimes(profile: SpeedProfileSpec): [number, number] | null {
  if (profile.type === "sine-cruise") return [profile.easeIn, profile.easeOut];
  if (profile.type === "accelerate-cruise-decelerate")
    return [profile.accelerateUntil, profile.decelerateFrom];
  return null;
}

/**
 * The (t, s) graph of the speed profile's normalised distance-time curve s(t), drawn from
 * core's distance function. A velocity curve shows its keys: drag one to move it, click on
 * the graph to add one, select one and press Delete to remove it (arrow keys nudge it). The
 * eased profiles show their two ease times as handles to drag along t. Every change is an edit
 * that core validates; a refused one (time going back) leaves the curve as it was.
 */
export class SpeedCurveEditor {
  readonly element: SVGSVGElement;
  private readonly x = new LinearScale(0, 1, PLOT.left, PLOT.right);
  private readonly y = new LinearScale(0, 1, PLOT.bottom, PLOT.top);
  private readonly curve: SVGPolylineElement;
  private readonly handleLayer: SVGGElement;
  private readonly keyLayer: SVGGElement;
  private readonly cursor: SVGLineElement;
  private readonly cursorDot: SVGCircleElement;
  /** "s / D": the profile's share of the stretch travelled; "s / L" for path keys (the whole path). */
  private readonly distanceAxis: SVGTextElement;
  private state: SpeedCurveState | null = null;
  private drag: Drag | null = null;
  /**
   * The pointer mapping when the drag started: the gesture keeps it, so a change of layout
   * during the drag (a message appearing) does not make the key jump.
   */
  private gestureMatrix: DOMMatrix | null = null;
  private press: { pointerId: number; clientX: number; clientY: number } | null = null;

  constructor(private readonly options: SpeedCurveEditorOptions) {
    const { left, right, top, bottom } = PLOT;
    const grid = svgEl("g", { class: "plot-grid" });
    for (const v of GRID) {
      grid.append(
        svgEl("line", { x1: this.x.map(v), x2: this.x.map(v), y1: top, y2: bottom }),
        svgEl("line", { x1: left, x2: right, y1: this.y.map(v), y2: this.y.map(v) }),
      );
    }
    this.distanceAxis = svgText(t("motion:speed.axisDistance"), {
      x: 0,
      y: 0,
      "text-anchor": "middle",
      class: "axis-title",
      transform: `translate(9 ${(top + bottom) / 2}) rotate(-90)`,
    });
    const labels = svgEl("g", { class: "plot-labels" });
    for (const v of [0, 0.5, 1]) {
      labels.append(
        svgText(String(v), { x: this.x.map(v), y: bottom + 12, "text-anchor": "middle" }),
        svgText(String(v), { x: left - 5, y: this.y.map(v) + 3.5, "text-anchor": "end" }),
      );
    }
    labels.append(
      svgText(t("motion:speed.axisTime"), {
        x: (left + right) / 2,
        y: HEIGHT - 6,
        "text-anchor": "middle",
        class: "axis-title",
      }),
      this.distanceAxis,
    );
    const clipId = `speed-clip-${Math.random().toString(36).slice(2)}`;
    const clip = svgEl("clipPath", { id: clipId }, [
      svgEl("rect", { x: left - 8, y: top - 8, width: right - left + 16, height: bottom - top + 16 }),
    ]);
    const diagonal = svgEl("line", {
      class: "speed-reference",
      x1: this.x.map(0),
      y1: this.y.map(0),
      x2: this.x.map(1),
      y2: this.y.map(1),
    });
    this.curve = svgEl("polyline", {
      class: "speed-curve",
      "data-testid": "speed-curve",
      "clip-path": `url(#${clipId})`,
    });
    this.cursor = svgEl("line", { class: "time-cursor", y1: top, y2: bottom });
    this.cursorDot = svgEl("circle", { class: "time-dot", r: 3.5 });
    this.handleLayer = svgEl("g", { class: "speed-handles" });
    this.keyLayer = svgEl("g", { class: "speed-keys" });
    this.element = svgEl(
      "svg",
      {
        class: "speed-editor",
        viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
        role: "application",
        tabindex: 0,
        "data-testid": "speed-editor",
        "aria-label": t("motion:speed.editorLabel"),
      },
      [
        svgEl("defs", {}, [clip]),
        svgEl("rect", { class: "plot-frame", x: left, y: top, width: right - left, height: bottom - top }),
        grid,
        labels,
        diagonal,
        this.curve,
        this.cursor,
        this.cursorDot,
        this.handleLayer,
        this.keyLayer,
      ],
    );
    this.element.addEventListener("pointerdown", (event) => this.onPointerDown(event));
    this.element.addEventListener("pointermove", (event) => this.onPointerMove(event));
    this.element.addEventListener("pointerup", (event) => this.onPointerUp(event));
    this.element.addEventListener("pointercancel", (event) => this.endDrag(event.pointerId));
    this.element.addEventListener("keydown", (event) => this.onKeyDown(event));
    this.element.addEventListener("keyup", (event) => {
      if (event.key.startsWith("Arrow")) this.options.endGesture();
    });
  }

  /** Draws the profile (after every change of it or of the selected key). */
  render(state: SpeedCurveState): void {
    this.state = state;
    const xs = new Float64Array(CURVE_SAMPLES);
    const ys = new Float64Array(CURVE_SAMPLES);
    for (let i = 0; i < CURVE_SAMPLES; i++) {
      const t = i / (CURVE_SAMPLES - 1);
      xs[i] = this.x.map(t);
      ys[i] = this.y.map(state.fn.distance(t));
    }
    setSvgAttributes(this.curve, { points: polylinePoints(xs, ys) });
    this.element.dataset.profile = state.profile.type;
    this.distanceAxis.textContent =
      state.profile.type === "path-keys" ? t("motionKeys:axisDistance") : t("motion:speed.axisDistance");

    const ease = easeTimes(state.profile);
    this.handleLayer.replaceChildren(
      ...(ease ?? []).map((t, handle) =>
        svgEl("g", { class: "speed-handle", "data-testid": `speed-handle-${handle}`, "data-t": t }, [
          svgEl("line", { x1: this.x.map(t), x2: this.x.map(t), y1: PLOT.top, y2: PLOT.bottom }),
          svgEl("circle", { cx: this.x.map(t), cy: this.y.map(state.fn.distance(t)), r: 5.5 }),
        ]),
      ),
    );
    const keys = this.keys();
    const timing = this.timingMode();
    this.keyLayer.replaceChildren(
      ...keys.map((key, index) =>
        svgEl("circle", {
          class: `${index === state.selectedKey ? "speed-key selected" : "speed-key"}${timing ? " timing" : ""}`,
          "data-testid": timing ? `speed-timing-key-${index}` : `speed-key-${index}`,
          "data-index": index,
          "data-t": key.t,
          "data-s": key.s,
          cx: round(this.x.map(key.t), 2),
          cy: round(this.y.map(key.s), 2),
          r: 5,
        }),
      ),
    );
    this.element.classList.toggle("editable", keys.length > 0);
  }

  /** Moves the time cursor to normalised time `x` (every frame while playing). */
  setTime(x: number): void {
    if (!this.state) return;
    const px = this.x.map(clamp01(x));
    setSvgAttributes(this.cursor, { x1: px, x2: px });
    setSvgAttributes(this.cursorDot, { cx: px, cy: this.y.map(this.state.fn.distance(clamp01(x))) });
  }

  private keys(): readonly DistanceTimeKey[] {
    const profile = this.state?.profile;
    if (profile?.type === "path-keys") return this.state?.timingKeys ?? [];
    return profile?.type === "velocity-curve" ? profile.keys : [];
  }

  /** True when the keys shown are path timing keys (retimed by dragging, nothing added by clicks). */
  private timingMode(): boolean {
    return this.state?.profile.type === "path-keys";
  }

  private grabRadius(): number {
    return GRAB_RADIUS * Math.max(1, drawingUnitsPerPixel(this.element));
  }

  private keyAt(x: number, y: number): number | null {
    let best: number | null = null;
    let bestDistance = this.grabRadius();
    this.keys().forEach((key, index) => {
      const d = Math.hypot(this.x.map(key.t) - x, this.y.map(key.s) - y);
      if (d <= bestDistance) {
        bestDistance = d;
        best = index;
      }
    });
    return best;
  }

  private handleAt(x: number, y: number): EaseHandle | null {
    const ease = this.state ? easeTimes(this.state.profile) : null;
    if (!ease || !this.state) return null;
    let best: EaseHandle | null = null;
    let bestDistance = this.grabRadius();
    ease.forEach((t, handle) => {
      const d = Math.hypot(this.x.map(t) - x, this.y.map(this.state!.fn.distance(t)) - y);
      // The whole dashed line is a handle too (grab it anywhere along t).
      const alongLine =
        y >= PLOT.top && y <= PLOT.bottom ? Math.abs(this.x.map(t) - x) : Number.POSITIVE_INFINITY;
      const distance = Math.min(d, alongLine * 1.5);
      if (distance <= bestDistance) {
        bestDistance = distance;
        best = handle as EaseHandle;
      }
    });
    return best;
  }

  private onPointerDown(event: PointerEvent): void {
    if (event.button !== 0) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at) return;
    this.element.focus({ preventScroll: true });
    event.preventDefault();
    const key = this.keyAt(at[0], at[1]);
    gestureCounter += 1;
    if (key !== null) {
      const k = this.keys()[key]!;
      this.drag = {
        kind: "key",
        pointerId: event.pointerId,
        index: key,
        offset: [at[0] - this.x.map(k.t), at[1] - this.y.map(k.s)],
        mergeKey: `speed-key:${gestureCounter}`,
      };
      this.options.selectKey(key);
    } else {
      const handle = this.handleAt(at[0], at[1]);
      const ease = this.state ? easeTimes(this.state.profile) : null;
      if (handle !== null && ease) {
        this.drag = {
          kind: "handle",
          pointerId: event.pointerId,
          handle,
          offset: at[0] - this.x.map(ease[handle]),
          mergeKey: `speed-handle:${gestureCounter}`,
        };
      } else {
        this.press = { pointerId: event.pointerId, clientX: event.clientX, clientY: event.clientY };
        return;
      }
    }
    this.gestureMatrix = this.element.getScreenCTM()?.inverse() ?? null;
    this.element.setPointerCapture(event.pointerId);
    this.element.classList.add("dragging");
  }

  /** The pointer in the graph's user units (with the gesture's mapping while dragging). */
  private toGraph(event: PointerEvent): [number, number] | null {
    if (!this.gestureMatrix) return clientToDrawing(this.element, event.clientX, event.clientY);
    const point = new DOMPoint(event.clientX, event.clientY).matrixTransform(this.gestureMatrix);
    return [point.x, point.y];
  }

  private onPointerMove(event: PointerEvent): void {
    const drag = this.drag;
    if (!drag || drag.pointerId !== event.pointerId) return;
    const at = this.toGraph(event);
    if (!at) return;
    if (drag.kind === "key") {
      const keys = this.keys();
      const current = keys[drag.index];
      if (!current) return;
      if (this.timingMode()) {
        const t = clamp01(this.x.invert(at[0] - drag.offset[0]));
        if (t !== current.t) this.options.moveTimingKey(drag.index, t, drag.mergeKey);
        return;
      }
      const isEnd = drag.index === 0 || drag.index === keys.length - 1;
      const t = isEnd ? current.t : round(clamp01(this.x.invert(at[0] - drag.offset[0])), 3);
      const s = round(clamp01(this.y.invert(at[1] - drag.offset[1])), 3);
      if (t !== current.t || s !== current.s) this.options.moveKey(drag.index, { t, s }, drag.mergeKey);
    } else {
      const t = round(clamp01(this.x.invert(at[0] - drag.offset)), 2);
      const ease = this.state ? easeTimes(this.state.profile) : null;
      if (ease && ease[drag.handle] !== t) this.options.moveHandle(drag.handle, t, drag.mergeKey);
    }
  }

  private onPointerUp(event: PointerEvent): void {
    if (this.drag && this.drag.pointerId === event.pointerId) {
      this.endDrag(event.pointerId);
      return;
    }
    const press = this.press;
    this.press = null;
    if (!press || press.pointerId !== event.pointerId) return;
    if (Math.hypot(event.clientX - press.clientX, event.clientY - press.clientY) > CLICK_SLOP_PX) return;
    const at = clientToDrawing(this.element, event.clientX, event.clientY);
    if (!at || this.keys().length === 0 || this.timingMode()) {
      this.options.selectKey(null);
      return;
    }
    const inside = at[0] >= PLOT.left && at[0] <= PLOT.right && at[1] >= PLOT.top && at[1] <= PLOT.bottom;
    if (!inside) return;
    this.options.addKey({ t: round(this.x.invert(at[0]), 3), s: round(this.y.invert(at[1]), 3) });
  }

  private endDrag(pointerId: number): void {
    if (this.element.hasPointerCapture(pointerId)) this.element.releasePointerCapture(pointerId);
    if (this.drag) this.options.endGesture();
    this.drag = null;
    this.press = null;
    this.gestureMatrix = null;
    this.element.classList.remove("dragging");
  }

  private onKeyDown(event: KeyboardEvent): void {
    const index = this.state?.selectedKey ?? null;
    const keys = this.keys();
    const key = index === null ? undefined : keys[index];
    if (index === null || !key) return;
    if (this.timingMode()) {
      const step = (event.shiftKey ? 0.05 : 0.01) * (event.key === "ArrowLeft" ? -1 : 1);
      if (event.key !== "ArrowLeft" && event.key !== "ArrowRight") return;
      event.preventDefault();
      event.stopPropagation();
      this.options.moveTimingKey(index, clamp01(key.t + step), `speed-timing-nudge:${index}`);
      return;
    }
    if (event.key === "Delete" || event.key === "Backspace") {
      event.preventDefault();
      event.stopPropagation(); // not the path's "delete the selected control point"
      this.options.deleteKey(index);
      return;
    }
    if (event.key === "Escape") {
      event.stopPropagation();
      this.options.selectKey(null);
      return;
    }
    const step = event.shiftKey ? 0.05 : 0.01;
    const isEnd = index === 0 || index === keys.length - 1;
    const moves: Record<string, [number, number]> = {
      ArrowLeft: [isEnd ? 0 : -step, 0],
      ArrowRight: [isEnd ? 0 : step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const move = moves[event.key];
    if (!move) return;
    event.preventDefault();
    event.stopPropagation();
    const next = { t: round(clamp01(key.t + move[0]), 3), s: round(clamp01(key.s + move[1]), 3) };
    this.options.moveKey(index, next, `speed-nudge:${index}`);
  }
}
