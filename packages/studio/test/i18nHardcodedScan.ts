/**
 * Finds user-visible string literals in the studio's TypeScript sources that do not go through
 * the catalogs (issue 13 §1: "a check fails on any user-visible string in the studio … that is
 * not in the catalogs"). The sources are parsed with the TypeScript compiler (ts.createSourceFile),
 * so comments, import paths, type literals and keys are told apart from text by the syntax tree,
 * not by patterns over lines.
 *
 * A literal is reported when it is text (a Latin word of two or more letters, or any Chinese) and
 * it reaches the page:
 * - as the value of a property that holds text: `text`, `title`, `label`, `hint`, `ariaLabel`,
 *   `"aria-label"`, `placeholder`, … (PROPERTY_SINKS), in an object literal;
 * - assigned to a DOM text property: `.textContent`, `.title`, `.placeholder`, … (ASSIGN_SINKS);
 * - as an attribute value: `setAttribute("aria-label" | "title" | …, text)`;
 * - as an argument of a call that shows it: the status bar and toast (`info`, `warning`, `error`,
 *   `setHint`, `show`), `confirm`/`alert`/`prompt`, `createTextNode`, `append`/`prepend`/
 *   `replaceChildren`, `svgText` (CALL_SINKS), a thrown `new Error(…)` (the studio shows errors
 *   in its status line: ui/statusBar.ts `errorMessage`);
 * - as a child of `el(tag, props, [children])` (ui/dom.ts);
 * - anywhere else when it reads as a sentence (two words with a space: "Drag to orbit"), which
 *   catches texts handed to a helper first (a local `button("Save", …)`).
 * Inside any of these, every literal of the expression counts (conditionals, `??`, `+`, template
 * parts, helper arguments), except the arguments of `t(…)`, which are catalog keys and options.
 * Literals that are not text stay out: class lists, test ids, selectors, event and key names,
 * comparisons (`kind === "info"`), `case` labels, literal types, import paths, console output.
 */
import ts from "typescript";

/** Object-literal properties whose value is shown (as text, a tooltip or an accessible name). */
export const PROPERTY_SINKS = new Set([
  "text",
  "title",
  "label",
  "hint",
  "ariaLabel",
  "aria-label",
  "aria-valuetext",
  "aria-description",
  "aria-roledescription",
  "alt",
  "placeholder",
  "summary",
  "problem",
  "reason",
  "note",
  "what",
  "description",
  "message",
  "caption",
  "heading",
  "tooltip",
  "fix",
  "detail",
  "question",
  "legend",
  "unit",
  "formula",
  "name",
]);

/** DOM properties whose assigned value is shown. */
export const ASSIGN_SINKS = new Set([
  "textContent",
  "innerText",
  "title",
  "placeholder",
  "alt",
  "ariaLabel",
  "ariaValueText",
  "ariaDescription",
  "ariaRoleDescription",
  "label",
]);

/** Attributes whose value is shown or read out. */
export const ATTRIBUTE_SINKS = new Set([
  "aria-label",
  "aria-valuetext",
  "aria-description",
  "aria-roledescription",
  "title",
  "alt",
  "placeholder",
]);

/**
 * Calls whose arguments are shown (by callee name: a method or a function), with the index of the
 * first argument that is text (`show(kind, text, fix)`: the kind is not).
 */
export const CALL_SINKS = new Map<string, number>([
  ["info", 0],
  ["warning", 0],
  ["error", 0],
  ["setHint", 0],
  ["show", 1],
  ["confirm", 0],
  ["alert", 0],
  ["prompt", 0],
  ["createTextNode", 0],
  ["append", 0],
  ["prepend", 0],
  ["replaceChildren", 0],
  ["svgText", 0],
  ["fillText", 0],
  ["strokeText", 0],
]);

/** Constructors whose first argument is shown (the studio's status line shows errors). */
export const ERROR_CONSTRUCTORS = new Set(["Error", "RangeError", "TypeError", "SyntaxError"]);

/** Property names whose value is never text (classes, ids, selectors, keys). */
const NOT_TEXT_PROPERTIES = new Set(["className", "class", "testId", "id", "key", "kind", "type", "role"]);

/** Calls whose arguments are never text for the page. */
const NOT_TEXT_CALLS = new Set([
  "querySelector",
  "querySelectorAll",
  "closest",
  "matchMedia",
  "getElementById",
  "addEventListener",
  "removeEventListener",
  "dispatchEvent",
  "createElement",
  "createElementNS",
  "getAttribute",
  "hasAttribute",
  "removeAttribute",
  "toggleAttribute",
  "uniqueId",
  "getItem",
  "setItem",
  "removeItem",
  "add",
  "remove",
  "toggle",
  "contains",
  "startsWith",
  "endsWith",
  "includes",
  "split",
  "replace",
  "replaceAll",
  "padStart",
  "padEnd",
  "indexOf",
  "getContext",
  "setProperty",
  "getPropertyValue",
  "open",
  "deleteDatabase",
  "transaction",
  "objectStore",
  "createObjectStore",
  "postMessage",
  "BroadcastChannel",
  "Blob",
  "File",
  "Intl",
  "NumberFormat",
  "toLocaleString",
]);

