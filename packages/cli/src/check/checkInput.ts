import { readFileSync, statSync } from "node:fs";
import {
  AnimlabInputError,
  type ArcLengthOutput,
  arcLengthOutputFromRows,
  type CheckKind,
  type CheckReport,
  checkArcLength,
  checkFfd,
  checkMorph,
  checkPath,
  flatten,
  looksLikeJson,
  morphFramesFromTable,
  type PathSpec,
  parseNumberTable,
  pointsFromRows,
  type Scene,
} from "@animlab/core";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { inputErrorText } from "../i18n/coreErrors.js";
import { t } from "../i18n/index.js";
import { loadFfdMesh } from "../meshes.js";
import { readSceneFile } from "../sceneFile.js";

/** Largest student output read (a class's outputs are small text files). */
export const MAX_OUTPUT_BYTES = 64 * 1024 * 1024;

/** What every check of a run shares: the kind, the scene and the flags. */
export interface CheckSettings {
  kind: CheckKind;
  sceneFile: string;
  tolerance?: number;
  /** Path and arc length: the Cardinal τ instead of the scene's. */
  tension?: number;
  /** Path: the grain instead of the scene's. */
  grain?: number;
  /** Path: the phantom-point rule instead of the scene's. */
  endpoints?: "duplicate" | "reflect";
  /** FFD: time of the compared frame in seconds. */
  time?: number;
}

/** A loaded scene ready to check many outputs against (the FFD mesh read once). */
export interface PreparedCheck {
  settings: CheckSettings;
  scene: Scene;
  rest?: Float64Array;
}

const SCENE_KINDS: Record<CheckKind, string[]> = {
  path: ["path"],
  morph: ["morph"],
  ffd: ["ffd"],
  arclength: ["path", "motion"],
};

/** Reads the scene, applies the flags and checks that its kind fits the check. */
export function prepareCheck(settings: CheckSettings): PreparedCheck {
  let scene = readSceneFile(settings.sceneFile);
  const allowed = SCENE_KINDS[settings.kind];
  if (!allowed.includes(scene.kind)) {
    throw new CliError(
      t("messages:check.sceneKind", {
        file: settings.sceneFile,
        kind: settings.kind,
        allowed: allowed.join(t("messages:render.or")),
        got: scene.kind,
      }),
      EXIT_BAD_INPUT,
    );
  }
  if (scene.kind === "path" || scene.kind === "motion") {
    const path: PathSpec = { ...scene.path };
    if (settings.tension !== undefined) {
      if (path.curve.type !== "cardinal") {
        throw new CliError(t("messages:check.cardinalOnly", { type: path.curve.type }), EXIT_BAD_INPUT);
      }
      path.curve = { ...path.curve, tension: settings.tension };
    }
    if (settings.grain !== undefined) path.grain = settings.grain;
    if (settings.endpoints !== undefined) path.endpoints = settings.endpoints;
    scene = { ...scene, path } as Scene;
  }
  if (scene.kind === "ffd") {
    const mesh = loadFfdMesh(scene.mesh, settings.sceneFile);
    return { settings, scene, rest: Float64Array.from(mesh.positions) };
  }
  return { settings, scene };
}

/** Reads a student's output file as text (size-checked); failures are a CliError (exit 2). */
export function readOutputFile(file: string): string {
  try {
    const size = statSync(file).size;
    if (size > MAX_OUTPUT_BYTES) {
      throw new CliError(
        t("messages:check.outputTooLarge", { file, size, limit: MAX_OUTPUT_BYTES }),
        EXIT_BAD_INPUT,
      );
    }
    return readFileSync(file, "utf8");
  } catch (error) {
    if (error instanceof CliError) throw error;
    const code = (error as NodeJS.ErrnoException).code;
    const reason =
      code === "ENOENT"
        ? t("messages:file.noSuchFile")
        : code === "EISDIR"
          ? t("messages:file.isDirectory")
          : (error as Error).message;
    throw new CliError(t("messages:check.cannotReadOutput", { file, reason }), EXIT_BAD_INPUT);
  }
}

