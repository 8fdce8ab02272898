/**
 * Time-left estimates for export progress (the studio's progress bar, the CLI's progress
 * lines): the mean time per frame so far times the frames still to do.
 */

/** Seconds left after `done` of `total` frames took `elapsedSeconds`; null before the first frame. */
export function estimateSecondsLeft(done: number, total: number, elapsedSeconds: number): number | null {
  if (!(done > 0) || !(elapsedSeconds >= 0)) return null;
  return Math.max(0, ((total - done) * elapsedSeconds) / done);
}

/** "about 3 s left", "about 2 min 5 s left", "less than 1 s left"; "" for an unknown estimate. */
export function describeTimeLeft(seconds: number | null): string {
  if (seconds === null || !Number.isFinite(seconds)) return "";
  if (seconds < 1) return "less than 1 s left";
  const whole = Math.round(seconds);
  if (whole < 60) return `about ${whole} s left`;
  const minutes = Math.floor(whole / 60);
  const rest = whole % 60;
  return rest === 0 ? `about ${minutes} min left` : `about ${minutes} min ${rest} s left`;
}
