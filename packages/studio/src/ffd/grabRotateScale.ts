import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatNumber } from "../ui/format.js";
import {
  type GestureKind,
  type GestureState,
  gestureTransform,
  typedAfterKey,
  typedNumber,
} from "./grabRotateScaleMath.js";
import type { TransformSession } from "./selectionTransform.js";

/** What the keyboard transform asks of the FFD view. */
export interface GrabRotateScaleHost {
  /** A session on the current target (selection or box), or null (nothing selected, no mesh, a drag on). */
  startSession(kind: GestureKind): TransformSession | null;
  /** Shows the session's scene for a map (a preview); false when it cannot be shown. */
  preview(session: TransformSession, state: GestureState): void;
  /** Stores the session's map (one undo step) and ends the preview. */
  confirm(session: TransformSession, state: GestureState): void;
  /** Ends the preview: the scene as it was. */
  cancel(): void;
  /** A gesture started (true) or ended (false). */
  active(active: boolean): void;
  /** A world point's position on the canvas (CSS px from its top left). */
  toScreen(point: readonly [number, number, number]): [number, number];
  /** The motion in the plane through `centre` facing the camera between two canvas points (CSS px). */
  planeMotion(
    centre: readonly [number, number, number],
    from: readonly [number, number],
    to: readonly [number, number],
  ): [number, number, number];
  /** The camera's forward direction. */
  viewDirection(): [number, number, number];
}

/** Whether keys typed here belong to a text or number box. */
function isTextEntry(target: EventTarget | null): boolean {
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (!(target instanceof HTMLInputElement)) return false;
  return !["checkbox", "radio", "range", "button", "file", "color"].includes(target.type);
}

const KIND_OF_KEY: Record<string, GestureKind> = { g: "grab", r: "rotate", s: "scale" };
const AXIS_OF_KEY: Record<string, 0 | 1 | 2> = { x: 0, y: 1, z: 2 };
const AXIS_NAMES = ["X", "Y", "Z"] as const;

interface Gesture {
  session: TransformSession;
  state: GestureState;
  /** Canvas px: the centre on the screen, the mouse at the start and now, the last angle (rotate). */
  centre: [number, number];
  from: [number, number];
  mouse: [number, number];
  angle: number;
}

/**
 * G, R, S in the FFD view, in the manner of Blender: with the view shown and the pointer
 * anywhere, G grabs, R rotates and S scales the selected control points (or the lattice box,
 * when the tools' target is the frame) about their centre; X, Y, Z constrain to that world axis
 * (again: free); the mouse drives the amount (grab: in the plane facing the camera; rotate: its
 * turn about the centre on the screen; scale: its distance to the centre), a typed number gives
 * it exactly (scene units, degrees, factor; "-" flips the sign, Backspace takes a digit back).
 * A left click or Enter confirms (one undo step), Escape or a right click cancels and restores
 * the scene exactly. The keys are listened to on the window in the capture phase, so the
 * studio's own shortcuts (Escape clears the selection, Space plays) do not act during a gesture.
 * The canvas's data-gesture says what is going on (for tests and tools).
 */
export class GrabRotateScale {
  private gesture: Gesture | null = null;
  /** The pointer's last position over the canvas (CSS px), where a gesture starts. */
  private pointer: [number, number] | null = null;
  private readonly overlay = el("div", {
    className: "ffd-gesture",
    testId: "ffd-gesture",
    attrs: { hidden: "" },
  });

  constructor(
    private readonly host: GrabRotateScaleHost,
    private readonly canvas: HTMLCanvasElement,
    private readonly element: HTMLElement,
  ) {
    element.append(this.overlay);
    window.addEventListener("keydown", (event) => this.key(event), { capture: true });
    canvas.addEventListener("pointermove", (event) => {
      this.pointer = this.local(event);
    });
    window.addEventListener("pointermove", (event) => this.move(event), { capture: true });
    canvas.addEventListener("pointerdown", (event) => this.press(event), { capture: true });
    canvas.addEventListener("contextmenu", (event) => {
      if (this.gesture || event.button === 2) event.preventDefault();
    });
  }

  get active(): boolean {
    return this.gesture !== null;
  }

  private local(event: { clientX: number; clientY: number }): [number, number] {
    const rect = this.canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  }

  private visible(): boolean {
    return this.element.isConnected && this.element.getClientRects().length > 0;
  }

