import { type FfdBinding, type FreeFormDeformation, vertexNormals } from "@animlab/core";
import { FfdGpuDeformer } from "@animlab/three";
import {
  BufferAttribute,
  BufferGeometry,
  type Material,
  Mesh,
  type WebGLProgramParametersWithUniforms,
  type WebGLRenderer,
} from "three";
import type { FfdSceneGraph } from "./ffdSceneGraph.js";
import { countGpuFrame, simulatedGpuFault } from "./gpuTestHooks.js";

/** What three.js's WebGLProgram reports after compiling (renderer.debug.checkShaderErrors, on by default). */
interface ProgramDiagnostics {
  runnable: boolean;
}

/**
 * The FFD view's mesh deformed on the GPU: a second three.js mesh beside the scene graph's
 * (ffdSceneGraph.ts keeps its own mesh, geometry and material, which the CPU path writes and
 * picking raycasts), drawn instead of it while the GPU path is on. Its geometry holds the
 * rest positions and rest normals (core's vertexNormals, once per mesh), the binding's (s, t, u)
 * and outside weights (FfdGpuDeformer, from the view's own binding: no second bind), and shares
 * the graph's index and colour attribute (fold-over colours, written by the CPU). Its material
 * is a clone of the graph's patched by FfdGpuDeformer (the deformation in the vertex shader,
 * normals from the Jacobian). After its first draw the compiled program is checked: if three.js
 * reports it not runnable (or a test simulates that, gpuTestHooks.ts), `failed` is set and
 * `onFailed` runs, so the view goes back to the CPU path.
 */
export class GpuMeshPicture {
  private readonly geometry = new BufferGeometry();
  private readonly mesh: Mesh<BufferGeometry, Material>;
  private deformer: FfdGpuDeformer | null = null;
  private material: Material | null = null;
  private source: Material | null = null;
  private sourceVersion = -1;
  private builtFault = "none";
  private restNormals = false;
  private rest: Float32Array = new Float32Array(0);
  private indices: ArrayLike<number> = new Uint32Array(0);
  /** Set when the deforming program did not compile or link on this context. */
  failed = false;
  /** True while this picture, not the graph's mesh, is drawn. */
  shown = false;

  constructor(
    private readonly graph: FfdSceneGraph,
    private readonly onFailed: () => void,
  ) {
    this.mesh = new Mesh(this.geometry);
    this.mesh.name = "ffd-mesh-gpu";
    this.mesh.visible = false;
    // Not pickable: the graph's mesh (CPU positions) is what the raycaster hits.
    this.mesh.raycast = () => {};
    // While this mesh's program compiles (between its onBeforeRender and onAfterRender), a
    // compile failure is reported as a warning and handled here (the CPU path takes over)
    // instead of three.js's console error; other programs keep the renderer's own handler.
    let handler: WebGLRenderer["debug"]["onShaderError"] = null;
    this.mesh.onBeforeRender = (renderer) => {
      handler = renderer.debug.onShaderError;
      renderer.debug.onShaderError = (gl, _program, vertexShader) => {
        console.warn(
          `animlab: the FFD vertex shader did not compile, the CPU deforms the mesh: ${gl.getShaderInfoLog(vertexShader) ?? ""}`,
        );
      };
    };
    this.mesh.onAfterRender = (renderer, _scene, _camera, _geometry, material) => {
      renderer.debug.onShaderError = handler;
      this.checkProgram(renderer, material);
    };
    const cpuAfterRender = graph.mesh.onAfterRender;
    graph.mesh.onAfterRender = function (this: Mesh, ...args) {
      cpuAfterRender.apply(this, args);
      countGpuFrame("cpu");
    };
  }

  /** A new mesh (rest positions and triangles): its GPU side is built when first shown. */
  setMesh(rest: Float32Array, indices: ArrayLike<number>): void {
    this.rest = rest;
    this.indices = indices;
    this.restNormals = false;
    this.disposeDeformer();
    this.geometry.dispose();
    for (const name of Object.keys(this.geometry.attributes)) this.geometry.deleteAttribute(name);
    this.geometry.setIndex(null);
  }