/**
 * Text for a person: a Latin word of two or more letters, or Chinese; not a formula (an "=" with
 * no word of three letters: "u = A⁻¹(s), A(u) = ∫ |Q′(v)| dv") and not a class list.
 */
export function isText(text: string): boolean {
  if (/[\u3400-\u9fff]/.test(text)) return true;
  if (!/[A-Za-z]{2,}/.test(text)) return false;
  if (text.includes("=") && !/[A-Za-z]{3,}/.test(text)) return false;
  return !isMarkup(text);
}

/**
 * Properties whose name is also used for identifiers (`name: "teapot"`, a built-in mesh): their
 * value is text only when it reads as words (a space, a capital first, or Chinese).
 */
const WEAK_PROPERTY_SINKS = new Set(["name"]);

/**
 * A sentence or a label: two words with a space between them ("Drag to orbit"), a capitalized
 * word first ("Legend", "Save…", "Delete P"), or Chinese.
 */
export function isSentence(text: string): boolean {
  return (
    /[A-Za-z]{2,}[,.:;!?)’'"…]?[^\S\n]+\(?[A-Za-z]{2,}/.test(text) ||
    /^[A-Z][a-z]{2,}\b/.test(text.trim()) ||
    /[\u3400-\u9fff]/.test(text)
  );
}

/** One literal text found where the user would see it. */
export interface Finding {
  readonly file: string;
  readonly line: number;
  readonly text: string;
}

function calleeName(expression: ts.LeftHandSideExpression): string {
  if (ts.isIdentifier(expression)) return expression.text;
  if (ts.isPropertyAccessExpression(expression)) return expression.name.text;
  return "";
}

function isTCall(node: ts.Node): boolean {
  return ts.isCallExpression(node) && calleeName(node.expression) === "t";
}

function isConsoleCall(node: ts.Node): boolean {
  return (
    ts.isCallExpression(node) &&
    ts.isPropertyAccessExpression(node.expression) &&
    ts.isIdentifier(node.expression.expression) &&
    node.expression.expression.text === "console"
  );
}

function propertyName(name: ts.PropertyName): string {
  if (ts.isIdentifier(name) || ts.isStringLiteral(name) || ts.isNoSubstitutionTemplateLiteral(name))
    return name.text;
  return "";
}

type Literal = ts.StringLiteral | ts.NoSubstitutionTemplateLiteral | ts.TemplateExpression;

function isLiteral(node: ts.Node): node is Literal {
  return (
    ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node) || ts.isTemplateExpression(node)
  );
}

/** The static text of a literal: a template's parts, each substitution written `${…}`. */
function literalText(node: Literal): string {
  if (!ts.isTemplateExpression(node)) return node.text;
  // biome-ignore lint/suspicious/noTemplateCurlyInString: the placeholder written for a substitution
  return [node.head.text, ...node.templateSpans.map((span) => span.literal.text)].join("${…}");
}

/** The literals in `node`, outside t() calls and console output (keys, options, logs). */
function literalsIn(node: ts.Node, found: Literal[]): void {
  // A call's arguments are its own business: t() takes keys, el() and the DOM setters inside
  // are sinks of their own, and a helper's text argument reads as a sentence or a word.
  if (ts.isCallExpression(node) || ts.isNewExpression(node)) return;
  // An object's properties and a function's body are sinks (or not) of their own.
  if (ts.isObjectLiteralExpression(node) || ts.isFunctionLike(node)) return;
  if (ts.isBinaryExpression(node) && isComparison(node.operatorToken.kind)) return;
  if (ts.isPropertyAssignment(node) && NOT_TEXT_PROPERTIES.has(propertyName(node.name))) return;
  if (ts.isElementAccessExpression(node)) {
    literalsIn(node.expression, found);
    return;
  }
  if (isLiteral(node)) {
    found.push(node);
    if (ts.isTemplateExpression(node))
      for (const span of node.templateSpans) literalsIn(span.expression, found);
    return;
  }
  ts.forEachChild(node, (child) => literalsIn(child, found));
}

function isComparison(kind: ts.SyntaxKind): boolean {
  return (
    kind === ts.SyntaxKind.EqualsEqualsEqualsToken ||
    kind === ts.SyntaxKind.ExclamationEqualsEqualsToken ||
    kind === ts.SyntaxKind.EqualsEqualsToken ||
    kind === ts.SyntaxKind.ExclamationEqualsToken ||
    kind === ts.SyntaxKind.InKeyword ||
    kind === ts.SyntaxKind.InstanceOfKeyword
  );
}

