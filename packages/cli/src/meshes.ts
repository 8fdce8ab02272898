import { readFileSync, statSync } from "node:fs";
import { dirname, resolve } from "node:path";
import type { FfdMeshSpec, TriangleMesh } from "@animlab/core";
import {
  builtinMesh,
  checkMeshFileSize,
  checkMeshReadOptions,
  MeshFileError,
  type MeshReadOptions,
  type MeshVertexSet,
  meshFileFormat,
  readMeshFile,
  readMeshFileSync,
  toTriangleMesh,
} from "@animlab/three";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "./exitCodes.js";
import { t } from "./i18n/index.js";

/**
 * The CLI's side of mesh reading: the files. Reading itself (formats, checks, limits, the weld
 * policy, the built-in models) is @animlab/three's meshes module, the same code the studio runs,
 * so both deform the same vertices for the same file. Here: the path resolved beside the scene,
 * its size checked against MESH_LIMITS before it is read, external glTF buffers read beside the
 * .gltf, and every MeshFileError turned into a one-line CliError (exit 2) naming the file.
 */
export type { MeshReadOptions };
export type FfdVertexSet = MeshVertexSet;

/**
 * The vertices an FFD scene deforms, in double precision: a built-in model, an OBJ, STL, PLY,
 * glTF/GLB file or a point list (.json or .csv, no faces) relative to the scene file; welded as
 * `options` says (see MeshReadOptions). Bad files are a one-line CliError (exit 2).
 */
export async function readFfdVerticesAsync(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): Promise<FfdVertexSet> {
  checkWeld(options);
  if (spec.type === "builtin") return cliErrors(() => builtinMesh(spec, options));
  const file = meshFile(spec.path, sceneFile);
  const bytes = readFileSync(file);
  return cliErrorsAsync(() =>
    readMeshFile(file, bytes, {
      ...options,
      pointLists: true,
      resource: (uri) => besideFile(file, uri),
    }),
  );
}

/** {@link readFfdVerticesAsync} without glTF (whose reader is asynchronous), for synchronous callers. */
export function readFfdVertices(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): FfdVertexSet {
  checkWeld(options);
  if (spec.type === "builtin") return cliErrors(() => builtinMesh(spec, options));
  const file = meshFile(spec.path, sceneFile);
  const format = meshFileFormat(file);
  if (format === "gltf" || format === "glb")
    throw new CliError(t("messages:mesh.gltfAsync", { file }), EXIT_RUNTIME);
  const bytes = readFileSync(file);
  return cliErrors(() => readMeshFileSync(file, bytes, { ...options, pointLists: true }));
}

/**
 * The triangle mesh an FFD scene names, for drawing and export (float32 positions, as WebGL
 * and the exporters take them): {@link readFfdVerticesAsync}, refusing a point set (no faces).
 */
export async function loadFfdMeshAsync(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): Promise<TriangleMesh> {
  const vertices = await readFfdVerticesAsync(spec, sceneFile, options);
  return cliErrors(() => toTriangleMesh(vertices, specName(spec)));
}

/** {@link loadFfdMeshAsync} without glTF (whose reader is asynchronous), for synchronous callers. */
export function loadFfdMesh(
  spec: FfdMeshSpec,
  sceneFile: string,
  options: MeshReadOptions = {},
): TriangleMesh {
  const vertices = readFfdVertices(spec, sceneFile, options);
  return cliErrors(() => toTriangleMesh(vertices, specName(spec)));
}

const specName = (spec: FfdMeshSpec): string => (spec.type === "file" ? spec.path : spec.name);

function checkWeld(options: MeshReadOptions): void {
  try {
    checkMeshReadOptions(options);
  } catch {
    throw new CliError(t("messages:mesh.weld", { value: String(options.weld) }), EXIT_BAD_INPUT);
  }
}

/** The mesh file a scene names, resolved beside the scene and checked for its ending and size. */
function meshFile(path: string, sceneFile: string): string {
  const file = resolve(dirname(sceneFile), path);
  let size: number;
  try {
    size = statSync(file).size;
  } catch {
    throw new CliError(t("messages:mesh.cannotRead", { scene: sceneFile, file }), EXIT_BAD_INPUT);
  }
  cliErrors(() => checkMeshFileSize(file, size, true));
  return file;
}

/** An external buffer a .gltf names (a relative URI, percent-encoded), read beside it; null when there is none. */
function besideFile(file: string, uri: string): Uint8Array | null {
  try {
    return readFileSync(resolve(dirname(file), decodeURIComponent(uri)));
  } catch {
    return null;
  }
}

function toCliError(error: unknown): unknown {
  // @animlab/three's English sentence (it names the file and the limit), framed in the CLI's language.
  return error instanceof MeshFileError
    ? new CliError(t("messages:mesh.file", { detail: error.message }), EXIT_BAD_INPUT)
    : error;
}

function cliErrors<T>(read: () => T): T {
  try {
    return read();
  } catch (error) {
    throw toCliError(error);
  }
}

async function cliErrorsAsync<T>(read: () => Promise<T>): Promise<T> {
  try {
    return await read();
  } catch (error) {
    throw toCliError(error);
  }
}
