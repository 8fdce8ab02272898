import { type JSONDocument, WebIO } from "@gltf-transform/core";
import { failMeshFile, MeshFileError } from "./meshFileError.js";
import { utf8Text } from "./textDecoding.js";

/** The bytes of a resource a .gltf file names by a relative URI (an external .bin), or null when there is none. */
export type GltfResourceReader = (uri: string) => Promise<Uint8Array | null> | Uint8Array | null;

const TRIANGLES = 4;

/**
 * Every triangle primitive of a glTF or GLB file (read by glTF Transform's WebIO over the file's
 * bytes, which needs neither the DOM nor Node: GLB chunks, data URIs, and external .bin files
 * through `resource`, which the CLI answers from the disk and the studio cannot), placed by its node's world matrix (in double precision:
 * the float32 accessor values times the matrix, not rounded again), as one triangle soup: flat
 * xyz, three corners per triangle. Morph targets, skins and materials are ignored; points and lines are refused.
 * Accessors that claim more elements than their buffer holds are refused (glTF Transform would
 * read past the buffer's end into zeros or fail deep inside).
 */
export async function gltfTriangles(
  file: string,
  bytes: Uint8Array,
  binary: boolean,
  resource: GltfResourceReader = () => null,
): Promise<Float64Array> {
  if (binary) checkGlbContainer(file, bytes);
  const io = new WebIO();
  let json: JSONDocument;
  try {
    json = binary
      ? await io.binaryToJSON(bytes)
      : { json: JSON.parse(utf8Text(bytes)) as JSONDocument["json"], resources: {} };
  } catch (error) {
    throw new MeshFileError(file, `not a readable ${binary ? "GLB" : "glTF"} file: ${firstLine(error)}`);
  }
  await readExternalBuffers(json, file, resource);
  checkByteRanges(json, file);
  const document = await io.readJSON(json);
  const triangles: number[] = [];
  for (const node of document.getRoot().listNodes()) {
    const mesh = node.getMesh();
    if (!mesh) continue;
    const matrix = node.getWorldMatrix();
    mesh.listPrimitives().forEach((primitive, p) => {
      const where = `mesh "${mesh.getName() || "(unnamed)"}" primitive ${p}`;
      if (primitive.getMode() !== TRIANGLES)
        failMeshFile(file, `${where} is not made of triangles (mode ${primitive.getMode()})`);
      const position = primitive.getAttribute("POSITION");
      if (!position) failMeshFile(file, `${where} has no POSITION`);
      const count = position.getCount();
      const array = position.getArray();
      if (!array || array.length < 3 * count || position.getElementSize() !== 3)
        failMeshFile(
          file,
          `${where}: POSITION claims ${count} vertices but its buffer holds ${Math.floor((array?.length ?? 0) / 3)}`,
        );
      const indices = primitive.getIndices();
      const order: number[] = indices
        ? Array.from(indices.getArray() ?? [], Number)
        : Array.from({ length: count }, (_, i) => i);
      if (indices && order.length < indices.getCount())
        failMeshFile(
          file,
          `${where}: indices claim ${indices.getCount()} entries but the buffer holds ${order.length}`,
        );
      const corners = order.slice(0, order.length - (order.length % 3));
      for (const v of corners) {
        if (!(v < count))
          failMeshFile(file, `${where}: triangle index ${v} is out of range (${count} vertices)`);
      }
      const point = [0, 0, 0];
      for (const v of corners) {
        position.getElement(v, point);
        const [x, y, z] = point as [number, number, number];
        // Column-major 4 x 4 world matrix.
        triangles.push(
          matrix[0] * x + matrix[4] * y + matrix[8] * z + matrix[12],
          matrix[1] * x + matrix[5] * y + matrix[9] * z + matrix[13],
          matrix[2] * x + matrix[6] * y + matrix[10] * z + matrix[14],
        );
      }
    });
  }
  if (triangles.length === 0) failMeshFile(file, "no triangles in the glTF file");
  return Float64Array.from(triangles);
}

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_SIZE: Record<string, number> = {
  SCALAR: 1,
  VEC2: 2,
  VEC3: 3,
  VEC4: 4,
  MAT2: 4,
  MAT3: 9,
  MAT4: 16,
};

/**
 * Refuses a file whose buffers, buffer views or accessors claim more bytes than are present
 * (glTF 2.0 §3.6: a view lies within its buffer, an accessor's last element within its view),
 * naming the first one that does, before any of it is read.
 */
