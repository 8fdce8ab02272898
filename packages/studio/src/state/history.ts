/**
 * Undo/redo over immutable snapshots. Consecutive commits that carry the same merge key (the
 * pointer moves of one drag, the input events of one slider drag) replace the newest snapshot
 * instead of pushing a new one, so each gesture is one undo step. A group ends when
 * {@link History.closeGroup} is called or a commit arrives with another key (or none).
 */
export interface CommitOptions {
  /** Commits with the same key, with no {@link History.closeGroup} between them, merge. */
  mergeKey?: string;
}

export class History<T> {
  private past: T[] = [];
  private future: T[] = [];
  private openKey: string | undefined;
  private current: T;

  constructor(
    initial: T,
    private readonly limit = 200,
  ) {
    this.current = initial;
  }

  get present(): T {
    return this.current;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  commit(next: T, options: CommitOptions = {}): void {
    const merging = options.mergeKey !== undefined && options.mergeKey === this.openKey;
    if (!merging) {
      this.past.push(this.current);
      if (this.past.length > this.limit) this.past.shift();
    }
    this.current = next;
    this.future = [];
    this.openKey = options.mergeKey;
  }

  /** Replaces the present snapshot without an undo step (e.g. the view refitted). */
  replacePresent(next: T): void {
    this.current = next;
  }

  /** A merge group is open: the last commit had a merge key and no closeGroup followed. */
  get groupOpen(): boolean {
    return this.openKey !== undefined;
  }

  closeGroup(): void {
    this.openKey = undefined;
  }

  undo(): boolean {
    const previous = this.past.pop();
    if (previous === undefined) return false;
    this.future.push(this.current);
    this.current = previous;
    this.openKey = undefined;
    return true;
  }

  redo(): boolean {
    const next = this.future.pop();
    if (next === undefined) return false;
    this.past.push(this.current);
    this.current = next;
    this.openKey = undefined;
    return true;
  }
}
