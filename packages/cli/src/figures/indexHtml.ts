import { escapeXml } from "@animlab/core";
import { type Figure, type FigureSection, type FigureTable, figureFiles } from "./figureSet.js";
import type { FiguresMessages } from "./locales/index.js";

/** Numbers every figure and table once, in order, for the index and the report. */
export function numbering(sections: FigureSection[]): {
  figure: Map<Figure, number>;
  table: Map<FigureTable, number>;
} {
  const figure = new Map<Figure, number>();
  const table = new Map<FigureTable, number>();
  for (const section of sections) {
    for (const f of section.figures) figure.set(f, figure.size + 1);
    for (const t of section.tables) table.set(t, table.size + 1);
  }
  return { figure, table };
}

const STYLE = `
body { font-family: "DejaVu Sans", Arial, Helvetica, sans-serif; color: #222; max-width: 1180px; margin: 2em auto; padding: 0 1em; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
nav ul { columns: 2; } figure { margin: 1.5em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: .92em; margin-top: .4em; } .links { white-space: nowrap; color: #555; }
table { border-collapse: collapse; margin: 1.5em 0; font-size: .85em; } caption { text-align: left; font-size: .95em; margin-bottom: .4em; }
th, td { border: 1px solid #bbb; padding: .25em .5em; text-align: left; vertical-align: top; } th { background: #f0f0f0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; } ul.discuss { font-size: .95em; } .files { columns: 3; font-size: .85em; }
@page { size: A4; margin: 14mm; }
@media print {
  body { max-width: none; margin: 0; font-size: 10pt; } nav { display: none; }
  h2 { break-before: page; } h2:first-of-type { break-before: auto; }
  figure, table { break-inside: avoid; } a { color: inherit; text-decoration: none; }
  .links { display: none; }
}`;

function figureHtml(figure: Figure, number: number, m: FiguresMessages): string {
  const files = figureFiles(figure);
  // Pictures are shown as SVG, so a PDF printed from the page keeps them as vectors.
  const shown = figure.kind === "picture" ? `${figure.name}.svg` : `${figure.name}.gif`;
  const links = files
    .map((file) => `<a href="${escapeXml(file)}">${file.slice(file.lastIndexOf(".") + 1).toUpperCase()}</a>`)
    .join(" · ");
  return [
    `<figure id="${escapeXml(figure.name)}">`,
    `<a href="${escapeXml(shown)}"><img src="${escapeXml(shown)}" alt="${escapeXml(figure.title)}"></a>`,
    `<figcaption><b>${escapeXml(m("index.figure", { n: String(number) }))}</b> ${escapeXml(figure.caption)} <span class="links">[${links}]</span></figcaption>`,
    "</figure>",
  ].join("\n");
}

function tableHtml(table: FigureTable, number: number, m: FiguresMessages): string {
  const numeric = (cell: string) => /^[−\d]/.test(cell);
  return [
    `<table id="${escapeXml(table.id)}">`,
    `<caption><b>${escapeXml(m("index.table", { n: String(number), title: table.title }))}</b> ${escapeXml(table.caption)}</caption>`,
    `<thead><tr>${table.header.map((h) => `<th>${escapeXml(h)}</th>`).join("")}</tr></thead>`,
    "<tbody>",
    ...table.rows.map(
      (row) =>
        `<tr>${row.map((cell) => `<td${numeric(cell) ? ' class="num"' : ""}>${escapeXml(cell)}</td>`).join("")}</tr>`,
    ),
    "</tbody>",
    "</table>",
  ].join("\n");
}

/**
 * index.html: every figure (the SVG or GIF shown, the SVG and PNG linked) with its caption, the
 * tables, and a list linking every file. Self-contained (no script, font or style from
 * elsewhere) and printable to PDF: A4 pages, one lab per page, figures not split.
 */
export function indexHtml(sections: FigureSection[], files: string[], m: FiguresMessages): string {
  const { figure, table } = numbering(sections);
  const parts = [
    "<!doctype html>",
    `<html lang="${m("htmlLang")}">`,
    "<head>",
    '<meta charset="utf-8">',
    '<meta name="viewport" content="width=device-width, initial-scale=1">',
    `<title>${escapeXml(m("index.title"))}</title>`,
    `<style>${STYLE}\n</style>`,
    "</head>",
    "<body>",
    `<h1>${escapeXml(m("index.title"))}</h1>`,
    `<p>${m("index.intro")}</p>`,
    "<nav><ul>",
    ...sections.map((s) => `<li><a href="#${s.id}">${escapeXml(s.title)}</a></li>`),
    `<li><a href="#files">${escapeXml(m("index.allFiles"))}</a></li>`,
    "</ul></nav>",
  ];
  for (const section of sections) {
    parts.push(`<section id="${section.id}">`, `<h2>${escapeXml(section.title)}</h2>`);
    parts.push(`<p>${escapeXml(m("index.discuss"))}</p><ul class="discuss">`);
    for (const point of section.discuss) parts.push(`<li>${escapeXml(point)}</li>`);
    parts.push("</ul>");
    for (const f of section.figures) parts.push(figureHtml(f, figure.get(f)!, m));
    for (const t of section.tables) parts.push(tableHtml(t, table.get(t)!, m));
    parts.push("</section>");
  }
  parts.push('<section id="files">', `<h2>${escapeXml(m("index.allFiles"))}</h2>`, '<ul class="files">');
  for (const file of files) parts.push(`<li><a href="${escapeXml(file)}">${escapeXml(file)}</a></li>`);
  parts.push("</ul>", "</section>", "</body>", "</html>");
  return `${parts.join("\n")}\n`;
}
