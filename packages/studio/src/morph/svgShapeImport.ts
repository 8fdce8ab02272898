import { t } from "../i18n/index.js";
import {
  type ChosenShape,
  checkSvgText,
  chooseShape,
  SHAPE_TAGS,
  SVG_IMPORT_LIMITS,
  SvgImportError,
  type SvgImportLimits,
  type SvgShapeElement,
} from "./svgShape.js";

/** Subtrees that are not drawn as they stand (definitions, clipping, text, scripts...). */
const SKIPPED = new Set([
  "defs",
  "clipPath",
  "mask",
  "symbol",
  "pattern",
  "marker",
  "metadata",
  "script",
  "style",
  "foreignObject",
  "title",
  "desc",
  "text",
]);

const ATTRIBUTES = [
  "d",
  "points",
  "x",
  "y",
  "width",
  "height",
  "rx",
  "ry",
  "cx",
  "cy",
  "r",
  "x1",
  "y1",
  "x2",
  "y2",
];

/**
 * The shape to import from an SVG file's text: caps checked on the text (size, element count,
 * nesting), then parsed by DOMParser as "image/svg+xml" into a document that is never inserted
 * into the page (so no script in it runs, no handler fires, nothing is fetched), walked without
 * recursion, its shape elements collected with their ancestors' transforms, and the one with
 * the largest extent chosen (svgShape.ts). Throws SvgImportError with a one-line reason.
 */
export function svgShapeFromText(
  text: string,
  bytes: number,
  limits: SvgImportLimits = SVG_IMPORT_LIMITS,
): ChosenShape {
  checkSvgText(text, bytes, limits);
  const document = new DOMParser().parseFromString(text, "image/svg+xml");
  const error = document.getElementsByTagName("parsererror")[0];
  if (error) {
    const line = (error.textContent ?? "").trim().split("\n")[0] ?? "";
    throw new SvgImportError(t("studio:svgImport.notXml", { line: line.slice(0, 120) }));
  }
  const root = document.documentElement;
  if (root.localName !== "svg")
    throw new SvgImportError(t("studio:svgImport.notSvg", { tag: root.localName }));
  const shapes: SvgShapeElement[] = [];
  const tags = new Set<string>(SHAPE_TAGS);
  let elements = 0;
  const stack: { element: Element; depth: number; transforms: string[] }[] = [
    { element: root, depth: 1, transforms: [] },
  ];
  while (stack.length > 0) {
    const { element, depth, transforms } = stack.pop()!;
    elements++;
    if (elements > limits.maxElements)
      throw new SvgImportError(t("studio:svgImport.tooManyElements", { limit: limits.maxElements }));
    if (depth > limits.maxDepth)
      throw new SvgImportError(t("studio:svgImport.tooDeep", { limit: limits.maxDepth }));
    const own = element.getAttribute("transform");
    const chain = own ? [...transforms, own] : transforms;
    if (tags.has(element.localName)) {
      const attributes: Record<string, string | null> = {};
      for (const name of ATTRIBUTES) attributes[name] = element.getAttribute(name);
      const id = element.getAttribute("id");
      shapes.push({
        tag: element.localName,
        attributes,
        transforms: chain,
        label: id
          ? t("studio:svgImport.labelWithId", { tag: element.localName, id: id.slice(0, 40) })
          : t("studio:svgImport.labelNumbered", { tag: element.localName, number: shapes.length + 1 }),
      });
      continue;
    }
    if (SKIPPED.has(element.localName)) continue;
    // Children in reverse so that they come off the stack in document order.
    const children = element.children;
    for (let i = children.length - 1; i >= 0; i--)
      stack.push({ element: children[i]!, depth: depth + 1, transforms: chain });
  }
  return chooseShape(shapes, limits);
}

/** Reads a File (size checked before reading) and picks its shape. */
export async function svgShapeFromFile(
  file: File,
  limits: SvgImportLimits = SVG_IMPORT_LIMITS,
): Promise<ChosenShape> {
  if (file.size > limits.maxBytes)
    throw new SvgImportError(t("studio:svgImport.tooLarge", { bytes: file.size, limit: limits.maxBytes }));
  return svgShapeFromText(await file.text(), file.size, limits);
}

/** Whether a dropped or chosen file looks like SVG. */
export function isSvgFile(file: File): boolean {
  return file.type === "image/svg+xml" || /\.svg$/i.test(file.name);
}
