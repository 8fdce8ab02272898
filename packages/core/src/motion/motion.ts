import { ArcLengthParameterization, type InversionMode } from "../arclength/arcLengthParameterization.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { AnimlabInputError, requireNumberInRange } from "../errors.js";
import { rotateAbout, rotationMinimizingNormals } from "../frames/rotationMinimizingFrames.js";
import { cross3 } from "../geometry/vec3.js";
import type { DistanceTimeFunction } from "../timing/distanceTime.js";
import type { LengthTimeFunction } from "../timing/keyedLengthTime.js";

/** Standard gravity in scene units per second squared, for banking (tan(bank) = v^2 kappa / g). */
export const STANDARD_GRAVITY = 9.81;

/**
 * Options of a Motion: how long it takes, the distance-time profile, the stretch of path it covers,
 * and the arc-length inversion and 3D orientation it uses.
 */
export interface MotionOptions {
  /** Duration of the motion in seconds (> 0). */
  duration: number;
  /**
   * The distance-time function (normalised), e.g. accelerateCruiseDecelerate(0.2, 0.8);
   * required unless `track` is given.
   */
  profile?: DistanceTimeFunction;
  /**
   * Timing in real units (seconds → arc length), e.g. keys tied to places on the path
   * (KeyedLengthTime): when given, it replaces `profile`, `fromLength` and `toLength` (the
   * motion then runs from track(0) to track(duration), and its heading follows the track's
   * direction).
   */
  track?: LengthTimeFunction;
  /** Arc length where the motion starts and ends; default the whole path, 0 to L. */
  fromLength?: number;
  /**
   * Arc length where the motion ends; default L, the path's length (may be less than fromLength:
   * the motion then runs backwards).
   */
  toLength?: number;
  /** Inversion of the arc length for each frame; default `table` (real-time, C1 speed). */
  inversion?: InversionMode;
  /** 3D orientation: `rmf` rotation-minimizing frames started from `up`, or `up` (stay upright). */
  orientation?: "rmf" | "up";
  /** The up direction of 3D objects; default +y. */
  up?: readonly [number, number, number];
  /** Banking strength in [0, 1]: roll into turns by atan(banking * v^2 kappa / g). */
  banking?: number;
}

/** How far along the path the object is, and how fast it goes, at one instant. */
export interface MotionKinematics {
  time: number;
  /** Arc length from the path's start. */
  s: number;
  /** Speed along the path (length units per second) and its rate of change. */
  speed: number;
  acceleration: number;
}

/** Where the moving object is at one instant. */
export interface MotionSample extends MotionKinematics {
  segment: number;
  u: number;
  position: number[];
  /** Unit tangent (direction of travel along the path). */
  tangent: number[];
  /** 2D: heading angle of the tangent, radians from +x counter-clockwise. */
  heading?: number;
  /** 3D: the object's up (normal) and lateral (binormal = tangent x normal) axes. */
  normal?: number[];
  binormal?: number[];
  /** 3D: roll from banking, radians about the tangent. */
  bank?: number;
}

const FRAME_TABLE_MIN = 256;
const FRAME_TABLE_MAX = 8192;

/**
 * An object moving along a path curve Q at a speed the user controls (the course's lab 4):
 * at time t the distance is s(t) = from + D * profile(t / duration) with D = to - from, the
 * curve parameter is A^-1(s) and the position Q(A^-1(s)) (Parent, section 3.2). The speed is
 * D / duration * profile'(t / duration) exactly, not a finite difference of positions.
 */
export class Motion {
  readonly curve: PiecewiseCubic;
  readonly arc: ArcLengthParameterization;
  readonly duration: number;
  readonly fromLength: number;
  readonly toLength: number;
  readonly inversion: InversionMode;
  private readonly profile: DistanceTimeFunction;
  /** The real-unit timing, when the motion has one (MotionOptions.track). */
  readonly track: LengthTimeFunction | undefined;
  private readonly banking: number;
  private readonly up: readonly [number, number, number];
  private readonly orientation: "rmf" | "up";
  // 3D frame table at equal arc length: s and the rotation-minimizing normals.
  private frameS: Float64Array = new Float64Array(0);
  private frameNormals: Float64Array = new Float64Array(0);

