import { LatticeAnimation } from "@animlab/core";
import { type Object3D, Vector3 } from "three";
import { t } from "../i18n/index.js";
import type { ThreeStage } from "../view3d/threeStage.js";
import type { FfdViewState } from "./ffdViewState.js";
import type { FfdTestHooks } from "./ffdViewTypes.js";

/**
 * What the FFD view publishes on its canvas for tests and tools: the ffdTestHooks object
 * (whether a split step is out; the shown positions against core's own evaluation) and, after
 * each render or pointer move, data-control-points, data-pointed-vertex, data-direct-drag,
 * data-normals-pending and data-gizmo.
 */

/**
 * The canvas's ffdTestHooks: whether a split step is still out (`pending`), and the shown
 * positions against a synchronous core evaluation of the shown scene at the shown time (a new
 * LatticeAnimation, bind and deform on the main thread), compared bit for bit.
 */
export function ffdTestHooks(
  state: FfdViewState,
  positions: () => Float32Array,
  pending: () => boolean,
): FfdTestHooks {
  return {
    pending,
    compareWithSynchronous: () => {
      const { built, shownScene: scene } = state;
      if (!built || !scene) throw new Error(t("ffd:view.noMesh"));
      const animation = new LatticeAnimation(scene, built.mesh.positions);
      animation.setTime(state.shownTime);
      const binding = animation.ffd.bind(built.mesh.positions);
      const expected = animation.ffd.deform(binding, new Float32Array(built.mesh.positions.length));
      const shownPositions = positions();
      const shown = new Uint32Array(shownPositions.buffer, shownPositions.byteOffset, shownPositions.length);
      const bits = new Uint32Array(expected.buffer);
      const rest = built.mesh.positions;
      let mismatches = 0;
      let firstMismatch: number | null = null;
      let moved = 0;
      for (let v = 0; v < binding.count; v++) {
        const o = 3 * v;
        if (shown[o] !== bits[o] || shown[o + 1] !== bits[o + 1] || shown[o + 2] !== bits[o + 2]) {
          mismatches++;
          firstMismatch ??= v;
        }
        if (expected[o] !== rest[o] || expected[o + 1] !== rest[o + 1] || expected[o + 2] !== rest[o + 2])
          moved++;
      }
      return { vertices: binding.count, mismatches, firstMismatch, moved, time: state.shownTime };
    },
    shownPositions: () => {
      const { built, shownScene: scene } = state;
      if (!built || !scene) throw new Error(t("ffd:view.noMesh"));
      const animation = new LatticeAnimation(scene, built.mesh.positions);
      animation.setTime(state.shownTime);
      const exact = animation.ffd.deform(
        animation.ffd.bind(built.mesh.positions),
        new Float64Array(built.mesh.positions.length),
      );
      return { time: state.shownTime, shown: Array.from(positions()), exact: Array.from(exact) };
    },
  };
}

/**
 * The control points' canvas coordinates (CSS px) in data-control-points; the vertex under the
 * pointer and the last direct-manipulation drag (with its screen positions and the world units
 * per CSS pixel at the vertex's depth) in data-pointed-vertex and data-direct-drag; whether the
 * normals wait for their worker in data-normals-pending. `positions` is read only when a mesh is shown.
 */
export function publishScreenPoints(
  canvas: HTMLCanvasElement,
  stage: ThreeStage,
  spheres: readonly Object3D[],
  positions: () => Float32Array,
  state: FfdViewState,
  normalsWaiting: boolean,
): void {
  const rect = canvas.getBoundingClientRect();
  const v = new Vector3();
  const screen = spheres.map((sphere) => {
    v.copy(sphere.position).project(stage.camera);
    return [Math.round(((v.x + 1) / 2) * rect.width), Math.round(((1 - v.y) / 2) * rect.height)];
  });
  canvas.dataset.controlPoints = JSON.stringify(screen);
  canvas.dataset.normalsPending = String(normalsWaiting);
  const pointed = state.pointedVertex;
  const count = state.built?.binding.count;
  if (pointed === null || count === undefined || pointed >= count) {
    delete canvas.dataset.pointedVertex;
  } else {
    const p = positions();
    v.set(p[3 * pointed]!, p[3 * pointed + 1]!, p[3 * pointed + 2]!).project(stage.camera);
    canvas.dataset.pointedVertex = JSON.stringify({
      vertex: pointed,
      screen: [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height],
    });
  }
  const direct = state.direct;
  if (!direct || count === undefined || direct.vertex >= count) {
    delete canvas.dataset.directDrag;
    return;
  }
  const p = positions();
  const o = 3 * direct.vertex;
  const position: [number, number, number] = [p[o]!, p[o + 1]!, p[o + 2]!];
  const toScreen = (x: number, y: number, z: number) => {
    v.set(x, y, z).project(stage.camera);
    return [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height];
  };
  // World units per CSS pixel at the vertex's depth (for pixel-derived tolerances).
  const depth = v.set(...position).applyMatrix4(stage.camera.matrixWorldInverse).z;
  const worldPerPixel =
    (2 * Math.abs(depth) * Math.tan((stage.camera.fov * Math.PI) / 360)) / Math.max(1, rect.height);
  canvas.dataset.directDrag = JSON.stringify({
    ...direct,
    position,
    screen: toScreen(...position),
    startScreen: toScreen(...direct.start),
    worldPerPixel,
  });
}

/**
 * After a render (data-gizmo): where the gizmo's arrows were drawn and where the point it moves
 * was drawn in the same frame (CSS px from the canvas's top left), what it is on and its mode. The gizmo follows its point
 * while the lattice animates (playback, scrubbing).
 */
export function publishGizmo(canvas: HTMLCanvasElement, stage: ThreeStage): void {
  const gizmo = stage.gizmoPosition();
  const object = stage.transform.object;
  if (!gizmo || !object) {
    delete canvas.dataset.gizmo;
    return;
  }
  const rect = canvas.getBoundingClientRect();
  const toScreen = (v: Vector3) => {
    v.project(stage.camera);
    return [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height];
  };
  canvas.dataset.gizmo = JSON.stringify({
    // The gizmo is on a control point (its flat index) or on the pivot at the centre of the
    // selection or of the lattice box (selectionGestures.ts), in TransformControls' mode.
    ...(object.userData.pivot === true ? { pivot: true } : { index: object.userData.index as number }),
    mode: stage.transform.mode,
    gizmo: toScreen(gizmo),
    point: toScreen(object.getWorldPosition(new Vector3())),
  });
}
