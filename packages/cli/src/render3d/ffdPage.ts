/// <reference lib="dom" />
// The page that draws an FFD scene in headless Chromium for `animlab render` (see
// ffdBrowser.ts). What it draws is @animlab/three's FfdPicture, the studio's FFD view's own
// picture: the same lights, mesh material, lattice spheres and edges, camera placement and
// field of view (packages/three/src/picture), so the two pictures are the same by construction
// (packages/studio/e2e/ffd-same-picture.spec.ts compares their pixels). The page's import map
// maps "@animlab/three" to that picture set alone (picture/index.ts: three.js is its one run-time
// import). The vertices of every frame, the lattice's edges (core's latticeEdges) and the
// camera placement (ffdCameraPlacement over core's cameraDirection) are computed in Node and
// handed over; nothing here deforms anything. What is the page's own: this protocol (setup,
// draw, webgl) and reading the pixels back.
import { applyCameraPlacement, type CameraPlacement, FfdPicture, FOLD_OVER_COLOR } from "@animlab/three";
import { type BufferAttribute, Color, PerspectiveCamera, Scene, WebGLRenderer } from "three";

/** What setup() receives (JSON from Node). */
export interface FfdPageSetup {
  width: number;
  height: number;
  background: string;
  meshColor: string;
  latticeColor: string;
  showLattice: boolean;
  /** Triangle indices, base64 of a little-endian Uint32Array. */
  indices: string;
  vertexCount: number;
  controlPointCount: number;
  /** The lattice's edges (core's latticeEdges: index pairs), base64 of a little-endian Uint32Array. */
  edges: string;
  /** The plain control points' radius (@animlab/three's controlPointRadius). */
  pointRadius: number;
  /** Where the camera is and looks (@animlab/three's ffdCameraPlacement). */
  camera: CameraPlacement;
}

/** One frame: base64 float32 positions and normals, the control points (flat xyz), the folded vertices. */
export interface FfdPageFrame {
  positions: string;
  normals: string;
  controlPoints: number[];
  folded: number[];
}

/** What draw() returns: the picture as RGBA rows from the top (base64) and, if asked, a PNG data URL. */
export interface FfdPagePicture {
  rgba: string;
  png: string | null;
}

const FOLD_COLOR = new Color(FOLD_OVER_COLOR);

function decode(base64: string): Uint8Array {
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

function encode(bytes: Uint8Array): string {
  let text = "";
  for (let i = 0; i < bytes.length; i += 0x8000)
    text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000) as unknown as number[]);
  return btoa(text);
}

let state: {
  renderer: WebGLRenderer;
  scene: Scene;
  camera: PerspectiveCamera;
  picture: FfdPicture;
  meshColor: Color;
  latticeColor: string;
  showLattice: boolean;
  shownFolded: number[];
  width: number;
  height: number;
} | null = null;

function setup(config: FfdPageSetup): void {
  const canvas = document.createElement("canvas");
  document.body.append(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(config.width, config.height, false);
  const scene = new Scene();
  scene.background = new Color(config.background);
  const picture = new FfdPicture();
  scene.add(picture.root);
  const indexBytes = decode(config.indices);
  picture.setMesh(
    new Uint32Array(indexBytes.buffer, 0, indexBytes.length / 4),
    config.vertexCount,
    config.meshColor,
  );
  // The positions change every frame and no bounding sphere is computed: never culled.
  picture.mesh.frustumCulled = false;
  const edgeBytes = decode(config.edges);
  picture.setLattice(
    config.controlPointCount,
    new Uint32Array(edgeBytes.buffer, 0, edgeBytes.length / 4),
    config.pointRadius,
    config.latticeColor,
  );
  const camera = new PerspectiveCamera();
  applyCameraPlacement(camera, config.camera, config.width / config.height);
  state = {
    renderer,
    scene,
    camera,
    picture,
    meshColor: new Color(config.meshColor),
    latticeColor: config.latticeColor,
    showLattice: config.showLattice,
    shownFolded: [],
    width: config.width,
    height: config.height,
  };
}

function draw(frame: FfdPageFrame, wantPng: boolean): FfdPagePicture {
  if (!state) throw new Error("setup() first");
  const { renderer, picture, width, height } = state;
  const positions = decode(frame.positions);
  const normals = decode(frame.normals);
  const { geometry } = picture;
  picture.positions.set(new Float32Array(positions.buffer, 0, positions.length / 4));
  picture.normals.set(new Float32Array(normals.buffer, 0, normals.length / 4));
  geometry.getAttribute("position").needsUpdate = true;
  geometry.getAttribute("normal").needsUpdate = true;
  if (frame.folded.length > 0 || state.shownFolded.length > 0) {
    const color = geometry.getAttribute("color") as BufferAttribute;
    const { meshColor } = state;
    for (const v of state.shownFolded) color.setXYZ(v, meshColor.r, meshColor.g, meshColor.b);
    for (const v of frame.folded) color.setXYZ(v, FOLD_COLOR.r, FOLD_COLOR.g, FOLD_COLOR.b);
    color.needsUpdate = true;
    state.shownFolded = frame.folded;
  }
  picture.placeLattice(frame.controlPoints, state.showLattice, state.latticeColor);
  renderer.render(state.scene, state.camera);
  const gl = renderer.getContext();
  const bottomUp = new Uint8Array(4 * width * height);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
  const rgba = new Uint8Array(bottomUp.length);
  const row = 4 * width;
  for (let y = 0; y < height; y++)
    rgba.set(bottomUp.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  const png = wantPng ? renderer.domElement.toDataURL("image/png") : null;
  return { rgba: encode(rgba), png };
}

(window as unknown as { animlabFfd: unknown }).animlabFfd = {
  setup,
  draw,
  webgl: () => {
    const gl = state?.renderer.getContext();
    return gl ? String(gl.getParameter(gl.VERSION)) : null;
  },
};
