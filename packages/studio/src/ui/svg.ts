/**
 * A tiny SVG element builder for the studio's own graphs (the Motion lab's speed graphs). Text
 * goes through `textContent` only.
 */
export const SVG_NS = "http://www.w3.org/2000/svg";

export type SvgAttributes = Record<string, string | number>;

export function svgEl<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attributes: SvgAttributes = {},
  children: (SVGElement | null)[] = [],
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG_NS, tag);
  setSvgAttributes(node, attributes);
  for (const child of children) if (child) node.append(child);
  return node;
}

/** Sets attributes, touching only those whose value changed. */
export function setSvgAttributes(node: Element, attributes: SvgAttributes): void {
  for (const [name, value] of Object.entries(attributes)) {
    const text = String(value);
    if (node.getAttribute(name) !== text) node.setAttribute(name, text);
  }
}

export function svgText(text: string, attributes: SvgAttributes): SVGTextElement {
  const node = svgEl("text", attributes);
  node.textContent = text;
  return node;
}