function checkByteRanges({ json, resources }: JSONDocument, file: string): void {
  const fail = (what: string): never => failMeshFile(file, what);
  const buffers = json.buffers ?? [];
  buffers.forEach((buffer, b) => {
    const uri = buffer.uri;
    let present: number | undefined;
    if (uri === undefined) present = resources["@glb.bin"]?.byteLength;
    else if (uri.startsWith("data:")) {
      const comma = uri.indexOf(",");
      present = comma < 0 ? 0 : base64ByteLength(uri.slice(comma + 1));
    } else present = resources[uri]?.byteLength;
    if (present === undefined) fail(`buffers[${b}] has no data`);
    else if (present < buffer.byteLength)
      fail(`buffers[${b}] claims ${buffer.byteLength} bytes but holds ${present}`);
  });
  (json.bufferViews ?? []).forEach((view, v) => {
    const buffer = buffers[view.buffer];
    const end = (view.byteOffset ?? 0) + view.byteLength;
    if (!buffer) fail(`bufferViews[${v}] names buffer ${view.buffer}, which does not exist`);
    else if (end > buffer.byteLength)
      fail(`bufferViews[${v}] ends at byte ${end}, beyond its buffer's ${buffer.byteLength} bytes`);
  });
  (json.accessors ?? []).forEach((accessor, a) => {
    if (accessor.bufferView === undefined) return;
    const view =
      json.bufferViews?.[accessor.bufferView] ??
      fail(`accessors[${a}] names bufferView ${accessor.bufferView}, which does not exist`);
    const element = (COMPONENT_BYTES[accessor.componentType] ?? 4) * (TYPE_SIZE[accessor.type] ?? 1);
    const stride = view.byteStride ?? element;
    const end =
      (accessor.byteOffset ?? 0) + (accessor.count > 0 ? (accessor.count - 1) * stride + element : 0);
    if (end > view.byteLength)
      fail(
        `accessors[${a}] claims ${accessor.count} elements (${end} bytes) but its bufferView holds ${view.byteLength} bytes`,
      );
  });
}

/** The bytes a base64 text decodes to: 3 per 4 characters, less one per `=` of padding (RFC 4648 §4). */
function base64ByteLength(text: string): number {
  const digits = text.replace(/[^A-Za-z0-9+/=_-]/g, "");
  const padding = digits.endsWith("==") ? 2 : digits.endsWith("=") ? 1 : 0;
  return Math.floor((digits.length * 3) / 4) - padding;
}

/** Puts the bytes of every buffer named by a relative URI into `resources` (glTF 2.0 §3.6.1.1). */
async function readExternalBuffers(
  { json, resources }: JSONDocument,
  file: string,
  resource: GltfResourceReader,
): Promise<void> {
  for (const [b, buffer] of (json.buffers ?? []).entries()) {
    const uri = buffer.uri;
    if (uri === undefined || uri.startsWith("data:") || resources[uri]) continue;
    let bytes: Uint8Array | null;
    try {
      bytes = await resource(uri);
    } catch (error) {
      throw new MeshFileError(file, `buffers[${b}]: cannot read "${uri}": ${firstLine(error)}`);
    }
    if (bytes) resources[uri] = bytes as Uint8Array<ArrayBuffer>;
  }
}

const firstLine = (error: unknown): string =>
  ((error as Error)?.message ?? String(error)).split("\n")[0] ?? "";

/**
 * The GLB container (glTF 2.0 §4.4): a 12-byte header — magic "glTF", version 2, the total length
 * — then chunks of (length, type, data). A file cut short, or a header or chunk claiming more
 * bytes than the file has, is refused here in one line (glTF Transform reads such a file without
 * complaint when the cut falls in the binary chunk's padding or data).
 */
function checkGlbContainer(file: string, bytes: Uint8Array): void {
  const refuse = (reason: string): never => {
    throw new MeshFileError(file, `not a readable GLB file: ${reason}`);
  };
  if (bytes.length < 12) refuse(`${bytes.length} bytes, shorter than the 12-byte GLB header`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) refuse('no "glTF" magic at its start');
  const version = view.getUint32(4, true);
  if (version !== 2) refuse(`GLB version ${version}, not 2`);
  const length = view.getUint32(8, true);
  if (length !== bytes.length) refuse(`the header gives ${length} bytes but the file has ${bytes.length}`);
  for (let offset = 12; offset < length; ) {
    if (offset + 8 > length) refuse(`a chunk header at byte ${offset} runs past the end`);
    const chunk = view.getUint32(offset, true);
    if (offset + 8 + chunk > length)
      refuse(`the chunk at byte ${offset} claims ${chunk} bytes but ${length - offset - 8} follow it`);
    offset += 8 + chunk;
  }
}
