import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";

/** What the keyframe marks ask of the lab. */
export interface MorphMarkActions {
  /** Live while mark `key` is dragged to `time` (scene seconds); endRetime closes the undo step. */
  retimeKeyframe(key: number, time: number): void;
  endRetime(): void;
  /** A click on mark `key` (no drag): edit that keyframe, the playhead at its time. */
  pickKeyframe(key: number): void;
  /** ← / → on a focused mark: keyframe `key` one frame earlier (−1) or later (+1), one undo step. */
  nudgeKeyframe(key: number, by: -1 | 1): void;
}

/** Pixels the pointer must travel before a press on a mark is a drag, not a click. */
const DRAG_THRESHOLD = 3;
/**
 * Half the width of the range input's thumb in Chromium and Firefox (16 px): the track's ends
 * sit this far inside the input's box, and so do the marks at the first and last keyframe.
 */
const THUMB_HALF = 8;

/**
 * The Morph keyframes' marks over the timeline's scrubber: one diamond per keyframe at
 * (t_k − t_0) / (t_n − t_0) of the track, in the keyframe's colour role (start, middle, end),
 * the edited one ringed. Dragging a mark retimes its keyframe live on the scale the drag began
 * with (the lab clamps it between its neighbours); a click (or Enter) edits that keyframe and
 * seeks to it; ← / → on a focused mark move its keyframe by one frame.
 * `attach` puts the marks over a scrubber of another component's timeline.
 */
export class MorphTimelineMarks {
  readonly element = el("div", { className: "morph-key-marks", testId: "morph-key-marks" });
  private times: number[] = [];

  constructor(private readonly actions: MorphMarkActions) {}

  /**
   * Wraps `scrubber` (a range input, left where it is in its parent) in a positioned box that
   * also holds the marks, so that they share its width.
   */
  attach(scrubber: HTMLElement): HTMLElement {
    const box = el("div", { className: "morph-scrub" });
    scrubber.replaceWith(box);
    box.append(scrubber, this.element);
    return box;
  }

  /** Shows marks at `times` (scene seconds, increasing), keyframe `active` ringed. */
  update(times: readonly number[], active: number): void {
    if (times.length !== this.times.length) {
      this.element.replaceChildren(...times.map((_, k) => this.button(k)));
    }
    this.times = [...times];
    const t0 = times[0]!;
    const span = times[times.length - 1]! - t0;
    [...this.element.children].forEach((node, k) => {
      const mark = node as HTMLElement;
      const fraction = span > 0 ? (times[k]! - t0) / span : 0;
      mark.style.left = `calc(${THUMB_HALF}px + (100% - ${2 * THUMB_HALF}px) * ${fraction})`;
      mark.dataset.time = String(times[k]);
      mark.dataset.role = k === 0 ? "start" : k === times.length - 1 ? "end" : "middle";
      mark.setAttribute("aria-pressed", String(k === active));
      const label = t("morphDraw:marks.label", { key: k + 1, time: formatFixed(times[k]!, 3) });
      mark.title = label;
      mark.setAttribute("aria-label", label);
    });
  }

  private button(key: number): HTMLButtonElement {
    const node = el("button", {
      className: "morph-key-mark",
      testId: `morph-key-mark-${key}`,
      attrs: { type: "button" },
    });
    node.addEventListener("pointerdown", (event) => this.press(event, node, key));
    node.addEventListener("keydown", (event) => {
      const by = { ArrowLeft: -1, ArrowRight: 1 }[event.key] as -1 | 1 | undefined;
      if (event.key === "Enter" || event.key === " ") this.actions.pickKeyframe(key);
      else if (by !== undefined) this.actions.nudgeKeyframe(key, by);
      else return;
      event.preventDefault();
      event.stopPropagation();
    });
    return node;
  }

  private press(event: PointerEvent, node: HTMLButtonElement, key: number): void {
    if (event.button !== 0) return;
    event.preventDefault();
    node.setPointerCapture(event.pointerId);
    const startX = event.clientX;
    // The scale the drag began with: a retimed first or last keyframe changes the range.
    const t0 = this.times[0]!;
    const span = this.times[this.times.length - 1]! - t0;
    let dragging = false;
    const move = (e: PointerEvent) => {
      if (!dragging && Math.abs(e.clientX - startX) < DRAG_THRESHOLD) return;
      dragging = true;
      const box = this.element.getBoundingClientRect();
      const width = box.width - 2 * THUMB_HALF;
      const fraction = width > 0 ? (e.clientX - box.left - THUMB_HALF) / width : 0;
      this.actions.retimeKeyframe(key, t0 + Math.min(1, Math.max(0, fraction)) * span);
    };
    const end = () => {
      node.removeEventListener("pointermove", move);
      node.removeEventListener("pointerup", end);
      node.removeEventListener("pointercancel", end);
      if (dragging) this.actions.endRetime();
      else this.actions.pickKeyframe(key);
    };
    node.addEventListener("pointermove", move);
    node.addEventListener("pointerup", end);
    node.addEventListener("pointercancel", end);
  }
}