  constructor(curve: PiecewiseCubic, options: MotionOptions, arc?: ArcLengthParameterization) {
    this.curve = curve;
    this.arc = arc ?? new ArcLengthParameterization(curve);
    const L = this.arc.totalLength;
    this.duration = options.duration;
    if (typeof this.duration !== "number" || !(this.duration > 0) || !Number.isFinite(this.duration)) {
      throw new AnimlabInputError("duration", options.duration, "a positive number of seconds");
    }
    this.track = options.track;
    const track = this.track;
    this.fromLength = track
      ? clampLength(track.distance(0), L)
      : requireNumberInRange("fromLength", options.fromLength ?? 0, 0, L);
    this.toLength = track
      ? clampLength(track.distance(this.duration), L)
      : requireNumberInRange("toLength", options.toLength ?? L, 0, L);
    this.inversion = options.inversion ?? "table";
    if (!track && !options.profile)
      throw new AnimlabInputError("profile", options.profile, "a distance-time function (or a track)");
    this.profile = track ? normalisedTrack(track, this.duration, L) : options.profile!;
    this.banking = requireNumberInRange("banking", options.banking ?? 0, 0, 1);
    this.orientation = options.orientation ?? "rmf";
    this.up = options.up ?? [0, 1, 0];
    if (curve.dim === 3) this.buildFrameTable();
  }

  /**
   * Distance, speed and acceleration at time t (clamped to [0, duration]), in real units, from
   * the normalised profile f over D = to − from: s = from + D f(t/T) (clamped to [0, L]; exactly
   * `to` at t = T), v = D f′(t/T) / T, a = D f″(t/T) / T². No arc-length inversion: what the
   * s(t), v(t), a(t) plots need.
   */
  kinematicsAt(time: number): MotionKinematics {
    const t = time <= 0 ? 0 : time >= this.duration ? this.duration : time;
    const track = this.track;
    if (track) {
      return {
        time: t,
        s: clampLength(track.distance(t), this.arc.totalLength),
        speed: track.velocity(t),
        acceleration: track.acceleration(t),
      };
    }
    const x = t / this.duration;
    const span = this.toLength - this.fromLength;
    // At the end time the distance is exactly `to`, whatever rounding the profile has.
    const s =
      x === 1
        ? this.toLength
        : clampLength(this.fromLength + span * this.profile.distance(x), this.arc.totalLength);
    const speed = (span / this.duration) * this.profile.velocity(x);
    const acceleration = (span / (this.duration * this.duration)) * this.profile.acceleration(x);
    return { time: t, s, speed, acceleration };
  }

  /**
   * The motion's timing as a normalised distance-time function, s/L against t/T for a track
   * (what a graph of the whole path's 0..1 against 0..1 shows), the profile otherwise.
   */
  get normalisedProfile(): DistanceTimeFunction {
    return this.profile;
  }

  /** The object at time t (clamped to [0, duration]). */
  sampleAt(time: number): MotionSample {
    const { time: t, s, speed, acceleration } = this.kinematicsAt(time);
    const span = this.toLength - this.fromLength;
    const location = this.arc.parameterAtLength(s, { segment: 0, u: 0 }, this.inversion);
    const { dim } = this.curve;
    const position = Array.from(this.curve.pointAt(location.segment, location.u, new Float64Array(dim)));
    const tangent = Array.from(this.curve.unitTangentAt(location.segment, location.u, new Float64Array(dim)));
    const sample: MotionSample = {
      time: t,
      s,
      segment: location.segment,
      u: location.u,
      position,
      tangent,
      speed,
      acceleration,
    };
    const backwards = this.track ? this.track.direction(t) < 0 : span < 0;
    if (backwards) for (let k = 0; k < dim; k++) tangent[k] = -tangent[k]!;
    if (dim === 2) {
      sample.heading = Math.atan2(tangent[1]!, tangent[0]!);
    } else {
      const normal = this.normalAt(s, tangent);
      let bank = 0;
      if (this.banking > 0) {
        // Lateral curvature: kappa = dT/ds = (Q'' - (Q'' . T) T) / |Q'|^2, projected on b = T x n.
        const d1 = this.curve.derivativeAt(location.segment, location.u, new Float64Array(3));
        const d2 = this.curve.secondDerivativeAt(location.segment, location.u, new Float64Array(3));
        const speedU2 = d1[0]! * d1[0]! + d1[1]! * d1[1]! + d1[2]! * d1[2]!;
        if (speedU2 > 0) {
          const along = d2[0]! * tangent[0]! + d2[1]! * tangent[1]! + d2[2]! * tangent[2]!;
          const b = cross3(tangent, normal);
          let lateral = 0;
          for (let k = 0; k < 3; k++) lateral += ((d2[k]! - along * tangent[k]!) / speedU2) * b[k]!;
          bank = Math.atan((this.banking * speed * speed * lateral) / STANDARD_GRAVITY);
          // A speed so small that the lateral curvature overflows (0 * infinity): no roll.
          if (!Number.isFinite(bank)) bank = 0;
          const rolled = new Float64Array(normal);
          rotateAbout(rolled, 0, tangent, 0, bank);
          for (let k = 0; k < 3; k++) normal[k] = rolled[k]!;
        }
      }
      sample.normal = normal;
      sample.binormal = cross3(tangent, normal);
      sample.bank = bank;
    }
    return sample;
  }

