import { type Rect, Tooltip, type TooltipRow } from "../ui/tooltip.js";

export { placeTooltip, type Rect, type TooltipRow } from "../ui/tooltip.js";

/**
 * The 2D path view's hover explanation (Path and Motion labs): segment i, u, P(u), |P′(u)| (and
 * s) of the curve point under the pointer, in the studio's one tooltip (ui/tooltip.ts).
 */
export class HoverTooltip {
  private readonly tooltip: Tooltip;

  constructor(testId: string) {
    this.tooltip = new Tooltip({ root: testId });
  }

  get element(): HTMLElement {
    return this.tooltip.element;
  }

  /**
   * Shows `rows` beside `pointer`, away from `point` (both client CSS px), inside `view` (the
   * view's client rect) and the window, in `host`, the positioned element it is placed in.
   */
  show(
    rows: TooltipRow[],
    pointer: { x: number; y: number },
    point: { x: number; y: number },
    view: Rect,
    host: HTMLElement,
  ): void {
    this.tooltip.show({ rows }, pointer, point, view, host);
  }

  hide(): void {
    this.tooltip.hide();
  }
}
