/**
 * The FFD lab's selection of control points (issue 14: the selection state lives in
 * studio/state/): flat control-point indices in the order they were picked, the last one the
 * primary (the gizmo's point, the studio's Delete/Escape target). The rules of a click, a
 * shift-click and a box are pure functions, so tests and the view share them.
 */
export class FfdSelection {
  private list: number[] = [];

  /** The selected indices, in the order they were picked. */
  get indices(): readonly number[] {
    return this.list;
  }

  /** The last picked point, or null when nothing is selected. */
  get primary(): number | null {
    return this.list.at(-1) ?? null;
  }

  get size(): number {
    return this.list.length;
  }

  has(index: number): boolean {
    return this.list.includes(index);
  }

  /** Replaces the selection (duplicates dropped, order kept). */
  set(indices: readonly number[]): void {
    this.list = [...new Set(indices)];
  }
}

/**
 * The selection after a click on control point `index` (null: off the points): the point alone;
 * with Shift, the selection with the point added or removed (off the points: unchanged).
 */
export function clickedSelection(
  selection: readonly number[],
  index: number | null,
  shift: boolean,
): number[] {
  if (index === null) return shift ? [...selection] : [];
  if (shift) return selection.includes(index) ? selection.filter((i) => i !== index) : [...selection, index];
  return [index];
}

/** A rectangle on the canvas (CSS px from its top left), corners in any order. */
export interface ScreenBox {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/**
 * The selection after a box drag: the points whose screen position (`screen[i]`, CSS px; null
 * for a hidden point) lies inside `box` (edges included), in index order; with `additive`
 * (Shift) they are added to `selection` (the points already selected keep their order, so the
 * primary point becomes the last new one when there is one).
 */
export function boxSelection(
  selection: readonly number[],
  screen: readonly (readonly [number, number] | null)[],
  box: ScreenBox,
  additive: boolean,
): number[] {
  const left = Math.min(box.x0, box.x1);
  const right = Math.max(box.x0, box.x1);
  const top = Math.min(box.y0, box.y1);
  const bottom = Math.max(box.y0, box.y1);
  const inside: number[] = [];
  screen.forEach((p, index) => {
    if (p && p[0] >= left && p[0] <= right && p[1] >= top && p[1] <= bottom) inside.push(index);
  });
  if (!additive) return inside;
  return [...selection, ...inside.filter((i) => !selection.includes(i))];
}
