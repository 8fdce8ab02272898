import { ChannelTrack } from "../tracks/channelTrack.js";
import { deformerAmountAt, sharedEase } from "./deformerAmount.js";
import { applyDeformer, type DeformerSpec } from "./deformers.js";
import type { FfdAnimationSpec } from "./ffdAnimationSpec.js";
import { FreeFormDeformation } from "./freeFormDeformation.js";
import { controlIndex, fitLattice, type Lattice } from "./lattice.js";

/**
 * The animated lattice of an FFD scene: control points at time t are
 *   deformers( rest + offsets(t) ),
 * where offsets(t) interpolates the keyframes' control-point offsets (ChannelTrack: linear, or
 * a C1 spline through the states; before the first and after the last key the state is held;
 * no keyframes means no offsets) and each deformer's amount follows its keys or goes from `from`
 * to `to` with a sine ease, (1 - cos(pi t / T)) / 2 (deformerAmountAt).
 *
 * Per-key ease: a keyframe's `ease` shapes the interval that starts at it (CSS's convention for
 * a keyframe's timing function): at t in [t_k, t_(k+1)) with x = (t - t_k) / (t_(k+1) - t_k), the
 * state is the track's at t_k + ease_k(x) (t_(k+1) - t_k), so the timing (linear or the C1
 * spline) still decides the path between the states and the ease when they are passed. Every
 * ease keeps 0 at 0 and 1 at 1, so each key is reproduced exactly at its time.
 *
 * The options are plain FFD types (FfdAnimationSpec); a scene file's FfdScene is one.
 */
export class LatticeAnimation {
  readonly ffd: FreeFormDeformation;
  readonly lattice: Lattice;
  readonly duration: number;
  private readonly spec: FfdAnimationSpec;
  private readonly track: ChannelTrack | null;
  /** The ease of each key interval (null: linear in time), for the keyframes' track. */
  private readonly eases: (((x: number) => number) | null)[];
  /** The deformers' specs at the current time (amounts rewritten by setTime, no allocation). */
  private readonly deformerSpecs: DeformerSpec[];
  private readonly state: Float64Array;
  private readonly work: Float64Array;
  private readonly work2: Float64Array;

  constructor(scene: FfdAnimationSpec, positions: ArrayLike<number>) {
    this.spec = scene;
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
    this.eases = keys
      .slice(0, -1)
      .map((key) => (key.ease === undefined || key.ease === "linear" ? null : sharedEase(key.ease)));
    this.deformerSpecs = scene.animation.deformers.map((d) => ({ type: d.type, axis: d.axis, amount: 0 }));
    this.state = new Float64Array(size);
    this.work = new Float64Array(size);
    this.work2 = new Float64Array(size);
  }

  /** Sets the FFD's control points to their state at time t (seconds). */
  setTime(time: number): Float64Array {
    const rest = this.ffd.restControlPoints;
    const track = this.track;
    if (track) track.valueAt(this.easedTime(track, time), this.state);
    else this.state.fill(0);
    for (let c = 0; c < rest.length; c++) this.work[c] = rest[c]! + this.state[c]!;
    let current = this.work;
    let spare = this.work2;
    const { deformers } = this.spec.animation;
    for (let d = 0; d < deformers.length; d++) {
      const spec = this.deformerSpecs[d]!;
      spec.amount = deformerAmountAt(deformers[d]!, this.duration, time);
      applyDeformer(this.lattice, spec, current, spare);
      [current, spare] = [spare, current];
    }
    this.ffd.setControlPoints(current);
    return this.ffd.controlPoints;
  }

  /** The time the keyframes' track is read at: t_k + ease_k(x) (t_(k+1) - t_k) inside an eased interval. */
  private easedTime(track: ChannelTrack, time: number): number {
    if (this.eases.length === 0) return time;
    const { key, x } = track.locate(time);
    const ease = this.eases[key];
    if (!ease || x <= 0 || x >= 1) return time;
    const t0 = track.times[key]!;
    return t0 + ease(x) * (track.times[key + 1]! - t0);
  }
}