/** Whether a literal is not text by its place in the tree (a key, a type, an import path, …). */
function isStructural(node: Literal): boolean {
  const parent = node.parent;
  if (
    ts.isImportDeclaration(parent) ||
    ts.isExportDeclaration(parent) ||
    ts.isExternalModuleReference(parent)
  )
    return true;
  if (ts.isImportTypeNode(parent.parent ?? parent) || ts.isLiteralTypeNode(parent)) return true;
  if (ts.isPropertyAssignment(parent) && parent.name === node) return true;
  if (ts.isPropertySignature(parent) || ts.isPropertyDeclaration(parent) || ts.isMethodDeclaration(parent))
    return parent.name === node;
  if (ts.isElementAccessExpression(parent) && parent.argumentExpression === node) return true;
  if (ts.isCaseClause(parent)) return true;
  if (ts.isBinaryExpression(parent) && isComparison(parent.operatorToken.kind)) return true;
  return false;
}

/** Sink expressions in `node`'s subtree: the expressions whose literals reach the page. */
function sinkExpressions(node: ts.Node): ts.Node[] {
  if (ts.isPropertyAssignment(node) && PROPERTY_SINKS.has(propertyName(node.name))) {
    if (WEAK_PROPERTY_SINKS.has(propertyName(node.name))) {
      const value = node.initializer;
      if (isLiteral(value) && !/\s|^[A-Z]|[\u3400-\u9fff]/.test(literalText(value))) return [];
    }
    return [node.initializer];
  }
  if (
    ts.isBinaryExpression(node) &&
    (node.operatorToken.kind === ts.SyntaxKind.EqualsToken ||
      node.operatorToken.kind === ts.SyntaxKind.PlusEqualsToken) &&
    ts.isPropertyAccessExpression(node.left) &&
    (ASSIGN_SINKS.has(node.left.name.text) ||
      (node.left.name.text === "title" && node.left.expression.getText() === "document"))
  )
    return [node.right];
  if (ts.isCallExpression(node) && !isConsoleCall(node)) {
    const name = calleeName(node.expression);
    if (name === "setAttribute") {
      const [attribute, value] = node.arguments;
      if (attribute && value && isLiteral(attribute) && ATTRIBUTE_SINKS.has(literalText(attribute)))
        return [value];
      return [];
    }
    if (name === "el") return node.arguments.slice(2);
    const first = CALL_SINKS.get(name);
    if (first !== undefined) return node.arguments.slice(first);
  }
  if (
    ts.isNewExpression(node) &&
    ts.isIdentifier(node.expression) &&
    ERROR_CONSTRUCTORS.has(node.expression.text)
  )
    return node.arguments?.slice(0, 1) ?? [];
  return [];
}

/**
 * The user-visible literal texts of one source file that do not go through `t(…)`.
 * `allowed(text)`: texts that are not language (or not for the user), kept out of the findings.
 */
export function hardcodedTexts(
  file: string,
  code: string,
  allowed: (text: string) => boolean = () => false,
): Finding[] {
  const source = ts.createSourceFile(file, code, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const inSink = new Set<Literal>();
  const everyLiteral: Literal[] = [];
  const visit = (node: ts.Node): void => {
    for (const expression of sinkExpressions(node)) {
      const found: Literal[] = [];
      literalsIn(expression, found);
      for (const literal of found) inSink.add(literal);
    }
    if (isLiteral(node)) everyLiteral.push(node);
    if (isTCall(node) || isConsoleCall(node)) return;
    ts.forEachChild(node, visit);
  };
  visit(source);
  const findings: Finding[] = [];
  for (const literal of everyLiteral) {
    const text = literalText(literal);
    if (allowed(text) || isStructural(literal)) continue;
    const shown = inSink.has(literal)
      ? isText(text)
      : isSentence(text) && !isNotTextContext(literal) && !isMarkup(text);
    if (!shown) continue;
    const { line } = source.getLineAndCharacterOfPosition(literal.getStart(source));
    findings.push({ file, line: line + 1, text });
  }
  return findings;
}

/** A sentence-looking literal in a place that is never text (a class list, a selector, a key). */
function isNotTextContext(node: Literal): boolean {
  for (let at: ts.Node = node; at.parent; at = at.parent) {
    const parent = at.parent;
    if (ts.isPropertyAssignment(parent) && NOT_TEXT_PROPERTIES.has(propertyName(parent.name))) return true;
    if (
      ts.isCallExpression(parent) &&
      (NOT_TEXT_CALLS.has(calleeName(parent.expression)) || isConsoleCall(parent))
    )
      return true;
    if (ts.isCallExpression(parent) && calleeName(parent.expression) === "el" && parent.arguments[0] === at)
      return true;
    if (ts.isStatement(parent) || ts.isFunctionLike(parent)) return false;
  }
  return false;
}

/** Not language: a class list ("path-view morph-view") or an SVG transform ("rotate(-90)"). */
function isMarkup(text: string): boolean {
  const trimmed = text.trim();
  if (/^[a-z0-9]+(-[a-z0-9]+)*( [a-z0-9]+(-[a-z0-9]+)*)*$/.test(trimmed) && trimmed.includes("-"))
    return true;
  return /^([a-z]+\([^()]*\)\s*)+$/i.test(trimmed.replace(/\s+/g, " "));
}
