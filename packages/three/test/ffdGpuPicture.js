// The picture half of ffdGpuDeformer.test.ts, run as a module in headless Chromium: one twisted
// cylinder drawn by three.js twice, deformed on the CPU (core's deform and vertexNormals into a
// plain geometry) and on the GPU (the rest geometry, a material patched by FfdGpuDeformer); the
// coverage and normal-shaded pixels of the two are compared, and the undeformed mesh's coverage
// shows that the twist moved the silhouette. The result is left in globalThis.ffdGpuPicture.

import * as THREE from "three";
import { FfdGpuDeformer as Deformer } from "/animlab-three/ffdGpuDeformer.js";
import * as core from "/core/index.js";

const mesh = core.cylinderMesh(0.5, 2, 48, 64);
const lattice = core.fitLattice(mesh.positions, [2, 4, 2], 0.05);
const makeFfd = () => {
  const ffd = new core.FreeFormDeformation(lattice, { basis: "bernstein" });
  // A twist about y: each plane j of control points turned by 0.5 j radians.
  for (let i = 0; i <= 2; i++)
    for (let j = 0; j <= 4; j++)
      for (let k = 0; k <= 2; k++) {
        const index = ffd.index(i, j, k);
        const x = ffd.restControlPoints[3 * index];
        const z = ffd.restControlPoints[3 * index + 2];
        const angle = 0.5 * j;
        ffd.moveControlPoint(
          index,
          x * Math.cos(angle) - z * Math.sin(angle) - x,
          0,
          x * Math.sin(angle) + z * Math.cos(angle) - z,
        );
      }
  return ffd;
};
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setSize(256, 256, false);
renderer.setPixelRatio(1);
const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
camera.position.set(3, 2.5, 4);
camera.lookAt(0, 1, 0);
const pixels = (object) => {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0, 0, 0);
  scene.add(object);
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const out = new Uint8Array(256 * 256 * 4);
  gl.readPixels(0, 0, 256, 256, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
};
// CPU: core's deformation and core's vertex normals into a plain geometry.
const cpuFfd = makeFfd();
const deformed = cpuFfd.deform(cpuFfd.bind(mesh.positions), new Float32Array(mesh.positions.length));
const cpuGeometry = new THREE.BufferGeometry();
cpuGeometry.setAttribute("position", new THREE.BufferAttribute(deformed, 3));
cpuGeometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
cpuGeometry.setAttribute(
  "normal",
  new THREE.BufferAttribute(core.vertexNormals(deformed, mesh.indices, new Float32Array(deformed.length)), 3),
);
// GPU: the rest mesh, the patched material.
const gpuGeometry = new THREE.BufferGeometry();
gpuGeometry.setAttribute("position", new THREE.BufferAttribute(Float32Array.from(mesh.positions), 3));
gpuGeometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
gpuGeometry.computeVertexNormals();
const gpu = new Deformer(gpuGeometry, makeFfd());
const silhouette = (geometry, patch) => {
  const material = new THREE.MeshBasicMaterial({ color: 0xffffff });
  return pixels(new THREE.Mesh(geometry, patch ? gpu.patch(material) : material));
};
const shaded = (geometry, patch) => {
  const material = new THREE.MeshNormalMaterial();
  return pixels(new THREE.Mesh(geometry, patch ? gpu.patch(material) : material));
};
const a = silhouette(cpuGeometry, false);
const b = silhouette(gpuGeometry, true);
const rest = silhouette(gpuGeometry.clone().deleteAttribute("ffdLocal"), false);
let covered = 0;
let differ = 0;
let differFromRest = 0;
for (let p = 0; p < a.length; p += 4) {
  if (a[p] > 127) covered++;
  if (a[p] > 127 !== b[p] > 127) differ++;
  if (a[p] > 127 !== rest[p] > 127) differFromRest++;
}
const c = shaded(cpuGeometry, false);
const d = shaded(gpuGeometry, true);
let sum = 0;
let both = 0;
for (let p = 0; p < c.length; p += 4) {
  if (a[p] > 127 && b[p] > 127) {
    both++;
    sum += Math.abs(c[p] - d[p]) + Math.abs(c[p + 1] - d[p + 1]) + Math.abs(c[p + 2] - d[p + 2]);
  }
}
globalThis.ffdGpuPicture = { covered, differ, differFromRest, meanShadeDifference: sum / (3 * both) };
