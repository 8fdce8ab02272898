import { failMeshFile as fail } from "./meshFileError.js";
import { latin1Text, utf8Text } from "./textDecoding.js";

/**
 * Checks of OBJ, STL and PLY files made before three.js's loaders see them, so that a hostile
 * or broken file is one clear line (the line or byte count at fault) instead of a loader crash,
 * a huge allocation from a claimed size, or silently wrong geometry. The loaders still parse.
 * Every check throws a MeshFileError naming `file`.
 */

/**
 * OBJ: text only; every `v` has three finite coordinates; every face index (v, v/t, v/t/n,
 * negative = relative) names an existing vertex.
 */
export function checkObjText(text: string, file: string): void {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: binary data is what we look for
  const binary = /[\u0000-\u0008\u000e-\u001f]/.exec(text);
  if (binary) fail(file, `not a text OBJ file (binary data at character ${binary.index})`);
  const lines = text.split("\n");
  let vertices = 0;
  let largest = 0;
  let largestLine = 0;
  for (let n = 0; n < lines.length; n++) {
    const tokens = lines[n]!.trim().split(/\s+/);
    if (tokens[0] === "v") {
      if (tokens.length < 4)
        fail(file, `line ${n + 1}: a vertex needs 3 coordinates, got ${tokens.length - 1}`);
      for (let k = 1; k <= 3; k++) {
        if (!Number.isFinite(Number(tokens[k])))
          fail(file, `line ${n + 1}: vertex coordinate "${tokens[k]!.slice(0, 20)}" is not a finite number`);
      }
      vertices++;
    } else if (tokens[0] === "f") {
      if (tokens.length < 4)
        fail(file, `line ${n + 1}: a face needs at least 3 vertices, got ${tokens.length - 1}`);
      for (let k = 1; k < tokens.length; k++) {
        const index = Number(tokens[k]!.split("/")[0]);
        if (!Number.isInteger(index) || index === 0)
          fail(file, `line ${n + 1}: face index "${tokens[k]!.slice(0, 20)}" is not a vertex number`);
        if (index < 0 && vertices + index < 0)
          fail(file, `line ${n + 1}: relative face index ${index} is before the first vertex`);
        if (index > largest) {
          largest = index;
          largestLine = n + 1;
        }
      }
    }
  }
  if (largest > vertices)
    fail(file, `line ${largestLine}: face index ${largest} is out of range (${vertices} vertices)`);
}

/**
 * STL. ASCII: every `vertex` has three finite coordinates, whole triangles, an `endsolid`.
 * Binary: the triangle count in the header must match the file's size.
 */
export function checkStlBytes(bytes: Uint8Array, file: string): void {
  const head = utf8Text(bytes.subarray(0, Math.min(bytes.length, 512)));
  if (/^\s*solid[\s\S]*facet/.test(head) || /^\s*solid\s*$/.test(head)) {
    const lines = utf8Text(bytes).split("\n");
    let vertices = 0;
    for (let n = 0; n < lines.length; n++) {
      const tokens = lines[n]!.trim().split(/\s+/);
      if (tokens[0] !== "vertex") continue;
      for (let k = 1; k <= 3; k++) {
        if (!Number.isFinite(Number(tokens[k] ?? "")))
          fail(
            file,
            `line ${n + 1}: vertex coordinate "${(tokens[k] ?? "").slice(0, 20)}" is not a finite number`,
          );
      }
      vertices++;
    }
    if (vertices % 3 !== 0 || !/endsolid/.test(lines.slice(-3).join("\n")))
      fail(
        file,
        `truncated ASCII STL: ${vertices} vertices${vertices % 3 !== 0 ? " (not whole triangles)" : ""} and no endsolid at the end`,
      );
    return;
  }
  if (bytes.length < 84) fail(file, `not an STL file: ${bytes.length} bytes, a binary STL has at least 84`);
  const triangles = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
  const expected = 84 + 50 * triangles;
  if (expected !== bytes.length)
    fail(
      file,
      `binary STL header claims ${triangles} triangles (${expected} bytes) but the file has ${bytes.length} bytes`,
    );
}