  /** A new binding (mesh or lattice): the deformer is made again when first shown. */
  setBinding(): void {
    this.disposeDeformer();
  }

  /**
   * Shows the GPU picture of `ffd`'s current control points (the binding `binding` of the rest
   * mesh): builds what is missing, uploads the displacements (FfdGpuDeformer.update) and hides
   * the graph's mesh. Returns the milliseconds of the upload (and of any building).
   */
  show(ffd: FreeFormDeformation, binding: FfdBinding): number {
    const started = performance.now();
    this.prepare(ffd, binding);
    this.deformer!.update();
    this.mesh.material = this.material!;
    if (!this.mesh.parent) this.graph.mesh.parent?.add(this.mesh);
    this.mesh.visible = true;
    this.graph.mesh.visible = false;
    this.shown = true;
    return performance.now() - started;
  }

  /** The graph's mesh (the CPU's positions) is drawn again. */
  hide(): void {
    if (!this.shown) return;
    this.mesh.visible = false;
    this.graph.mesh.visible = true;
    this.shown = false;
  }

  private prepare(ffd: FreeFormDeformation, binding: FfdBinding): void {
    const geometry = this.geometry;
    if (!this.restNormals) {
      geometry.setAttribute("position", new BufferAttribute(this.rest, 3));
      geometry.setAttribute("normal", new BufferAttribute(vertexNormals(this.rest, this.indices), 3));
      this.restNormals = true;
    }
    // The graph's triangles and colour attribute (one buffer each, shared by both meshes).
    const { index } = this.graph.geometry;
    if (geometry.index !== index) geometry.setIndex(index);
    const color = this.graph.geometry.getAttribute("color");
    if (color && geometry.getAttribute("color") !== color) geometry.setAttribute("color", color);
    if (this.deformer?.ffd !== ffd || this.deformer.binding !== binding) {
      this.disposeDeformer();
      this.deformer = new FfdGpuDeformer(geometry, ffd, { binding });
    }
    const source = this.graph.mesh.material as Material;
    const fault = simulatedGpuFault();
    if (
      !this.material ||
      source !== this.source ||
      source.version !== this.sourceVersion ||
      fault !== this.builtFault
    ) {
      this.material?.dispose();
      this.source = source;
      this.sourceVersion = source.version;
      this.builtFault = fault;
      this.material = this.deformer.patch(source.clone());
      if (fault === "shaderError") breakShader(this.material);
    }
  }

  /** After a draw: a program three.js found not runnable means the GPU path fails (once). */
  private checkProgram(renderer: WebGLRenderer, material: Material): void {
    countGpuFrame("gpu");
    if (this.failed) return;
    const program = (
      renderer.properties.get(material) as { currentProgram?: { diagnostics?: ProgramDiagnostics } }
    ).currentProgram;
    if (program?.diagnostics?.runnable === false) {
      this.failed = true;
      this.onFailed();
    }
  }

  private disposeDeformer(): void {
    this.deformer?.dispose();
    this.deformer = null;
    this.material?.dispose();
    this.material = null;
    for (const name of ["ffdLocal", "ffdInfluence"]) this.geometry.deleteAttribute(name);
  }

  /** Frees the GPU side (the view is going away). */
  dispose(): void {
    this.hide();
    this.disposeDeformer();
    this.mesh.removeFromParent();
    this.geometry.dispose();
  }
}

/**
 * A test's simulated compile failure (gpuTestHooks.ts fault "shaderError"): a `#error`
 * directive in the patched vertex shader, so the compiler itself refuses it.
 */
function breakShader(material: Material): void {
  const patched = material.onBeforeCompile;
  material.onBeforeCompile = (shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer) => {
    patched.call(material, shader, renderer);
    shader.vertexShader = shader.vertexShader.replace(
      "void main() {",
      "#error animlab test: simulated compile failure\nvoid main() {",
    );
  };
  const key = material.customProgramCacheKey.bind(material);
  material.customProgramCacheKey = () => `${key()}|broken`;
  material.needsUpdate = true;
}
