import { type Drawing, shapeSvgSpec } from "@animlab/core";

const SVG_NS = "http://www.w3.org/2000/svg";

/**
 * Renders core drawings into one live `<svg>` element, reusing elements between frames: each
 * shape is keyed by tag, role and its ordinal within that role, so a drag or a hover highlight
 * updates attributes instead of rebuilding the whole picture.
 */
export class SvgDrawingRenderer {
  private readonly background: SVGRectElement;
  private elements = new Map<string, SVGElement>();

  constructor(readonly svg: SVGSVGElement) {
    this.background = document.createElementNS(SVG_NS, "rect");
    this.background.setAttribute("class", "background");
    this.background.setAttribute("x", "0");
    this.background.setAttribute("y", "0");
    svg.append(this.background);
  }

  render(drawing: Drawing): void {
    const { svg } = this;
    const size = `0 0 ${drawing.width} ${drawing.height}`;
    if (svg.getAttribute("viewBox") !== size) {
      svg.setAttribute("viewBox", size);
      svg.setAttribute("width", String(drawing.width));
      svg.setAttribute("height", String(drawing.height));
      svg.style.setProperty("--aspect", String(drawing.width / drawing.height));
      this.background.setAttribute("width", String(drawing.width));
      this.background.setAttribute("height", String(drawing.height));
    }
    setAttribute(this.background, "fill", drawing.background);

    const next = new Map<string, SVGElement>();
    const ordinals = new Map<string, number>();
    let cursor: ChildNode | null = this.background.nextSibling;
    for (const shape of drawing.shapes) {
      const spec = shapeSvgSpec(shape);
      const family = `${spec.tag}.${shape.role}`;
      const ordinal = ordinals.get(family) ?? 0;
      ordinals.set(family, ordinal + 1);
      const key = `${family}#${ordinal}`;
      let element = this.elements.get(key);
      if (!element) element = document.createElementNS(SVG_NS, spec.tag);
      syncAttributes(element, spec.attributes);
      if (spec.text !== undefined && element.textContent !== spec.text) element.textContent = spec.text;
      if (element !== cursor) svg.insertBefore(element, cursor);
      cursor = element.nextSibling;
      next.set(key, element);
    }
    for (const [key, element] of this.elements) if (!next.has(key)) element.remove();
    this.elements = next;
  }
}

function setAttribute(element: Element, name: string, value: string): void {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
}

function syncAttributes(element: Element, attributes: [string, string][]): void {
  const wanted = new Set(attributes.map(([name]) => name));
  for (const name of element.getAttributeNames()) {
    if (!wanted.has(name)) element.removeAttribute(name);
  }
  for (const [name, value] of attributes) setAttribute(element, name, value);
}
