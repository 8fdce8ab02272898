import type { FfdScene } from "@animlab/core";
import { BufferAttribute, BufferGeometry, Color, Mesh, MeshStandardMaterial, WebGLRenderer } from "three";
import { GLTFExporter } from "three/addons/exporters/GLTFExporter.js";
import { OBJExporter } from "three/addons/exporters/OBJExporter.js";
import { t } from "../i18n/index.js";
import type { ThreeStage } from "../view3d/threeStage.js";

/**
 * The FFD view's exports: the deformed mesh as OBJ or binary glTF (three's exporters, without
 * the fold-over colours), the canvas as PNG, and the frames of "Export animation…". Every
 * export is core's CPU deform: with the GPU path on, the view settles the CPU's positions first
 * (DeformStep.settle) and draws exported frames from them (DeformStep.deformAll while exporting),
 * so nothing here is read back from the GPU.
 */

/** The mesh to export: the shown positions and normals, the triangles, the scene's mesh colour and title. */
export interface ExportedMesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
  scene: FfdScene | null;
}

function exportMesh({ positions, normals, indices, scene }: ExportedMesh): Mesh {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(positions.slice(), 3));
  geometry.setAttribute("normal", new BufferAttribute(normals.slice(), 3));
  geometry.setIndex(new BufferAttribute(indices.slice(), 1));
  const color = new Color(scene?.display.meshColor ?? "#8fb3d9");
  const mesh = new Mesh(geometry, new MeshStandardMaterial({ color }));
  mesh.name = scene?.title ?? "ffd";
  return mesh;
}

/** The deformed mesh as OBJ text (three's OBJExporter). */
export function objText(mesh: ExportedMesh): string {
  return new OBJExporter().parse(exportMesh(mesh));
}

/** The deformed mesh as binary glTF (three's GLTFExporter). */
export async function glbBytes(mesh: ExportedMesh): Promise<ArrayBuffer> {
  const result = await new GLTFExporter().parseAsync(exportMesh(mesh), { binary: true });
  return result as ArrayBuffer;
}

/** `canvas` as PNG (drawn just before). */
export function canvasPng(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(t("ffd:view.noPng")))), "image/png"),
  );
}

/** Draws exported frames (FfdView.frameRenderer). */
export interface FrameRenderer {
  draw(context: CanvasRenderingContext2D, scene: FfdScene, time: number): void;
  dispose(): void;
}

/**
 * Frames for "Export animation…": `show` puts the view's picture of `scene` at a time in the
 * stage (its mesh, lattice and lights, the camera as the user left it, at the export's aspect
 * ratio); a second WebGLRenderer at the export size renders it without the gizmo and
 * `hidden` (the explained-vertex marker), and the frame is copied onto the export canvas.
 */
export function frameRenderer(
  stage: ThreeStage,
  hidden: { visible: boolean },
  width: number,
  height: number,
  show: (scene: FfdScene, time: number) => void,
): FrameRenderer {
  const canvas = document.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  const camera = stage.camera.clone();
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
  return {
    draw: (context, scene, time) => {
      show(scene, time);
      const helper = stage.transform.getHelper();
      const shown = [helper.visible, hidden.visible] as const;
      helper.visible = false;
      hidden.visible = false;
      renderer.render(stage.scene, camera);
      [helper.visible, hidden.visible] = shown;
      context.drawImage(canvas, 0, 0, width, height);
    },
    dispose: () => {
      renderer.dispose();
      renderer.forceContextLoss();
    },
  };
}
