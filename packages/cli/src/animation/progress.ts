import { estimateSecondsLeft } from "@animlab/core/animation";
import cliProgress from "cli-progress";
import { t } from "../i18n/index.js";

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
      // cli-progress's own {placeholders} pass through i18next untouched (single braces).
      format: t("messages:render.progressBar", { label }),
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

/**
 * The time left in words, as core's describeTimeLeft words it in English ("about 3 s left",
 * "about 2 min 5 s left", "less than 1 s left"), in the CLI's language; "" when unknown.
 */
function timeLeft(seconds: number | null): string {
  if (seconds === null || !Number.isFinite(seconds)) return "";
  if (seconds < 1) return t("messages:render.lessThanSecond");
  const whole = Math.round(seconds);
  if (whole < 60) return t("messages:render.aboutSeconds", { seconds: whole });
  const minutes = Math.floor(whole / 60);
  const rest = whole % 60;
  return rest === 0
    ? t("messages:render.aboutMinutes", { minutes })
    : t("messages:render.aboutMinutesSeconds", { minutes, seconds: rest });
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
      const left = timeLeft(estimateSecondsLeft(done, total, (performance.now() - started) / 1000));
      const line = t("messages:render.progressLine", { label, done, total, percent });
      writeError(`${done < total && left ? t("messages:render.progressLeft", { line, left }) : line}\n`);
    },
    stop() {},
  };
}
