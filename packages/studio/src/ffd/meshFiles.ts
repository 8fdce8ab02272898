import type { TriangleMesh } from "@animlab/core";
import { MESH_LIMITS } from "@animlab/three";
import { BufferAttribute, BufferGeometry, type Mesh, type Object3D, Vector3 } from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { OBJLoader } from "three/addons/loaders/OBJLoader.js";
import { PLYLoader } from "three/addons/loaders/PLYLoader.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";
import { t } from "../i18n/index.js";
import { formatFixed } from "../ui/format.js";
import { triangleCount, vertexCount } from "./ffdCounts.js";
import { type MeshFileFormat, meshFileFormat } from "./meshFileNames.js";

/** Mesh files larger than this are refused before they are read: @animlab/three's one limits table, as the CLI. */
export const MAX_MESH_FILE_BYTES = MESH_LIMITS.fileBytes;
/** Limits of an imported mesh, after welding (the same table): the studio deforms every vertex at every frame. */
export const MAX_MESH_VERTICES = MESH_LIMITS.vertices;
export const MAX_MESH_TRIANGLES = MESH_LIMITS.triangles;

/** A mesh file that cannot be used: the message is one line naming the file and the reason. */
export class MeshFileError extends Error {
  constructor(
    readonly file: string,
    reason: string,
  ) {
    super(`${file}: ${reason}`);
    this.name = "MeshFileError";
  }
}

/** Refuses a file before reading it: unknown ending, empty, or over the size cap. */
export function checkMeshFileSize(name: string, size: number): MeshFileFormat {
  const format = meshFileFormat(name);
  if (!format) throw new MeshFileError(name, t("ffd:meshFiles.notMeshFile"));
  if (size === 0) throw new MeshFileError(name, t("ffd:meshFiles.empty"));
  if (size > MAX_MESH_FILE_BYTES)
    throw new MeshFileError(
      name,
      t("ffd:meshFiles.tooLarge", {
        size: formatFixed(size / 2 ** 20, 1),
        limit: MAX_MESH_FILE_BYTES / 2 ** 20,
      }),
    );
  return format;
}

/**
 * Reads a mesh file with three.js's loaders (OBJLoader, STLLoader, PLYLoader, GLTFLoader; a
 * glTF scene's triangle meshes merged with their world transforms) into the indexed triangle
 * mesh the FFD lab deforms: positions welded where they coincide (mergeVertices), as the
 * built-in meshes and the CLI. Throws a MeshFileError naming the file and the reason: size,
 * empty or truncated file, a loader's exception, no triangles, indices out of range, a
 * coordinate that is not a finite number, too many vertices or triangles.
 */
export async function parseMeshFile(name: string, bytes: ArrayBuffer): Promise<TriangleMesh> {
  const format = checkMeshFileSize(name, bytes.byteLength);
  let geometry: BufferGeometry;
  try {
    geometry = await loadGeometry(name, format, bytes);
  } catch (error) {
    if (error instanceof MeshFileError) throw error;
    const reason = error instanceof Error ? error.message : String(error);
    throw new MeshFileError(
      name,
      t("ffd:meshFiles.loaderFailed", { format: format.toUpperCase(), reason: reason.split("\n")[0] }),
    );
  }
  return toTriangleMesh(name, geometry);
}

async function loadGeometry(
  name: string,
  format: MeshFileFormat,
  bytes: ArrayBuffer,
): Promise<BufferGeometry> {
  switch (format) {
    case "obj": {
      const text = new TextDecoder().decode(bytes);
      checkObjFaces(name, text);
      return mergedGeometry(name, new OBJLoader().parse(text));
    }
    case "stl":
      checkBinaryStl(name, bytes);
      return new STLLoader().parse(bytes);
    case "ply":
      return new PLYLoader().parse(bytes);
    case "gltf":
    case "glb": {
      const gltf = await new GLTFLoader().parseAsync(bytes, "");
      return mergedGeometry(name, gltf.scene);
    }
  }
}

/**
 * OBJ faces name vertices by 1-based (or negative, relative) indices; OBJLoader reads a wrong
 * one as a missing coordinate, so faces are checked first: every index must name a `v` line
 * before it.
 */
function checkObjFaces(name: string, text: string): void {
  let vertices = 0;
  let lineNumber = 0;
  for (const line of text.split("\n")) {
    lineNumber++;
    const trimmed = line.trimStart();
    if (trimmed.startsWith("v ") || trimmed.startsWith("v\t")) vertices++;
    else if (trimmed.startsWith("f ") || trimmed.startsWith("f\t")) {
      for (const token of trimmed.slice(2).trim().split(/\s+/)) {
        const index = Number.parseInt(token.split("/")[0]!, 10);
        const resolved = index < 0 ? vertices + index + 1 : index;
        if (!Number.isInteger(index) || index === 0 || resolved < 1 || resolved > vertices)
          throw new MeshFileError(
            name,
            t("ffd:meshFiles.faceOutOfRange", {
              line: lineNumber,
              index: token.split("/")[0],
              vertices: vertexCount(vertices),
            }),
          );
      }
    }
  }
}

