import { t } from "../i18n/index.js";
import type { PlaybackClock } from "../state/playbackClock.js";
import { el, uniqueId } from "../ui/dom.js";
import { formatFixed } from "../ui/format.js";

/**
 * The timeline under the view: Play / Pause, a scrubber over [0, duration] (arrow keys step one
 * frame, Shift+arrow one second, Home / End jump to the ends), the current time and frame, and
 * a Loop toggle.
 */
export class Timeline {
  readonly element: HTMLElement;
  private readonly play: HTMLButtonElement;
  private readonly scrubber: HTMLInputElement;
  private readonly time: HTMLOutputElement;
  private readonly frame: HTMLElement;
  private readonly loop: HTMLInputElement;
  /** Marks of the timing keys under the scrubber (motion/timingKeysPanel.ts's keys). */
  private readonly marks: HTMLElement;
  private keyTimes: readonly number[] = [];

  constructor(
    private readonly clock: PlaybackClock,
    private readonly fps: () => number,
  ) {
    this.play = el("button", {
      className: "button play-button",
      testId: "play",
      attrs: { type: "button", title: t("motion:timeline.playTitle") },
    });
    this.play.addEventListener("click", () => clock.toggle());

    const scrubberId = uniqueId("scrubber");
    this.scrubber = el("input", {
      className: "scrubber",
      testId: "scrubber",
      attrs: {
        type: "range",
        id: scrubberId,
        min: "0",
        max: "1",
        step: "any",
        value: "0",
        "aria-label": t("motion:timeline.timeLabel"),
      },
    });
    this.scrubber.addEventListener("input", () => clock.seek(this.scrubber.valueAsNumber));
    this.scrubber.addEventListener("keydown", (event) => this.onKey(event));

    this.time = el("output", {
      className: "time-display",
      testId: "time-display",
      attrs: { for: scrubberId },
    });
    this.frame = el("span", { className: "frame-display", testId: "frame-display" });

    const loopId = uniqueId("loop");
    this.loop = el("input", { testId: "loop", attrs: { type: "checkbox", id: loopId } });
    this.loop.addEventListener("change", () => {
      clock.loop = this.loop.checked;
    });

    this.element = el(
      "div",
      {
        className: "timeline",
        testId: "timeline",
        attrs: { role: "group", "aria-label": t("motion:timeline.ariaLabel") },
      },
      [
        this.play,
        this.scrubber,
        el("div", { className: "time-readout" }, [this.time, this.frame]),
        el("div", { className: "field checkbox-field loop-field" }, [
          this.loop,
          el("label", { text: t("motion:timeline.loop"), attrs: { for: loopId } }),
        ]),
      ],
    );
    // Labelled when there are marks (setKeyTimes): the Morph lab's timeline has none, and its
    // lab does not load the motionKeys catalog.
    this.marks = el("div", { className: "timeline-marks", testId: "timeline-key-marks" });
    this.marks.hidden = true;
    this.element.append(this.marks);
    new ResizeObserver(() => this.placeMarks()).observe(this.scrubber);
    this.element.addEventListener("keydown", (event) => {
      if (
        event.key === " " &&
        event.target !== this.play &&
        !(event.target instanceof HTMLInputElement && event.target.type === "checkbox")
      ) {
        event.preventDefault();
        clock.toggle();
      }
    });
  }

  private onKey(event: KeyboardEvent): void {
    const frame = 1 / this.fps();
    const { clock } = this;
    const steps: Record<string, number> = {
      ArrowLeft: event.shiftKey ? -1 : -frame,
      ArrowDown: event.shiftKey ? -1 : -frame,
      ArrowRight: event.shiftKey ? 1 : frame,
      ArrowUp: event.shiftKey ? 1 : frame,
      PageDown: -1,
      PageUp: 1,
    };
    if (event.key === "Home") clock.seek(0);
    else if (event.key === "End") clock.seek(clock.duration);
    else if (steps[event.key] !== undefined) clock.seek(clock.time + steps[event.key]!);
    else return;
    event.preventDefault();
  }

  /**
   * The timing keys' times (seconds; none for a motion without keys): one mark each under the
   * scrubber, which seeks there when clicked.
   */
  setKeyTimes(times: readonly number[]): void {
    if (times.length === this.keyTimes.length && times.every((time, i) => time === this.keyTimes[i])) return;
    this.keyTimes = [...times];
    if (times.length > 0) {
      this.marks.setAttribute("role", "group");
      this.marks.setAttribute("aria-label", t("motionKeys:keyMarksLabel"));
    }
    this.marks.replaceChildren(
      ...times.map((time, index) => {
        const mark = el("button", {
          className: "timeline-mark",
          testId: `timeline-key-mark-${index}`,
          attrs: {
            type: "button",
            "data-time": String(time),
            title: t("motionKeys:keyMark", { index, time: formatFixed(time, 2) }),
            "aria-label": t("motionKeys:keyMark", { index, time: formatFixed(time, 2) }),
          },
        });
        mark.addEventListener("click", () => {
          this.clock.pause();
          this.clock.seek(time);
        });
        return mark;
      }),
    );
    this.marks.hidden = times.length === 0;
    this.placeMarks();
  }

  /**
   * Puts the marks under the scrubber: the range's thumb (about 16 px) travels over its width
   * less one thumb, so time t is at thumb/2 + (t / T)(width − thumb).
   */
  private placeMarks(): void {
    if (this.keyTimes.length === 0) return;
    const { offsetLeft, offsetTop, offsetWidth, offsetHeight } = this.scrubber;
    const thumb = 16;
    this.marks.style.left = `${offsetLeft}px`;
    this.marks.style.top = `${offsetTop + offsetHeight - 3}px`;
    this.marks.style.width = `${offsetWidth}px`;
    const duration = this.clock.duration || 1;
    this.keyTimes.forEach((time, i) => {
      const mark = this.marks.children[i] as HTMLElement | undefined;
      if (mark)
        mark.style.left = `${thumb / 2 + (Math.min(time, duration) / duration) * (offsetWidth - thumb)}px`;
    });
  }

  /** Shows the clock (after every change of it). */
  update(): void {
    const { clock } = this;
    const playing = clock.playing;
    this.play.textContent = playing ? t("motion:timeline.pause") : t("motion:timeline.play");
    this.play.setAttribute(
      "aria-label",
      playing ? t("motion:timeline.pauseLabel") : t("motion:timeline.playLabel"),
    );
    this.play.setAttribute("aria-pressed", String(playing));
    const max = String(clock.duration);
    if (this.scrubber.max !== max) {
      this.scrubber.max = max;
      this.placeMarks();
    }
    if (this.scrubber.valueAsNumber !== clock.time) this.scrubber.value = String(clock.time);
    this.scrubber.setAttribute(
      "aria-valuetext",
      t("motion:timeline.valueText", {
        time: formatFixed(clock.time, 2),
        duration: formatFixed(clock.duration, 2),
      }),
    );
    this.time.textContent = t("motion:timeline.time", {
      time: formatFixed(clock.time, 2),
      duration: formatFixed(clock.duration, 2),
    });
    this.time.dataset.value = String(clock.time);
    const fps = this.fps();
    this.frame.textContent = t("motion:timeline.frame", {
      frame: Math.round(clock.time * fps),
      frames: Math.round(clock.duration * fps),
    });
    this.loop.checked = clock.loop;
  }
}
