/// <reference lib="dom" />
// The page that draws an FFD scene in headless Chromium for `animlab render` (see
// ffdBrowser.ts): three.js's WebGLRenderer, lit like the studio's FFD view (ambient light, a
// key and a fill light, MeshStandardMaterial), the lattice's control points as spheres and its
// edges as lines drawn on top, in the scene's display colours. The vertices of every frame are
// computed by core in Node and handed to draw(); nothing here deforms anything.
import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  InstancedMesh,
  type InstancedMesh as InstancedMeshType,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from "three";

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
  lattice: { origin: number[]; s: number[]; t: number[]; u: number[]; l: number; m: number; n: number };
  camera: { azimuth: number; elevation: number; distance: number };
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

/** The studio FFD view's field of view and fold-over colour (packages/studio/src/ffd/ffdView.ts). */
const FOV_DEGREES = 40;
const FOLD_COLOR = new Color("#e00000");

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
  geometry: BufferGeometry;
  meshColor: Color;
  shownFolded: number[];
  spheres: InstancedMeshType | null;
  edges: LineSegments | null;
  edgePositions: Float32Array;
  edgePairs: Uint32Array;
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
  scene.add(new AmbientLight(0xffffff, 1.2));
  const sun = new DirectionalLight(0xffffff, 2.4);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const fill = new DirectionalLight(0xffffff, 0.8);
  fill.position.set(-4, -2, -3);
  scene.add(fill);

  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(new Float32Array(3 * config.vertexCount), 3));
  geometry.setAttribute("normal", new BufferAttribute(new Float32Array(3 * config.vertexCount), 3));
  // Vertex colours (linear RGB): the mesh colour, and the fold-over colour where it folds.
  const meshColor = new Color(config.meshColor);
  const colors = new Float32Array(3 * config.vertexCount);
  for (let v = 0; v < config.vertexCount; v++) colors.set([meshColor.r, meshColor.g, meshColor.b], 3 * v);
  geometry.setAttribute("color", new BufferAttribute(colors, 3));
  const indexBytes = decode(config.indices);
  geometry.setIndex(new BufferAttribute(new Uint32Array(indexBytes.buffer, 0, indexBytes.length / 4), 1));
  const material = new MeshStandardMaterial({
    vertexColors: true,
    roughness: 0.55,
    metalness: 0.05,
    side: DoubleSide,
  });
  const mesh = new Mesh(geometry, material);
  mesh.frustumCulled = false;
  scene.add(mesh);

  // Camera: on a sphere around the lattice's centre, as the studio places it.
  const { lattice } = config;
  const vec = (v: number[]) => new Vector3(v[0], v[1], v[2]);
  const diagonal = vec(lattice.s).add(vec(lattice.t)).add(vec(lattice.u));
  const centre = vec(lattice.origin).addScaledVector(diagonal, 0.5);
  const size = diagonal.length();
  const theta = (config.camera.azimuth * Math.PI) / 180;
  const phi = (config.camera.elevation * Math.PI) / 180;
  const direction = new Vector3(
    Math.cos(phi) * Math.sin(theta),
    Math.sin(phi),
    Math.cos(phi) * Math.cos(theta),
  );
  const far = config.camera.distance * size;
  const camera = new PerspectiveCamera(FOV_DEGREES, config.width / config.height, far / 100, far * 100);
  camera.position.copy(centre).addScaledVector(direction, far);
  camera.lookAt(centre);

  // The lattice: a sphere per control point and the edges between neighbours, on top.
  const { l, m, n } = lattice;
  const count = (l + 1) * (m + 1) * (n + 1);
  const pairs: number[] = [];
  const index = (i: number, j: number, k: number) => (i * (m + 1) + j) * (n + 1) + k;
  for (let i = 0; i <= l; i++)
    for (let j = 0; j <= m; j++)
      for (let k = 0; k <= n; k++) {
        if (i < l) pairs.push(index(i, j, k), index(i + 1, j, k));
        if (j < m) pairs.push(index(i, j, k), index(i, j + 1, k));
        if (k < n) pairs.push(index(i, j, k), index(i, j, k + 1));
      }
  let spheres: InstancedMeshType | null = null;
  let edges: LineSegments | null = null;
  const edgePositions = new Float32Array(3 * pairs.length);
  if (config.showLattice) {
    const dot = new MeshBasicMaterial({ color: config.latticeColor, depthTest: false });
    spheres = new InstancedMesh(new SphereGeometry(size * 0.012, 16, 12), dot, count);
    spheres.renderOrder = 2;
    spheres.frustumCulled = false;
    scene.add(spheres);
    const edgeGeometry = new BufferGeometry();
    edgeGeometry.setAttribute("position", new BufferAttribute(edgePositions, 3));
    edges = new LineSegments(
      edgeGeometry,
      new LineBasicMaterial({
        color: config.latticeColor,
        depthTest: false,
        transparent: true,
        opacity: 0.8,
      }),
    );
    edges.renderOrder = 1;
    edges.frustumCulled = false;
    scene.add(edges);
  }
  state = {
    renderer,
    scene,
    camera,
    geometry,
    meshColor,
    shownFolded: [],
    spheres,
    edges,
    edgePositions,
    edgePairs: Uint32Array.from(pairs),
    width: config.width,
    height: config.height,
  };
}

function draw(frame: FfdPageFrame, wantPng: boolean): FfdPagePicture {
  if (!state) throw new Error("setup() first");
  const { renderer, geometry, width, height } = state;
  const positions = decode(frame.positions);
  const normals = decode(frame.normals);
  const position = geometry.getAttribute("position") as BufferAttribute;
  const normal = geometry.getAttribute("normal") as BufferAttribute;
  (position.array as Float32Array).set(new Float32Array(positions.buffer, 0, positions.length / 4));
  (normal.array as Float32Array).set(new Float32Array(normals.buffer, 0, normals.length / 4));
  position.needsUpdate = true;
  normal.needsUpdate = true;
  if (frame.folded.length > 0 || state.shownFolded.length > 0) {
    const color = geometry.getAttribute("color") as BufferAttribute;
    const { meshColor } = state;
    for (const v of state.shownFolded) color.setXYZ(v, meshColor.r, meshColor.g, meshColor.b);
    for (const v of frame.folded) color.setXYZ(v, FOLD_COLOR.r, FOLD_COLOR.g, FOLD_COLOR.b);
    color.needsUpdate = true;
    state.shownFolded = frame.folded;
  }
  const cp = frame.controlPoints;
  if (state.spheres) {
    const matrix = new Matrix4();
    for (let c = 0; c < cp.length / 3; c++) {
      state.spheres.setMatrixAt(c, matrix.makeTranslation(cp[3 * c]!, cp[3 * c + 1]!, cp[3 * c + 2]!));
    }
    state.spheres.instanceMatrix.needsUpdate = true;
  }
  if (state.edges) {
    const pairs = state.edgePairs;
    for (let e = 0; e < pairs.length; e++)
      for (let a = 0; a < 3; a++) state.edgePositions[3 * e + a] = cp[3 * pairs[e]! + a]!;
    (state.edges.geometry.getAttribute("position") as BufferAttribute).needsUpdate = true;
  }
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
