/**
 * The two 3D vector products core's math needs (ground floor: used by the FFD lattice's local
 * frame, the motion's object frame and anything else in 3D). Plain functions over any array-like
 * of at least three numbers; they allocate their result (call them per object, not per vertex).
 */

/** a × b = (a_y b_z − a_z b_y, a_z b_x − a_x b_z, a_x b_y − a_y b_x). */
export function cross3(a: ArrayLike<number>, b: ArrayLike<number>): [number, number, number] {
  return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
}

/** a · b = a_x b_x + a_y b_y + a_z b_z. */
export function dot3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
}
