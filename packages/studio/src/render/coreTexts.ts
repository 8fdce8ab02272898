/**
 * Core's drawings write a few texts in English (motionSceneDrawing's legend: core has no
 * language), and its drawing functions take no option for them. The studio shows them in its
 * language: each English text is looked up in the `studio:coreTexts` catalog (by its English
 * message) and replaced by the message in the language shown; any other text (point labels such
 * as "P3", numbers) is shown as it is.
 */
import type { Drawing } from "@animlab/core";
import { t } from "../i18n/index.js";
import { studioCoreTexts } from "../i18n/locales/en/studioCoreTexts.js";

type CoreTextKey = keyof typeof studioCoreTexts;

const KEY_OF_ENGLISH = new Map<string, CoreTextKey>(
  (Object.entries(studioCoreTexts) as [CoreTextKey, string][]).map(([key, text]) => [text, key]),
);

/** `text` in the studio's language when it is one of core's English drawing texts, else `text`. */
export function coreText(text: string): string {
  const key = KEY_OF_ENGLISH.get(text);
  return key === undefined ? text : t(`studio:coreTexts.${key}`);
}

/** `drawing` with core's English texts in the studio's language (for SVG/PNG export and thumbnails). */
export function translatedDrawing<D extends Drawing>(drawing: D): D {
  if (!drawing.shapes.some((shape) => shape.type === "text" && KEY_OF_ENGLISH.has(shape.text)))
    return drawing;
  return {
    ...drawing,
    shapes: drawing.shapes.map((shape) =>
      shape.type === "text" ? { ...shape, text: coreText(shape.text) } : shape,
    ),
  };
}

/** XML text content: the characters an SVG's text node escapes. */
function xmlText(text: string): string {
  return text.replaceAll("&", "&amp;").replaceAll("<", "&lt;").replaceAll(">", "&gt;");
}

/**
 * An SVG document core wrote (an animation frame, an animated SVG) with core's English texts in
 * the studio's language: each `<text>` whose content is one of them gets the translation.
 */
export function translatedSvg(svg: string): string {
  let out = svg;
  for (const english of KEY_OF_ENGLISH.keys())
    out = out.replaceAll(`>${xmlText(english)}</text>`, `>${xmlText(coreText(english))}</text>`);
  return out;
}
