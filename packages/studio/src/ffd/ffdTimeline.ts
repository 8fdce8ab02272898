import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";
import type { FfdPanelActions } from "./ffdSettingsPanel.js";
import { type KeyMark, type KeyMarkActions, KeyMarks } from "./keyMarks.js";

/**
 * Play / pause and a time slider over the FFD scene's lattice animation, with the time and the
 * frame (styled as the Motion lab's timeline: .play-button, .scrubber, .time-readout), and the
 * keys' marks over the slider (keyMarks.ts: drag one to retime its key).
 */
export class FfdTimeline {
  readonly element: HTMLElement;
  private readonly play: HTMLButtonElement;
  private readonly slider: HTMLInputElement;
  private readonly readout = el("span", { testId: "ffd-time-readout", className: "time-display" });
  private readonly frame = el("span", { testId: "ffd-frame-readout", className: "frame-display" });

  private readonly marks: KeyMarks;

  constructor(actions: Pick<FfdPanelActions, "togglePlay" | "seek"> & KeyMarkActions) {
    this.play = el("button", {
      className: "button play-button",
      testId: "ffd-play",
      text: t("ffd:timeline.play"),
      attrs: { type: "button", title: t("ffd:timeline.playTitle") },
    });
    this.play.addEventListener("click", () => actions.togglePlay());
    this.slider = el("input", {
      testId: "ffd-time",
      className: "scrubber",
      attrs: { type: "range", min: "0", max: "1", step: "any", "aria-label": t("ffd:timeline.time") },
    });
    this.slider.addEventListener("input", () => actions.seek(Number(this.slider.value)));
    this.marks = new KeyMarks(actions);
    this.element = el(
      "div",
      {
        className: "timeline ffd-timeline",
        testId: "ffd-timeline",
        attrs: { role: "group", "aria-label": t("ffd:timeline.label") },
      },
      [
        this.play,
        el("div", { className: "ffd-scrub" }, [this.slider, this.marks.element]),
        el("div", { className: "time-readout" }, [this.readout, this.frame]),
      ],
    );
  }

  update(
    time: number,
    duration: number,
    playing: boolean,
    fps: number,
    marks: readonly KeyMark[] = [],
  ): void {
    this.marks.update(marks, duration);
    this.play.textContent = t(playing ? "ffd:timeline.pause" : "ffd:timeline.play");
    this.play.setAttribute("aria-pressed", String(playing));
    this.slider.max = String(duration);
    if (document.activeElement !== this.slider || playing) this.slider.value = String(time);
    const seconds = { time: formatFixed(time, 2), duration: formatFixed(duration, 2) };
    this.slider.setAttribute("aria-valuetext", t("ffd:timeline.valueText", seconds));
    this.readout.textContent = t("ffd:timeline.readout", seconds);
    this.frame.textContent = t("ffd:timeline.frame", {
      frame: Math.round(time * fps),
      frames: Math.round(duration * fps),
    });
  }
}