const PLY_TYPE_BYTES: Record<string, number> = {
  char: 1,
  uchar: 1,
  int8: 1,
  uint8: 1,
  short: 2,
  ushort: 2,
  int16: 2,
  uint16: 2,
  int: 4,
  uint: 4,
  int32: 4,
  uint32: 4,
  float: 4,
  float32: 4,
  double: 8,
  float64: 8,
};

/**
 * PLY: a complete header, and element counts the data can hold (ASCII: one line per element;
 * binary: the fixed-size bytes of each element, a list counting at least its length field).
 */
export function checkPlyBytes(bytes: Uint8Array, file: string): void {
  const probe = latin1Text(bytes.subarray(0, Math.min(bytes.length, 64 * 1024)));
  const end = /end_header\r?\n/.exec(probe);
  if (!probe.startsWith("ply")) fail(file, 'not a PLY file (it does not start with "ply")');
  if (!end) fail(file, "truncated PLY header (no end_header line)");
  const header = probe.slice(0, end!.index).split(/\r?\n/);
  const format = header.find((line) => line.startsWith("format "))?.split(/\s+/)[1];
  if (format !== "ascii" && format !== "binary_little_endian" && format !== "binary_big_endian")
    fail(file, `unknown PLY format "${format ?? "(none)"}"`);
  const elements: { name: string; count: number; bytes: number }[] = [];
  for (const line of header) {
    const tokens = line.trim().split(/\s+/);
    if (tokens[0] === "element") {
      const count = Number(tokens[2]);
      if (!Number.isSafeInteger(count) || count < 0)
        fail(file, `PLY element "${tokens[1]}" has count "${tokens[2]}", not a whole number`);
      elements.push({ name: tokens[1] ?? "?", count, bytes: 0 });
    } else if (tokens[0] === "property" && elements.length > 0) {
      const element = elements[elements.length - 1]!;
      const type = tokens[1] === "list" ? tokens[2] : tokens[1];
      const size = PLY_TYPE_BYTES[type ?? ""];
      if (size === undefined)
        fail(file, `PLY property type "${type}" is not one of ${Object.keys(PLY_TYPE_BYTES).join(", ")}`);
      element.bytes += size!;
    }
  }
  const dataStart = end!.index + end![0].length;
  const available = bytes.length - dataStart;
  if (format === "ascii") {
    const claimed = elements.reduce((sum, e) => sum + e.count, 0);
    // Counting lines needs no more than a pass over the bytes (no allocation per line).
    let lines = 0;
    let inLine = false;
    for (let i = dataStart; i < bytes.length; i++) {
      const c = bytes[i]!;
      if (c === 10) inLine = false;
      else if (!inLine && c !== 13 && c !== 32 && c !== 9) {
        inLine = true;
        lines++;
      }
    }
    if (lines < claimed)
      fail(
        file,
        `PLY header claims ${elements.map((e) => `${e.count} ${e.name}`).join(" and ")} lines but ${lines} follow it (truncated?)`,
      );
  } else {
    const needed = elements.reduce((sum, e) => sum + e.count * e.bytes, 0);
    if (needed > available)
      fail(
        file,
        `PLY header claims ${elements.map((e) => `${e.count} ${e.name}`).join(" and ")} (at least ${needed} bytes) but ${available} bytes follow it`,
      );
  }
}

/** The host's console (browsers, Node, workers); declared because this package compiles against lib ES2022 only. */
declare const console: { warn: (...args: unknown[]) => void; error: (...args: unknown[]) => void };

/** Runs a three.js loader with its console warnings held back: a bad file is one line. */
export function quietly<T>(parse: () => T): { result: T; warnings: string[] } {
  const warnings: string[] = [];
  const { warn, error } = console;
  console.warn = (...args: unknown[]) => void warnings.push(args.map(String).join(" ").slice(0, 200));
  console.error = console.warn;
  try {
    return { result: parse(), warnings };
  } finally {
    console.warn = warn;
    console.error = error;
  }
}
