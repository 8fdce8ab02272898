import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";

/** One mark on the FFD timeline: a lattice key, or a key of a deformer's amount. */
export interface KeyMark {
  /** Lattice key `key`, or key `key` of deformer `deformer`. */
  readonly deformer: number | null;
  readonly key: number;
  readonly time: number;
}

/** What dragging or clicking a mark asks of the lab. */
export interface KeyMarkActions {
  /** Live while a mark is dragged (one undo step per drag: `endRetime` closes it). */
  retimeMark(mark: KeyMark, time: number): void;
  endRetime(): void;
  /** A click on a mark (no drag): the playhead goes to its time. */
  seek(time: number): void;
}

/** A mark's tooltip: which key it is, its time, and that a drag retimes it. */
function markTitle(mark: KeyMark): string {
  const key = mark.key + 1;
  const time = formatFixed(mark.time, 2);
  return mark.deformer === null
    ? t("ffd:timeline.latticeKey", { key, time })
    : t("ffd:timeline.deformerKey", { deformer: mark.deformer + 1, key, time });
}

/** Pixels the pointer must travel before a press on a mark is a drag, not a click. */
const DRAG_THRESHOLD = 3;
/**
 * Half the width of the range input's thumb in Chromium and Firefox (16 px thumb): the track's
 * time 0 and the duration sit this far inside the input's box, and so do the marks.
 */
export const THUMB_HALF = 8;

/**
 * Key marks over the FFD timeline's scrubber: a diamond per lattice key (above the track) and
 * a smaller one per deformer key (below it), at time / duration of the track. Dragging a mark
 * retimes its key live (the lab clamps it between its neighbours); a click seeks to it.
 */
export class KeyMarks {
  readonly element = el("div", { className: "ffd-key-marks", testId: "ffd-key-marks" });
  private marks: KeyMark[] = [];
  private duration = 1;
  private signature = "";

  constructor(private readonly actions: KeyMarkActions) {}

  /**
   * Shows `marks`. The same keys as before (a retime) move their buttons in place, so a mark
   * being dragged keeps its pointer capture; other changes rebuild the marks.
   */
  update(marks: readonly KeyMark[], duration: number): void {
    this.duration = duration;
    const signature = marks.map((m) => `${m.deformer}:${m.key}`).join(",");
    if (signature !== this.signature) {
      this.signature = signature;
      this.marks = [...marks];
      this.element.replaceChildren(...this.marks.map((_, i) => this.button(i)));
    }
    this.marks = [...marks];
    for (const [i, node] of [...this.element.children].entries())
      this.place(node as HTMLElement, this.marks[i]!);
  }

  private button(index: number): HTMLButtonElement {
    const mark = this.marks[index]!;
    const lattice = mark.deformer === null;
    const node = el("button", {
      className: lattice ? "ffd-key-mark" : "ffd-key-mark ffd-deformer-mark",
      testId: lattice ? `ffd-key-mark-${mark.key}` : `ffd-deformer-key-mark-${mark.deformer}-${mark.key}`,
      attrs: { type: "button" },
    });
    node.addEventListener("pointerdown", (event) => this.press(event, node, index));
    return node;
  }

  private place(node: HTMLElement, mark: KeyMark): void {
    const fraction = this.duration > 0 ? mark.time / this.duration : 0;
    node.style.left = `calc(${THUMB_HALF}px + (100% - ${2 * THUMB_HALF}px) * ${fraction})`;
    node.dataset.time = String(mark.time);
    node.title = markTitle(mark);
    node.setAttribute("aria-label", node.title);
  }

  private press(event: PointerEvent, node: HTMLButtonElement, index: number): void {
    const mark = this.marks[index]!;
    if (event.button !== 0) return;
    event.preventDefault();
    node.setPointerCapture(event.pointerId);
    const startX = event.clientX;
    let dragging = false;
    const move = (e: PointerEvent) => {
      if (!dragging && Math.abs(e.clientX - startX) < DRAG_THRESHOLD) return;
      dragging = true;
      const box = this.element.getBoundingClientRect();
      const width = box.width - 2 * THUMB_HALF;
      const fraction = width > 0 ? (e.clientX - box.left - THUMB_HALF) / width : 0;
      this.actions.retimeMark(mark, Math.min(1, Math.max(0, fraction)) * this.duration);
    };
    const end = () => {
      node.removeEventListener("pointermove", move);
      node.removeEventListener("pointerup", end);
      node.removeEventListener("pointercancel", end);
      if (dragging) this.actions.endRetime();
      else this.actions.seek(this.marks[index]?.time ?? mark.time);
    };
    node.addEventListener("pointermove", move);
    node.addEventListener("pointerup", end);
    node.addEventListener("pointercancel", end);
  }
}
