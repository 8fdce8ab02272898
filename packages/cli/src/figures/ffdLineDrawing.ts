import {
  type FfdDrawing,
  type FfdScene,
  ffdDrawing,
  LatticeAnimation,
  meshWireTrails,
  type TriangleMesh,
  type ViewTransform,
} from "@animlab/core";

/**
 * An FFD scene as a line drawing (core's ffdDrawing: the mesh's wire edges, the lattice lines and
 * control points in an orthographic view from the scene's camera), shared by `animlab figures`
 * (Lab 3's before/after pictures and GIF) and `animlab render ffd.json -o x.svg`.
 */
export interface FfdLineModel {
  scene: FfdScene;
  mesh: TriangleMesh;
  wire: Uint32Array[];
  animation: LatticeAnimation;
  /** The control points and deformed vertices at time t (fresh arrays). */
  stateAt(time: number): { controlPoints: Float64Array; positions: Float64Array };
}

/** The mesh bound once to the scene's lattice animation. */
export function ffdLineModel(scene: FfdScene, mesh: TriangleMesh): FfdLineModel {
  const animation = new LatticeAnimation(scene, mesh.positions);
  const binding = animation.ffd.bind(mesh.positions);
  return {
    scene,
    mesh,
    wire: meshWireTrails(mesh.indices, mesh.positions.length / 3),
    animation,
    stateAt(time) {
      animation.setTime(time);
      const positions = animation.ffd.deform(binding, new Float64Array(mesh.positions.length));
      return { controlPoints: Float64Array.from(animation.ffd.controlPoints), positions };
    },
  };
}

/**
 * The line drawing of one state (from {@link FfdLineModel.stateAt}) at the given size, in the
 * scene's camera and lattice colour, on white with a dark wire (the figures' print look); `view`
 * keeps one scale over several pictures (default: fitted to this state). With the scene's
 * `display.showLattice` off, the lattice lines and control points are left out.
 */
export function ffdLinePicture(
  model: FfdLineModel,
  state: { controlPoints: Float64Array; positions: Float64Array },
  size: { width: number; height: number },
  options: { view?: ViewTransform; caption?: string } = {},
): FfdDrawing {
  const { scene } = model;
  const drawing = ffdDrawing({
    divisions: scene.lattice.divisions,
    ...state,
    wire: model.wire,
    camera: scene.display.camera,
    width: size.width,
    height: size.height,
    ...(options.view ? { view: options.view } : {}),
    latticeColor: scene.display.latticeColor,
    ...(options.caption ? { caption: options.caption } : {}),
  });
  if (scene.display.showLattice) return drawing;
  return {
    ...drawing,
    shapes: drawing.shapes.filter(
      (shape) => shape.role !== "control-polygon" && shape.role !== "control-point",
    ),
  };
}
