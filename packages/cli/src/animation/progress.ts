import { describeTimeLeft, estimateSecondsLeft } from "@animlab/core/animation";
import cliProgress from "cli-progress";

/** Reports rendering progress: frames done of the total, with an estimate of the time left. */
export interface ProgressReporter {
  start(total: number): void;
  update(done: number): void;
  stop(): void;
}

export type ProgressMode = "bar" | "lines" | "quiet";

/** A bar with ETA on a terminal, one line per tenth of the work otherwise, or nothing. */
export function progressMode(quiet: boolean, stderrIsTty: boolean): ProgressMode {
  if (quiet) return "quiet";
  return stderrIsTty ? "bar" : "lines";
}

export function progressReporter(
  mode: ProgressMode,
  writeError: (text: string) => void,
  label: string,
): ProgressReporter {
  switch (mode) {
    case "quiet":
      return { start() {}, update() {}, stop() {} };
    case "bar":
      return barReporter(label);
    case "lines":
      return lineReporter(writeError, label);
  }
}

/** cli-progress on stderr (a TTY); cleared when done, so the final "wrote …" line stays alone. */
function barReporter(label: string): ProgressReporter {
  const bar = new cliProgress.SingleBar(
    {
      stream: process.stderr,
      format: `${label} {bar} {value}/{total} frames | {percentage}% | ETA {eta_formatted}`,
      hideCursor: true,
      clearOnComplete: true,
      etaBuffer: 20,
    },
    cliProgress.Presets.shades_classic,
  );
  return {
    start: (total) => bar.start(total, 0),
    update: (done) => bar.update(done),
    stop: () => bar.stop(),
  };
}

/** "rendering sweep.gif: 8/73 frames (10%), about 3 s left", at each tenth and at the end. */
function lineReporter(writeError: (text: string) => void, label: string): ProgressReporter {
  let total = 0;
  let started = 0;
  let nextTenth = 1;
  return {
    start(count) {
      total = count;
      started = performance.now();
      nextTenth = 1;
    },
    update(done) {
      if (total === 0 || done * 10 < nextTenth * total) return;
      while (nextTenth * total <= done * 10) nextTenth += 1;
      const percent = Math.floor((100 * done) / total);
      const left = describeTimeLeft(estimateSecondsLeft(done, total, (performance.now() - started) / 1000));
      writeError(
        `${label}: ${done}/${total} frames (${percent}%)${done < total && left ? `, ${left}` : ""}\n`,
      );
    },
    stop() {},
  };
}
