import { resolve } from "node:path";
import { AnimlabInputError, sampleFfdScene, samplePathQueries, sampleScene } from "@animlab/core";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { optionErrorText } from "../i18n/coreErrors.js";
import { t } from "../i18n/index.js";
import { readFfdVerticesAsync } from "../meshes.js";
import { readSceneFile } from "../sceneFile.js";

export interface SampleOptions {
  /** Points at these global parameters t = i + u (path and motion scenes). */
  atParameters?: readonly number[];
  /** Points at these arc lengths s (path and motion scenes). */
  atLengths?: readonly number[];
  /** Round every number to this many significant digits (default: shortest round-trip). */
  digits?: number;
  /**
   * FFD: deform this point list (.json, .csv) or mesh file instead of the scene's mesh (a path
   * relative to the working directory).
   */
  points?: string;
  /** FFD: weld vertices closer than this (scene units; see MeshReadOptions). */
  weld?: number;
}

/** JSON.stringify's replacer for --digits: numbers to `digits` significant digits. */
function roundedTo(digits: number) {
  return (_key: string, value: unknown) =>
    typeof value === "number" && Number.isFinite(value) ? Number(value.toPrecision(digits)) : value;
}

/**
 * `animlab sample <scene>`: the evaluated geometry as JSON — for a path the emitted points and
 * per-segment data; for a motion t, u, s, position and tangent or frame per frame; for a morph
 * every in-between with its quality figures; for an FFD the lattice and deformed vertices per
 * frame (only bounds and fold-over counts with `summary`). With `atParameters` or `atLengths`
 * (path and motion scenes) it answers only those points and the path's lengths (core's
 * samplePathQueries). An FFD scene deforms its mesh, or with `points` a point list (.json, .csv:
 * no faces needed) or another mesh file, read in double precision where the format carries it
 * (point lists, OBJ), welded only as `weld` says (see meshes.ts, MeshReadOptions). Numbers are
 * printed as the shortest decimal that reads back as the same double, or to `digits` significant
 * digits.
 */
export async function sampleCommand(
  sceneFile: string,
  pretty: boolean,
  summary = false,
  options: SampleOptions = {},
): Promise<string> {
  const scene = readSceneFile(sceneFile);
  const replacer = options.digits ? roundedTo(options.digits) : undefined;
  const indent = pretty ? 2 : undefined;
  if (options.atParameters || options.atLengths) {
    if (scene.kind !== "path" && scene.kind !== "motion") {
      throw new CliError(
        t("messages:sample.pathOnly", { file: sceneFile, kind: scene.kind }),
        EXIT_BAD_INPUT,
      );
    }
    try {
      const queries = samplePathQueries(scene.path, options.atParameters ?? [], options.atLengths ?? []);
      return `${JSON.stringify({ kind: scene.kind, title: scene.title, ...queries }, replacer, indent)}\n`;
    } catch (error) {
      if (!(error instanceof AnimlabInputError)) throw error;
      const option = error.field.startsWith("t[") ? "--at-t" : "--at-s";
      throw new CliError(optionErrorText(option, error), EXIT_BAD_INPUT);
    }
  }
  if (scene.kind !== "ffd" && (options.points !== undefined || options.weld !== undefined)) {
    throw new CliError(
      t("messages:sample.ffdOnly", {
        file: sceneFile,
        option: options.points !== undefined ? "--points" : "--weld",
        kind: scene.kind,
      }),
      EXIT_BAD_INPUT,
    );
  }
  const sample =
    scene.kind === "ffd"
      ? sampleFfdScene(
          scene,
          await readFfdVerticesAsync(
            options.points !== undefined ? { type: "file", path: resolve(options.points) } : scene.mesh,
            sceneFile,
            options.weld !== undefined ? { weld: options.weld } : {},
          ),
          { summary },
        )
      : sampleScene(scene);
  return `${JSON.stringify(sample, replacer, indent)}\n`;
}