  private key(event: KeyboardEvent): void {
    const gesture = this.gesture;
    if (!gesture) {
      const kind = KIND_OF_KEY[event.key.toLowerCase()];
      if (!kind || event.ctrlKey || event.metaKey || event.altKey || event.repeat) return;
      if (event.defaultPrevented || isTextEntry(event.target) || !this.visible()) return;
      if (document.querySelector("dialog[open]")) return;
      if (this.begin(kind)) {
        event.preventDefault();
        event.stopImmediatePropagation();
      }
      return;
    }
    // During a gesture every key is the gesture's.
    event.preventDefault();
    event.stopImmediatePropagation();
    const key = event.key;
    const lower = key.toLowerCase();
    if (key === "Escape") this.cancel();
    else if (key === "Enter") this.confirm();
    else if (lower in AXIS_OF_KEY) {
      const axis = AXIS_OF_KEY[lower]!;
      gesture.state.axis = gesture.state.axis === axis ? null : axis;
      this.update();
    } else if (lower in KIND_OF_KEY && !event.ctrlKey && !event.metaKey) {
      gesture.state.kind = KIND_OF_KEY[lower]!;
      gesture.state.typed = "";
      this.update();
    } else {
      const typed = typedAfterKey(gesture.state.typed, key);
      if (typed === null) return;
      gesture.state.typed = typed;
      this.update();
    }
  }

  private begin(kind: GestureKind): boolean {
    const session = this.host.startSession(kind);
    if (!session) return false;
    const centre = this.host.toScreen(session.centre);
    let from = this.pointer ?? [centre[0] + 80, centre[1]];
    // Rotate and scale measure from the centre: a start on it would divide by nothing.
    if (Math.hypot(from[0] - centre[0], from[1] - centre[1]) < 8) from = [centre[0] + 80, centre[1]];
    this.gesture = {
      session,
      state: {
        kind,
        axis: null,
        typed: "",
        motion: [0, 0, 0],
        turn: 0,
        factor: 1,
        view: this.host.viewDirection(),
      },
      centre,
      from,
      mouse: [...from],
      angle: Math.atan2(from[1] - centre[1], from[0] - centre[0]),
    };
    this.canvas.classList.add("ffd-gesturing");
    this.host.active(true);
    this.update();
    return true;
  }

  private move(event: PointerEvent): void {
    const gesture = this.gesture;
    if (!gesture) return;
    const mouse = this.local(event);
    const { centre } = gesture;
    gesture.mouse = mouse;
    const angle = Math.atan2(mouse[1] - centre[1], mouse[0] - centre[0]);
    // The turn accumulates each step's change, so it may go past half a turn.
    let step = angle - gesture.angle;
    if (step > Math.PI) step -= 2 * Math.PI;
    if (step < -Math.PI) step += 2 * Math.PI;
    gesture.angle = angle;
    gesture.state.turn += step;
    const r0 = Math.hypot(gesture.from[0] - centre[0], gesture.from[1] - centre[1]);
    gesture.state.factor = Math.hypot(mouse[0] - centre[0], mouse[1] - centre[1]) / r0;
    gesture.state.motion = this.host.planeMotion(gesture.session.centre, gesture.from, mouse);
    this.update();
  }

  private press(event: PointerEvent): void {
    if (!this.gesture) return;
    event.preventDefault();
    event.stopImmediatePropagation();
    if (event.button === 0) this.confirm();
    else this.cancel();
  }

  private update(): void {
    const gesture = this.gesture;
    if (!gesture) return;
    this.host.preview(gesture.session, gesture.state);
    this.publish(gesture);
  }

  private confirm(): void {
    const gesture = this.gesture;
    if (!gesture) return;
    this.end();
    this.host.confirm(gesture.session, gesture.state);
  }

  private cancel(): void {
    if (!this.gesture) return;
    this.end();
    this.host.cancel();
  }

  private end(): void {
    this.gesture = null;
    this.host.active(false);
    this.canvas.classList.remove("ffd-gesturing");
    this.overlay.hidden = true;
    delete this.canvas.dataset.gesture;
  }

  /** The overlay line ("Rotate about Z: 90°") and data-gesture. */
  private publish({ session, state }: Gesture): void {
    const { linear, translation } = gestureTransform(state);
    const typed = typedNumber(state.typed);
    const axis = state.axis === null ? t("ffd:gesture.free") : AXIS_NAMES[state.axis];
    let amount: string;
    if (state.kind === "grab") amount = translation.map((v) => formatNumber(v, 4)).join(", ");
    else if (state.kind === "rotate")
      amount = `${formatNumber(typed ?? ((state.axis === null ? 1 : Math.sign(state.view[state.axis]!) || 1) * state.turn * 180) / Math.PI, 2)}°`;
    else amount = formatNumber(typed ?? state.factor, 4);
    const what = t(
      session.start.target === "frame" ? "ffd:gesture.targetFrame" : "ffd:gesture.targetPoints",
      {
        count: session.start.indices.length,
      },
    );
    this.overlay.hidden = false;
    this.overlay.textContent = `${t(`ffd:gesture.${state.kind}`, { what, axis, amount })}${
      state.typed ? ` · ${t("ffd:gesture.typed", { typed: state.typed })}` : ""
    } — ${t("ffd:gesture.finish")}`;
    this.canvas.dataset.gesture = JSON.stringify({
      kind: state.kind,
      axis: state.axis,
      typed: state.typed,
      target: session.start.target,
      linear,
      translation,
      centre: session.centre,
    });
  }
}