/** A binary STL (not starting with "solid") must be 84 + 50 n bytes for the n triangles its header gives. */
function checkBinaryStl(name: string, bytes: ArrayBuffer): void {
  const head = new TextDecoder().decode(new Uint8Array(bytes, 0, Math.min(bytes.byteLength, 85)));
  if (/^\s*solid/.test(head)) return; // ASCII STL: the loader reads its facets
  if (bytes.byteLength < 84)
    throw new MeshFileError(name, t("ffd:meshFiles.stlHeader", { bytes: bytes.byteLength }));
  const triangles = new DataView(bytes).getUint32(80, true);
  const expected = 84 + 50 * triangles;
  if (bytes.byteLength !== expected)
    throw new MeshFileError(
      name,
      t("ffd:meshFiles.stlTruncated", {
        triangles: triangleCount(triangles),
        expected,
        bytes: bytes.byteLength,
      }),
    );
}

/** The triangle meshes under `root`, each in world coordinates, as one geometry (positions and indices). */
function mergedGeometry(name: string, root: Object3D): BufferGeometry {
  root.updateMatrixWorld(true);
  const positions: number[] = [];
  const indices: number[] = [];
  const p = new Vector3();
  root.traverse((object) => {
    const mesh = object as Mesh;
    // Triangle meshes only (GLTFLoader turns strips and fans into lists); points and lines are left out.
    if (!mesh.isMesh || (object as { isPoints?: boolean }).isPoints) return;
    const geometry = mesh.geometry as BufferGeometry;
    const position = geometry.getAttribute("position");
    if (!position) return;
    const offset = positions.length / 3;
    for (let v = 0; v < position.count; v++) {
      p.fromBufferAttribute(position, v).applyMatrix4(mesh.matrixWorld);
      positions.push(p.x, p.y, p.z);
    }
    const index = geometry.getIndex();
    const count = index ? index.count : position.count;
    for (let i = 0; i < count; i++) {
      const v = index ? index.getX(i) : i;
      if (!(v < position.count))
        throw new MeshFileError(
          name,
          t("ffd:meshFiles.meshIndexOutOfRange", {
            mesh: mesh.name || t("ffd:meshFiles.unnamed"),
            index: v,
            vertices: vertexCount(position.count),
          }),
        );
      indices.push(offset + v);
    }
  });
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(Float32Array.from(positions), 3));
  geometry.setIndex(new BufferAttribute(Uint32Array.from(indices), 1));
  return geometry;
}

/** Checks the loaded geometry and welds it into the lab's indexed triangle mesh. */
function toTriangleMesh(name: string, loaded: BufferGeometry): TriangleMesh {
  const position = loaded.getAttribute("position");
  if (!position || position.count === 0) throw new MeshFileError(name, t("ffd:meshFiles.noVertices"));
  const index = loaded.getIndex();
  const corners = index ? index.count : position.count;
  if (corners < 3) throw new MeshFileError(name, t("ffd:meshFiles.noTriangles"));
  if (corners % 3 !== 0) throw new MeshFileError(name, t("ffd:meshFiles.corners", { corners }));
  if (corners / 3 > MAX_MESH_TRIANGLES)
    throw new MeshFileError(
      name,
      t("ffd:meshFiles.tooManyTriangles", { count: corners / 3, limit: MAX_MESH_TRIANGLES }),
    );
  if (index) {
    for (let i = 0; i < index.count; i++) {
      const v = index.getX(i);
      if (!(v >= 0 && v < position.count))
        throw new MeshFileError(
          name,
          t("ffd:meshFiles.indexOutOfRange", { index: v, vertices: vertexCount(position.count) }),
        );
    }
  }
  for (let v = 0; v < position.count; v++) {
    const x = position.getX(v);
    const y = position.getY(v);
    const z = position.getZ(v);
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z))
      throw new MeshFileError(name, t("ffd:meshFiles.notFinite", { vertex: v, x, y, z }));
  }
  const bare = new BufferGeometry();
  bare.setAttribute("position", position);
  if (index) bare.setIndex(index);
  const welded = mergeVertices(bare);
  const weldedPosition = welded.getAttribute("position");
  const weldedIndex = welded.getIndex()!;
  if (weldedPosition.count > MAX_MESH_VERTICES)
    throw new MeshFileError(
      name,
      t("ffd:meshFiles.tooManyVertices", { count: weldedPosition.count, limit: MAX_MESH_VERTICES }),
    );
  return {
    positions: Float32Array.from(weldedPosition.array as ArrayLike<number>),
    indices: Uint32Array.from(weldedIndex.array as ArrayLike<number>),
  };
}
