import type { FfdScene } from "../scene/schema.js";
import { ChannelTrack } from "../tracks/channelTrack.js";
import { deformerProgress } from "./deformerInverse.js";
import { applyDeformer } from "./deformers.js";
import { FreeFormDeformation } from "./freeFormDeformation.js";
import { controlIndex, fitLattice, type Lattice } from "./lattice.js";

/**
 * The animated lattice of an FFD scene: control points at time t are
 *   deformers( rest + offsets(t) ),
 * where offsets(t) interpolates the keyframes' control-point offsets (ChannelTrack: linear, or
 * a C1 spline through the states; before the first and after the last key the state is held;
 * no keyframes means no offsets) and each deformer's amount goes from `from` to `to` with a
 * sine ease, (1 - cos(pi t / T)) / 2.
 */
export class LatticeAnimation {
  readonly ffd: FreeFormDeformation;
  readonly lattice: Lattice;
  readonly duration: number;
  private readonly scene: FfdScene;
  private readonly track: ChannelTrack | null;
  private readonly state: Float64Array;
  private readonly work: Float64Array;
  private readonly work2: Float64Array;

  constructor(scene: FfdScene, positions: ArrayLike<number>) {
    this.scene = scene;
    const { lattice: spec } = scene;
    const [l, m, n] = spec.divisions;
    this.lattice = spec.frame
      ? { ...spec.frame, l, m, n }
      : fitLattice(positions, [l, m, n], spec.fit?.margin ?? 0.05);
    this.ffd = new FreeFormDeformation(this.lattice, {
      basis: spec.basis,
      outside: spec.outside,
      falloff: spec.falloff,
    });
    this.duration = scene.animation.duration;
    const size = this.ffd.controlPoints.length;
    const keys = scene.animation.keyframes;
    if (keys.length === 0) this.track = null;
    else {
      const states = keys.map((key) => {
        const offsets = new Float64Array(size);
        for (const move of key.moves) {
          const c = controlIndex(this.lattice, move.point[0], move.point[1], move.point[2]) * 3;
          for (let a = 0; a < 3; a++) offsets[c + a] = offsets[c + a]! + move.offset[a]!;
        }
        return offsets;
      });
      const times = keys.map((k) => k.time);
      this.track =
        keys.length === 1
          ? new ChannelTrack([times[0]!, times[0]! + 1], [states[0]!, states[0]!], false)
          : new ChannelTrack(times, states, scene.animation.timing === "smooth");
    }
    this.state = new Float64Array(size);
    this.work = new Float64Array(size);
    this.work2 = new Float64Array(size);
  }

  /** Sets the FFD's control points to their state at time t (seconds). */
  setTime(time: number): Float64Array {
    const rest = this.ffd.restControlPoints;
    if (this.track) this.track.valueAt(time, this.state);
    else this.state.fill(0);
    for (let c = 0; c < rest.length; c++) this.work[c] = rest[c]! + this.state[c]!;
    const ease = deformerProgress(this.duration, time);
    let current = this.work;
    let spare = this.work2;
    for (const deformer of this.scene.animation.deformers) {
      applyDeformer(
        this.lattice,
        {
          type: deformer.type,
          axis: deformer.axis,
          amount: deformer.from + (deformer.to - deformer.from) * ease,
        },
        current,
        spare,
      );
      [current, spare] = [spare, current];
    }
    this.ffd.setControlPoints(current);
    return this.ffd.controlPoints;
  }
}
