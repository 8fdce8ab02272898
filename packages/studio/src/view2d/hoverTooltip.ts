import { el } from "../ui/dom.js";

/** A rectangle in CSS pixels (x, y of its top-left corner). */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** Gap between the pointer and the tooltip's nearest corner (CSS px). */
const GAP = 14;
/** The explained point keeps at least this clearance from the tooltip (CSS px). */
const POINT_CLEARANCE = 6;

function inside(box: Rect, bounds: Rect): boolean {
  return (
    box.x >= bounds.x &&
    box.y >= bounds.y &&
    box.x + box.width <= bounds.x + bounds.width &&
    box.y + box.height <= bounds.y + bounds.height
  );
}

function covers(box: Rect, x: number, y: number, clearance: number): boolean {
  return (
    x > box.x - clearance &&
    x < box.x + box.width + clearance &&
    y > box.y - clearance &&
    y < box.y + box.height + clearance
  );
}

/**
 * Where a tooltip of `size` goes beside the pointer: the first of below-right, above-right,
 * below-left, above-left of the pointer (GAP px off it diagonally) that lies inside `bounds`
 * and keeps POINT_CLEARANCE px from the point it explains (`point`, within a few px of the
 * pointer). If none does (a view smaller than the tooltip), the first that avoids the point,
 * pushed inside the bounds as far as they allow.
 */
export function placeTooltip(
  size: { width: number; height: number },
  pointer: { x: number; y: number },
  point: { x: number; y: number },
  bounds: Rect,
): Rect {
  const { width, height } = size;
  const right = pointer.x + GAP;
  const left = pointer.x - GAP - width;
  const below = pointer.y + GAP;
  const above = pointer.y - GAP - height;
  const candidates: Rect[] = [
    { x: right, y: below, width, height },
    { x: right, y: above, width, height },
    { x: left, y: below, width, height },
    { x: left, y: above, width, height },
  ];
  const free = candidates.filter((box) => !covers(box, point.x, point.y, POINT_CLEARANCE));
  const fitting = free.find((box) => inside(box, bounds));
  if (fitting) return fitting;
  const fallback = free[0] ?? candidates[0]!;
  return {
    ...fallback,
    x: Math.max(bounds.x, Math.min(fallback.x, bounds.x + bounds.width - width)),
    y: Math.max(bounds.y, Math.min(fallback.y, bounds.y + bounds.height - height)),
  };
}

/** One line of the tooltip: a name ("u") and its value ("0.412"), with a test id. */
export interface TooltipRow {
  readonly name: string;
  readonly value: string;
  readonly testId: string;
  /** The unrounded value, as the row's data-value (for tests and copy-paste). */
  readonly exact?: string;
}

/**
 * The small box beside the pointer that explains the curve point under it (the 2D path view's
 * hover). It lives in the view's container (positioned), never takes the pointer, and is
 * placed by placeTooltip.
 */
export class HoverTooltip {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;

  constructor(testId: string) {
    this.list = el("dl", { className: "hover-tooltip-rows" });
    this.element = el("div", { className: "hover-tooltip", testId, attrs: { role: "status" } }, [this.list]);
    this.element.hidden = true;
  }

  /**
   * Shows `rows` beside `pointer`, away from `point` (both client CSS px), inside `view` (the
   * view's client rect), in `host`, the positioned element the tooltip is placed in.
   */
  show(
    rows: TooltipRow[],
    pointer: { x: number; y: number },
    point: { x: number; y: number },
    view: DOMRect,
    host: HTMLElement,
  ): void {
    if (this.element.parentElement !== host) host.append(this.element);
    this.list.replaceChildren(
      ...rows.flatMap((row) => [
        el("dt", { text: row.name }),
        el("dd", {
          text: row.value,
          testId: row.testId,
          ...(row.exact === undefined ? {} : { attrs: { "data-value": row.exact } }),
        }),
      ]),
    );
    this.element.hidden = false;
    const hostBox = host.getBoundingClientRect();
    const size = { width: this.element.offsetWidth, height: this.element.offsetHeight };
    const box = placeTooltip(size, pointer, point, view);
    this.element.style.left = `${box.x - hostBox.left}px`;
    this.element.style.top = `${box.y - hostBox.top}px`;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
