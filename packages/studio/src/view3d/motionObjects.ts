import {
  ARC_LENGTH_MARKER_COLOR,
  type MotionSample,
  type MotionScene,
  OBJECT_COLOR,
  type SceneMotion,
  UNIFORM_MARKER_COLOR,
  uniformParameterPositions,
} from "@animlab/core";
import {
  BoxGeometry,
  ConeGeometry,
  Group,
  InstancedMesh,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  Object3D,
  SphereGeometry,
  Vector3,
} from "three";
import { disposeTree } from "./dispose.js";

const COCKPIT_COLOR = "#cfe3f2";

/**
 * The object's model in its own frame: nose along +x (the tangent), up along +y (the normal),
 * +z to its side (the binormal), length 1, centred on the origin, as core's 2D outlines are.
 */
function buildModel(model: "car" | "arrow"): Group {
  const group = new Group();
  const body = new MeshStandardMaterial({ color: OBJECT_COLOR, roughness: 0.5, metalness: 0.1 });
  const glass = new MeshStandardMaterial({ color: COCKPIT_COLOR, roughness: 0.2 });
  if (model === "car") {
    const chassis = new Mesh(new BoxGeometry(1, 0.22, 0.5), body);
    chassis.position.y = 0.11;
    const cabin = new Mesh(new BoxGeometry(0.45, 0.18, 0.42), glass);
    cabin.position.set(-0.02, 0.31, 0);
    group.add(chassis, cabin);
  } else {
    // A dart: a cone along +x, swept wings along z and a fin along +y, so roll is visible.
    const nose = new Mesh(new ConeGeometry(0.12, 1, 20), body);
    nose.rotation.z = -Math.PI / 2;
    const wings = new Mesh(new BoxGeometry(0.32, 0.03, 0.9), body);
    wings.position.x = -0.18;
    const fin = new Mesh(new BoxGeometry(0.22, 0.28, 0.03), glass);
    fin.position.set(-0.36, 0.14, 0);
    group.add(nose, wings, fin);
  }
  return group;
}

/**
 * three.js objects of a motion scene for the 3D view: the moving object, posed by core's frame
 * (tangent, normal, binormal) at the current time, and the markers, small spheres at the
 * object's positions at equal time steps (arc length) and, for comparison, at equal steps of
 * u (core's uniformParameterPositions).
 */
export class MotionObjects {
  readonly group = new Group();
  private object: Group | null = null;
  private model: string | null = null;
  private markers = new Group();
  private readonly basis = new Matrix4();
  private readonly axes = [new Vector3(), new Vector3(), new Vector3()] as const;

  constructor() {
    this.group.name = "motion";
    this.group.add(this.markers);
  }

  /** Rebuilds the markers and sizes the object (after every change of the scene). */
  setScene(scene: MotionScene, built: SceneMotion, radius: number): void {
    const { model, size } = scene.motion.object;
    if (model !== this.model) {
      if (this.object) {
        this.group.remove(this.object);
        disposeTree(this.object);
      }
      this.object = buildModel(model);
      this.object.name = "moving-object";
      this.group.add(this.object);
      this.model = model;
    }
    // The same default as the 2D drawing: 6% of the control points' extent (2 × radius).
    this.object?.scale.setScalar(size > 0 ? size : 0.12 * radius);

    this.group.remove(this.markers);
    disposeTree(this.markers);
    this.markers = new Group();
    this.markers.name = "markers";
    const { display } = scene;
    const count = display.markerCount;
    if (display.showArcLengthMarkers) {
      const positions: number[][] = [];
      for (let i = 0; i < count; i++)
        positions.push(built.motion.sampleAt((i / (count - 1)) * built.motion.duration).position);
      this.markers.add(spheres(positions, radius * 0.022, ARC_LENGTH_MARKER_COLOR, "arc-length-markers"));
    }
    if (display.showUniformMarkers) {
      const positions = uniformParameterPositions(built.curve, count);
      this.markers.add(spheres(positions, radius * 0.034, UNIFORM_MARKER_COLOR, "uniform-markers", 0.55));
    }
    this.group.add(this.markers);
  }

  /** Poses the object at a sample of core's motion. */
  place(sample: MotionSample): void {
    const object = this.object;
    if (!object || !sample.normal || !sample.binormal) return;
    const [x, y, z] = this.axes;
    x.fromArray(sample.tangent);
    y.fromArray(sample.normal);
    z.fromArray(sample.binormal);
    this.basis.makeBasis(x, y, z);
    object.quaternion.setFromRotationMatrix(this.basis);
    object.position.fromArray(sample.position);
  }

  dispose(): void {
    disposeTree(this.group);
  }
}

function spheres(
  positions: number[][],
  radius: number,
  color: string,
  name: string,
  opacity = 1,
): InstancedMesh {
  const material = new MeshStandardMaterial({ color, roughness: 0.6, transparent: opacity < 1, opacity });
  const mesh = new InstancedMesh(new SphereGeometry(1, 12, 8), material, positions.length);
  const dummy = new Object3D();
  positions.forEach((p, i) => {
    dummy.position.set(p[0]!, p[1]!, p[2]!);
    dummy.scale.setScalar(radius);
    dummy.updateMatrix();
    mesh.setMatrixAt(i, dummy.matrix);
  });
  mesh.name = name;
  return mesh;
}
