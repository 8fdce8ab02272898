import { type Accessor, Document, NodeIO } from "@gltf-transform/core";

// Mesh files written here, for the studio's unit tests (test/ffdMeshFiles.test.ts) and its
// browser tests (e2e/ffd-mesh-files.spec.ts) alike.

/** A unit cube as OBJ text, written by hand: 8 vertices, 6 quads (12 triangles), faces outward. */
export const CUBE_OBJ = `# unit cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 5 8 4 1
`;

type MakeAccessor = (type: "VEC3" | "SCALAR", array: Float32Array | Uint16Array) => Accessor;

/** A GLB file of the scene `build` adds to a glTF-Transform document (accessors on one buffer). */
async function glb(build: (doc: Document, accessor: MakeAccessor) => void): Promise<ArrayBuffer> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  build(doc, (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer));
  return (await new NodeIO().writeBinary(doc)).slice().buffer as ArrayBuffer;
}

/**
 * A box of 24 corners (4 per face, as exporters write boxes with flat normals) under a node
 * translated by (2, 0, 0) and scaled by (1, 2, 1), and a second mesh (one triangle, no indices)
 * under a node at (0, 0, 3): merged in world space, 11 welded vertices and 13 triangles.
 */
export function boxGlb(): Promise<ArrayBuffer> {
  return glb((doc, accessor) => {
    const corners = [
      [0, 0, 0],
      [1, 0, 0],
      [1, 1, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 0, 1],
      [1, 1, 1],
      [0, 1, 1],
    ];
    const faces = [
      [0, 3, 2, 1],
      [4, 5, 6, 7],
      [0, 1, 5, 4],
      [1, 2, 6, 5],
      [2, 3, 7, 6],
      [4, 7, 3, 0],
    ];
    const positions = faces.flatMap((face) => face.flatMap((c) => corners[c]!));
    const indices = faces.flatMap((_, f) => [4 * f, 4 * f + 1, 4 * f + 2, 4 * f, 4 * f + 2, 4 * f + 3]);
    const box = doc.createMesh("box").addPrimitive(
      doc
        .createPrimitive()
        .setAttribute("POSITION", accessor("VEC3", new Float32Array(positions)))
        .setIndices(accessor("SCALAR", new Uint16Array(indices))),
    );
    const triangle = doc
      .createMesh("triangle")
      .addPrimitive(
        doc
          .createPrimitive()
          .setAttribute("POSITION", accessor("VEC3", new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]))),
      );
    doc
      .createScene("scene")
      .addChild(doc.createNode("box").setMesh(box).setTranslation([2, 0, 0]).setScale([1, 2, 1]))
      .addChild(doc.createNode("triangle").setMesh(triangle).setTranslation([0, 0, 3]));
  });
}

/** Two nodes sharing one triangle mesh: one translated by (10, 0, 0), one scaled by 2. */
export function twoNodeGlb(): Promise<ArrayBuffer> {
  return glb((doc, accessor) => {
    const mesh = doc.createMesh("tri").addPrimitive(
      doc
        .createPrimitive()
        .setAttribute("POSITION", accessor("VEC3", new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])))
        .setIndices(accessor("SCALAR", new Uint16Array([0, 1, 2]))),
    );
    const a = doc.createNode("a").setMesh(mesh).setTranslation([10, 0, 0]);
    const b = doc.createNode("b").setMesh(mesh).setScale([2, 2, 2]);
    doc.createScene("scene").addChild(a).addChild(b);
  });
}
