import { SVG_NS } from "../ui/svg.js";

/** The dark colour scheme's query, where there is a window. */
const darkScheme =
  typeof window !== "undefined" && typeof window.matchMedia === "function"
    ? window.matchMedia("(prefers-color-scheme: dark)")
    : null;

/**
 * The colours an SVG element of core's drawing is shown in on screen, for the canvas that paints
 * a drawing's dense layers (DenseCanvasLayer). Core's drawing carries its light palette as
 * attributes (exports keep it); in the dark theme styles.css maps each of those colours to its
 * dark counterpart for SVG elements (`.studio svg [fill="#ffffff"] { fill: var(--canvas) }`, …).
 * The canvas takes the same mapping, not a copy of it: a probe element in the view's SVG gets
 * the attribute and the colour is read back from its computed style, once per colour and colour
 * scheme (a style read, so never in a paint loop: the answers are cached).
 */
export class ScreenColours {
  private readonly probe: SVGGElement;
  private readonly fills = new Map<string, string>();
  private readonly strokes = new Map<string, string>();
  /** Called when the colour scheme changes (the canvas repaints all). */
  onChange: () => void = () => {};

  /** `svg`: the view's SVG, inside the studio, where styles.css's mapping applies. */
  constructor(svg: SVGSVGElement) {
    this.probe = document.createElementNS(SVG_NS, "g");
    this.probe.setAttribute("class", "screen-colour-probe");
    this.probe.setAttribute("aria-hidden", "true");
    this.probe.style.display = "none";
    svg.prepend(this.probe);
    darkScheme?.addEventListener("change", () => {
      this.fills.clear();
      this.strokes.clear();
      this.onChange();
    });
  }

  /** The on-screen colour of an element with fill="`colour`" (e.g. core's white background → the dark canvas token). */
  fill(colour: string): string {
    return this.resolve(this.fills, "fill", colour);
  }

  /** The on-screen colour of an element with stroke="`colour`". */
  stroke(colour: string): string {
    return this.resolve(this.strokes, "stroke", colour);
  }

  private resolve(cache: Map<string, string>, property: "fill" | "stroke", colour: string): string {
    const known = cache.get(colour);
    if (known !== undefined) return known;
    // Out of the document no style applies yet: the attribute's own colour, not remembered.
    if (!this.probe.isConnected) return colour;
    this.probe.setAttribute(property, colour);
    const computed = getComputedStyle(this.probe)[property];
    this.probe.removeAttribute(property);
    // "none" (or a colour CSS cannot parse) is painted as the attribute says.
    const shown = computed && computed !== "none" ? computed : colour;
    cache.set(colour, shown);
    return shown;
  }
}