  /** Samples at every frame time (see animation frame timing). */
  sampleFrames(times: ArrayLike<number>): MotionSample[] {
    const out: MotionSample[] = [];
    for (let i = 0; i < times.length; i++) out.push(this.sampleAt(times[i]!));
    return out;
  }

  /** The unit normal at arc length s: the frame table interpolated and made perpendicular to t. */
  private normalAt(s: number, tangent: number[]): number[] {
    const normal = this.tableNormalAt(s, tangent);
    if (normal.every(Number.isFinite)) return normal;
    // A path that is a single point has no tangent and no frame: the up vector (or any
    // vector perpendicular to what tangent there is) stands in, by convention.
    return perpendicularPart(this.up, tangent) ?? perpendicularPart([1, 0, 0], tangent) ?? [0, 1, 0];
  }

  private tableNormalAt(s: number, tangent: number[]): number[] {
    if (this.orientation === "up") {
      const n = perpendicularPart(this.up, tangent);
      if (n) return n;
    }
    const table = this.frameS;
    let lo = 0;
    let hi = table.length - 2;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (table[mid]! <= s) lo = mid;
      else hi = mid - 1;
    }
    const span = table[lo + 1]! - table[lo]!;
    const w = span > 0 ? (s - table[lo]!) / span : 0;
    const blended = [0, 1, 2].map(
      (k) => (1 - w) * this.frameNormals[lo * 3 + k]! + w * this.frameNormals[(lo + 1) * 3 + k]!,
    );
    return (
      perpendicularPart(blended, tangent) ?? [
        this.frameNormals[lo * 3]!,
        this.frameNormals[lo * 3 + 1]!,
        this.frameNormals[lo * 3 + 2]!,
      ]
    );
  }

  private buildFrameTable(): void {
    const L = this.arc.totalLength;
    const count = Math.min(FRAME_TABLE_MAX, Math.max(FRAME_TABLE_MIN, 64 * this.curve.segmentCount)) + 1;
    const points = new Float64Array(count * 3);
    const tangents = new Float64Array(count * 3);
    const fractions = new Float64Array(count);
    this.frameS = new Float64Array(count);
    const location = { segment: 0, u: 0 };
    const p = new Float64Array(3);
    const t = new Float64Array(3);
    for (let i = 0; i < count; i++) {
      const s = i === count - 1 ? L : (i / (count - 1)) * L;
      this.frameS[i] = s;
      fractions[i] = i / (count - 1);
      this.arc.parameterAtLength(s, location, "table");
      this.curve.pointAt(location.segment, location.u, p);
      this.curve.unitTangentAt(location.segment, location.u, t);
      points.set(p, i * 3);
      tangents.set(t, i * 3);
    }
    const first = [tangents[0]!, tangents[1]!, tangents[2]!];
    const initial = perpendicularPart(this.up, first) ?? perpendicularPart([1, 0, 0], first) ?? [0, 0, 1];
    this.frameNormals = rotationMinimizingNormals(points, tangents, initial, this.curve.closed, fractions);
  }
}

/**
 * A real-unit track seen as a normalised profile over the whole path: f(x) = S(xT)/L,
 * f'(x) = S'(xT) T/L, f''(x) = S''(xT) T²/L (for graphs; the motion itself uses the track).
 */
function normalisedTrack(track: LengthTimeFunction, T: number, L: number): DistanceTimeFunction {
  const scale = L > 0 ? 1 / L : 0;
  return {
    distance: (x) => track.distance(x * T) * scale,
    velocity: (x) => track.velocity(x * T) * T * scale,
    acceleration: (x) => track.acceleration(x * T) * T * T * scale,
  };
}

function clampLength(s: number, L: number): number {
  return s < 0 ? 0 : s > L ? L : s;
}

/** v - (v . t) t normalised, or undefined when v is (nearly) parallel to t. */
function perpendicularPart(v: ArrayLike<number>, t: ArrayLike<number>): number[] | undefined {
  const d = v[0]! * t[0]! + v[1]! * t[1]! + v[2]! * t[2]!;
  const x = v[0]! - d * t[0]!;
  const y = v[1]! - d * t[1]!;
  const z = v[2]! - d * t[2]!;
  const length = Math.hypot(x, y, z);
  if (!(length > 1e-6 * Math.hypot(v[0]!, v[1]!, v[2]!))) return undefined;
  return [x / length, y / length, z / length];
}
