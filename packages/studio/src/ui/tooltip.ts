import { el } from "./dom.js";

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

/** The part of `a` inside `b` (empty rects keep a's corner and zero size). */
function intersect(a: Rect, b: Rect): Rect {
  const x = Math.max(a.x, b.x);
  const y = Math.max(a.y, b.y);
  const right = Math.min(a.x + a.width, b.x + b.width);
  const bottom = Math.min(a.y + a.height, b.y + b.height);
  return { x, y, width: Math.max(0, right - x), height: Math.max(0, bottom - y) };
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

/** One line of a tooltip: a name ("u") and its value ("0.412"), with a test id. */
export interface TooltipRow {
  readonly name: string;
  readonly value: string;
  readonly testId: string;
  /** The unrounded value, as the row's data-value (for tests and copy-paste). */
  readonly exact?: string;
}

/** What a tooltip shows: a bold title, name/value rows, and a note below them (each optional). */
export interface TooltipContent {
  readonly title?: string;
  readonly rows?: readonly TooltipRow[];
  readonly note?: string;
}

/** Test ids of a tooltip and of its title and note lines. */
export interface TooltipIds {
  readonly root: string;
  readonly title?: string;
  readonly note?: string;
}

/**
 * The studio's one tooltip (the Path and Motion labs' curve hover, the FFD lab's vertex and
 * control-point hover): a small box beside the pointer that never takes pointer events (the
 * view keeps its gestures), placed by placeTooltip inside the view and the browser's
 * viewport, whichever is smaller. It lives in `host`, a positioned element (the view).
 */
export class Tooltip {
  readonly element: HTMLElement;
  private readonly titleLine: HTMLElement;
  private readonly list: HTMLElement;
  private readonly noteLine: HTMLElement;

  constructor(ids: TooltipIds) {
    this.titleLine = el("span", { className: "tooltip-title", ...(ids.title ? { testId: ids.title } : {}) });
    this.list = el("dl", { className: "tooltip-rows" });
    this.noteLine = el("span", { className: "tooltip-note", ...(ids.note ? { testId: ids.note } : {}) });
    this.element = el("div", { className: "tooltip", testId: ids.root, attrs: { role: "tooltip" } }, [
      this.titleLine,
      this.list,
      this.noteLine,
    ]);
    this.element.hidden = true;
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  /**
   * Shows `content` beside `pointer`, away from `point` (both client CSS px), inside `view`
   * (the view's client rect) and the window, in `host`.
   */
  show(
    content: TooltipContent,
    pointer: { x: number; y: number },
    point: { x: number; y: number },
    view: Rect,
    host: HTMLElement,
  ): void {
    if (this.element.parentElement !== host) host.append(this.element);
    this.titleLine.textContent = content.title ?? "";
    this.titleLine.hidden = content.title === undefined;
    const rows = content.rows ?? [];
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
    this.list.hidden = rows.length === 0;
    this.noteLine.textContent = content.note ?? "";
    this.noteLine.hidden = content.note === undefined;
    this.element.hidden = false;
    const hostBox = host.getBoundingClientRect();
    const size = { width: this.element.offsetWidth, height: this.element.offsetHeight };
    const screen = { x: 0, y: 0, width: window.innerWidth, height: window.innerHeight };
    const bounds = intersect(view, screen);
    const box = placeTooltip(size, pointer, point, bounds.width > 0 && bounds.height > 0 ? bounds : view);
    this.element.style.left = `${box.x - hostBox.left}px`;
    this.element.style.top = `${box.y - hostBox.top}px`;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
