import { t } from "../i18n/index.js";
import { formatFixed } from "../ui/format.js";
import { Tooltip } from "../ui/tooltip.js";

/**
 * The FFD view's hover explanation, in the studio's one tooltip (ui/tooltip.ts): for the vertex
 * of the mesh under the pointer its lattice coordinates (s, t, u) from core's binding, for a
 * control point its name and what a click does. It sits beside the pointer (within 40 px),
 * turned inward where the view's or the window's edge is near, and never takes pointer events.
 */
export class HoverTooltip {
  private readonly tooltip = new Tooltip({
    root: "ffd-tooltip",
    title: "ffd-tooltip-title",
    note: "ffd-tooltip-body",
  });

  /** `container` is the positioned element the tooltip is placed in (the view). */
  constructor(private readonly container: HTMLElement) {
    container.append(this.tooltip.element);
  }

  get element(): HTMLElement {
    return this.tooltip.element;
  }

  /** The vertex `vertex` with lattice coordinates `local` = (s, t, u), beside the pointer at (clientX, clientY). */
  showVertex(vertex: number, local: readonly number[], clientX: number, clientY: number): void {
    const stu = local.map((v) => formatFixed(v, 3)).join(", ");
    this.show(t("ffd:view.vertex", { vertex }), `(s, t, u) = (${stu})`, clientX, clientY);
  }

  /** Control point `name` ("P141"), and what a click on it does. */
  showControlPoint(name: string, selected: boolean, clientX: number, clientY: number): void {
    this.show(name, t(selected ? "ffd:view.pointSelected" : "ffd:view.pointClick"), clientX, clientY);
  }

  hide(): void {
    this.tooltip.hide();
  }

  private show(title: string, note: string, clientX: number, clientY: number): void {
    const pointer = { x: clientX, y: clientY };
    this.tooltip.show(
      { title, note },
      pointer,
      pointer,
      this.container.getBoundingClientRect(),
      this.container,
    );
  }
}