/** Checks one student's output text against a prepared scene. */
export function checkText(prepared: PreparedCheck, text: string, source: string): CheckReport {
  const { settings, scene } = prepared;
  const options = settings.tolerance === undefined ? {} : { tolerance: settings.tolerance };
  try {
    switch (scene.kind) {
      case "path":
        if (settings.kind === "arclength")
          return checkArcLength(scene.path, arcLengthInput(text, scene.path.dimension, source), options);
        return checkPath(scene, pointInput(text, scene.path.dimension, source), options);
      case "motion":
        return checkArcLength(scene.path, arcLengthInput(text, scene.path.dimension, source), options);
      case "morph": {
        const pointCount = scene.keyframes[0]!.shape.points.length;
        return checkMorph(scene, morphInput(text, pointCount, source), options);
      }
      case "ffd":
        return checkFfd(scene, prepared.rest!, pointInput(text, 3, source), {
          ...options,
          ...(settings.time === undefined ? {} : { time: settings.time }),
        });
    }
  } catch (error) {
    if (error instanceof AnimlabInputError) throw new CliError(inputErrorText(error), EXIT_BAD_INPUT);
    throw error;
  }
}

function parseJson(text: string, source: string): unknown {
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new CliError(
      t("messages:check.notJson", { file: source, reason: (error as Error).message }),
      EXIT_BAD_INPUT,
    );
  }
}

/** Rows of numbers from JSON: [[x, y], …], a flat [x, y, x, y, …] or {points | positions: …}. */
function jsonRows(
  value: unknown,
  dim: number,
  source: string,
  field: string = t("messages:check.topLevel"),
): number[][] {
  let v = value;
  if (v && typeof v === "object" && !Array.isArray(v)) {
    const o = v as Record<string, unknown>;
    v =
      o.points ??
      o.positions ??
      (Array.isArray(o.frames) && o.frames.length > 0
        ? (o.frames[o.frames.length - 1] as Record<string, unknown>).positions
        : undefined);
  }
  if (!Array.isArray(v))
    throw new CliError(t("messages:check.notPoints", { file: source, field }), EXIT_BAD_INPUT);
  if (v.every((x) => typeof x === "number")) {
    if (v.length % dim !== 0)
      throw new CliError(
        t("messages:check.flatList", { file: source, count: v.length, dim }),
        EXIT_BAD_INPUT,
      );
    return Array.from({ length: v.length / dim }, (_, i) => v.slice(i * dim, (i + 1) * dim) as number[]);
  }
  return v.map((row, i) => {
    if (!Array.isArray(row) || !row.every((x) => typeof x === "number" && Number.isFinite(x))) {
      throw new CliError(
        t("messages:check.notNumbers", {
          file: source,
          field,
          index: i,
          value: JSON.stringify(row)?.slice(0, 60) ?? String(row),
        }),
        EXIT_BAD_INPUT,
      );
    }
    return row as number[];
  });
}

function pointInput(text: string, dim: number, source: string): Float64Array {
  if (looksLikeJson(text)) {
    const rows = jsonRows(parseJson(text, source), dim, source);
    return pointsFromRows(rows, dim, source);
  }
  const table = parseNumberTable(text, source);
  return pointsFromRows(table.rows, dim, source, table.lines);
}

function morphInput(text: string, pointCount: number, source: string): Float64Array[] {
  if (looksLikeJson(text)) {
    const value = parseJson(text, source);
    const frames = Array.isArray(value) ? value : (value as { frames?: unknown }).frames;
    if (!Array.isArray(frames))
      throw new CliError(t("messages:check.notFrames", { file: source }), EXIT_BAD_INPUT);
    return frames.map((frame, f) => flatten(jsonRows(frame, 2, source, `frames[${f}]`), 2));
  }
  return morphFramesFromTable(parseNumberTable(text, source), pointCount, source);
}

function arcLengthInput(text: string, dim: number, source: string): ArcLengthOutput {
  if (looksLikeJson(text)) {
    const value = parseJson(text, source) as Record<string, unknown>;
    const length = value.length;
    if (length !== undefined && typeof length !== "number")
      throw new CliError(t("messages:check.lengthNumber", { file: source }), EXIT_BAD_INPUT);
    return {
      ...(typeof length === "number" ? { length } : {}),
      table: value.table === undefined ? [] : jsonRows(value.table, 2, source, "table"),
      positions: value.positions === undefined ? [] : jsonRows(value.positions, dim + 1, source, "positions"),
    };
  }
  const table = parseNumberTable(text, source);
  return arcLengthOutputFromRows(table.rows, dim, source, table.lines);
}
