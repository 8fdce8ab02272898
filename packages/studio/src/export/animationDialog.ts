import { AnimlabInputError, type Scene } from "@animlab/core";
import {
  ANIMATION_DEFAULTS,
  type AnimationSettings,
  gifTimingWarning,
  sceneAnimations,
  validateAnimationSettings,
} from "@animlab/core/animation";
import { downloadBlob } from "../io/download.js";
import { fileStem } from "../io/fileName.js";
import { el, uniqueId } from "../ui/dom.js";
import { errorMessage } from "../ui/statusBar.js";
import "./animationDialog.css";
import { t } from "../i18n/index.js";
import { formatNumber } from "../ui/format.js";
import { animatedSvgEncoderFactory } from "./animatedSvgEncoder.js";
import type { EncoderFactory, ExportFrameSource } from "./animationEncoder.js";
import { ANIMATION_FORMATS, type AnimationFormat, formatInfo } from "./animationFormats.js";
import { createAviEncoder } from "./aviEncoder.js";
import { exportAnimation, isAbort } from "./exportAnimation.js";
import { createGifEncoder } from "./gifEncoder.js";
import { pngZipEncoderFactory } from "./pngZipEncoder.js";
import { type StudioAnimation, studioAnimations } from "./studioAnimations.js";
import { videoEncoderFactory, videoSupport } from "./videoEncoder.js";

type DialogState = "idle" | "running" | "done" | "cancelled" | "error";

/** The settings fields, named as core's AnimlabInputError names them. */
type NumberFieldName = "fps" | "duration" | "width" | "height";

/**
 * "Export animation…": picks one of the scene's animations (core's registry: the Path lab's τ
 * sweep, the motion, the morph; and a lab's own, drawn by the lab: the FFD lab's lattice
 * animation, studioAnimations), a format (GIF, WebM, MP4, AVI, PNG sequence as a zip), fps,
 * duration, size and loop, and exports the animation's FrameSource with a progress bar and a
 * Cancel button. Settings are checked by core as they are typed; a video codec the browser
 * cannot encode is named and its export disabled. A cancelled or failed export downloads
 * nothing.
 */
/** The export's animations by id in the studio's language (core's own label for any other). */
function animationLabel(id: string, fallback: string): string {
  return id === "tension" || id === "motion" || id === "morph" ? t(`export:animations.${id}`) : fallback;
}

/**
 * "about 3 s left", "about 2 min 5 s left", "less than 1 s left" in the studio's language, with
 * the rounding of core's describeTimeLeft (the CLI's English line); "" for an unknown estimate.
 */
function timeLeft(seconds: number | null): string {
  if (seconds === null || !Number.isFinite(seconds)) return "";
  if (seconds < 1) return t("export:timeLeft.lessThanSecond");
  const whole = Math.round(seconds);
  if (whole < 60) return t("export:timeLeft.seconds", { seconds: whole });
  const minutes = Math.floor(whole / 60);
  const rest = whole % 60;
  return rest === 0
    ? t("export:timeLeft.minutes", { minutes })
    : t("export:timeLeft.minutesSeconds", { minutes, seconds: rest });
}

export class AnimationDialog {
  readonly element: HTMLDialogElement;
  private scene: Scene | null = null;
  private animations: readonly StudioAnimation[] = [];
  private readonly animationSelect: HTMLSelectElement;
  private readonly formatSelect: HTMLSelectElement;
  private readonly numbers: Record<NumberFieldName, HTMLInputElement>;
  private readonly loop: HTMLInputElement;
  private readonly summary: HTMLElement;
  private readonly codecNote: HTMLElement;
  private readonly progress: HTMLProgressElement;
  private readonly progressText: HTMLElement;
  private readonly statusText: HTMLElement;
  private readonly exportButton: HTMLButtonElement;
  private readonly cancelButton: HTMLButtonElement;
  private readonly fieldset: HTMLFieldSetElement;
  private running: AbortController | null = null;
  /** Increases with every settings change, so a late codec check for old settings is ignored. */
  private check = 0;
  private codecOk = true;

  constructor(private readonly onExported: (message: string) => void) {
    this.animationSelect = el("select", { testId: "animation-kind", className: "control" });
    this.formatSelect = el(
      "select",
      { testId: "animation-format", className: "control" },
      ANIMATION_FORMATS.map((format) =>
        el("option", { text: t(`export:formats.${format.id}`), attrs: { value: format.id } }),
      ),
    );
    const number = (name: NumberFieldName, step: string, min: string) =>
      el("input", {
        testId: `animation-${name}`,
        className: "number",
        attrs: { type: "number", step, min, inputmode: "decimal", name },
      });
    this.numbers = {
      fps: number("fps", "any", "1"),
      duration: number("duration", "any", "0"),
      width: number("width", "1", "16"),
      height: number("height", "1", "16"),
    };
    this.loop = el("input", { testId: "animation-loop", attrs: { type: "checkbox" } });

    this.summary = el("p", { className: "animation-summary", testId: "animation-summary" });
    this.codecNote = el("p", { className: "animation-codec-note", testId: "animation-codec-note" });
    this.codecNote.hidden = true;
    this.progress = el("progress", { testId: "animation-progress", attrs: { max: "1", value: "0" } });
    this.progressText = el("span", {
      className: "animation-progress-text",
      testId: "animation-progress-text",
    });
    this.statusText = el("p", {
      className: "animation-status",
      testId: "animation-status",
      attrs: { "aria-live": "polite", role: "status" },
    });
    this.exportButton = el("button", {
      className: "button primary",
      text: t("export:export"),
      testId: "animation-export",
      attrs: { type: "button" },
    });
    this.cancelButton = el("button", {
      className: "button",
      text: t("export:close"),
      testId: "animation-cancel",
      attrs: { type: "button" },
    });

    const row = (label: string, control: HTMLElement, hint?: string) => {
      const id = uniqueId("animation");
      control.id = id;
      return el("div", { className: "animation-row" }, [
        el("label", { text: label, attrs: { for: id } }),
        control,
        hint ? el("span", { className: "hint", text: hint }) : null,
      ]);
    };
    const sizeId = uniqueId("animation-size");
    this.numbers.width.setAttribute("aria-label", t("export:width"));
    this.numbers.height.setAttribute("aria-label", t("export:height"));
    this.fieldset = el("fieldset", { className: "animation-fields" }, [
      row(t("export:animation"), this.animationSelect),
      row(t("export:format"), this.formatSelect),
      row(t("export:fps"), this.numbers.fps),
      row(t("export:duration"), this.numbers.duration),
      el("div", { className: "animation-row" }, [
        el("span", { className: "label", text: t("export:size"), attrs: { id: sizeId } }),
        el("span", { className: "animation-size", attrs: { role: "group", "aria-labelledby": sizeId } }, [
          this.numbers.width,
          "×",
          this.numbers.height,
        ]),
      ]),
      row(t("export:loop"), this.loop, t("export:loopHint")),
    ]);

    this.element = el(
      "dialog",
      {
        className: "animation-dialog",
        testId: "animation-dialog",
        attrs: { "aria-labelledby": "animation-title" },
      },
      [
        el("h2", { text: t("export:title"), attrs: { id: "animation-title" } }),
        this.fieldset,
        this.summary,
        this.codecNote,
        el("div", { className: "animation-progress" }, [this.progress, this.progressText]),
        this.statusText,
        el("div", { className: "animation-buttons" }, [this.cancelButton, this.exportButton]),
      ],
    );

    this.animationSelect.addEventListener("change", () => this.applyTimingDefaults());
    for (const input of [
      this.animationSelect,
      this.formatSelect,
      this.loop,
      ...Object.values(this.numbers),
    ]) {
      input.addEventListener("input", () => this.refresh());
      input.addEventListener("change", () => this.refresh());
    }
    this.exportButton.addEventListener("click", () => void this.run());
    this.cancelButton.addEventListener("click", () => {
      if (this.running) this.running.abort();
      else this.element.close();
    });
    // Escape cancels a running export instead of hiding it.
    this.element.addEventListener("cancel", (event) => {
      if (this.running) {
        event.preventDefault();
        this.running.abort();
      }
    });
    this.setState("idle", "");
  }

  /** Shows the dialog for `scene` (its own size as the default picture size). */
  open(scene: Scene): void {
    if (this.running) return;
    this.scene = scene;
    // A lab's own animation replaces core's of the same id (its frames are the lab's picture).
    const own = studioAnimations(scene);
    this.animations = [...sceneAnimations(scene).filter((a) => !own.some((o) => o.id === a.id)), ...own];
    this.animationSelect.replaceChildren(
      ...this.animations.map((a) =>
        el("option", { text: animationLabel(a.id, a.label), attrs: { value: a.id } }),
      ),
    );
    this.numbers.width.value = String(scene.display.width);
    this.numbers.height.value = String(scene.display.height);
    this.applyTimingDefaults();
    this.resetProgress();
    this.setState("idle", "");
    if (!this.element.isConnected) document.body.append(this.element);
    if (!this.element.open) this.element.showModal();
    this.refresh();
  }

  /** The selected animation's own timing (a motion's duration and fps), else core's defaults. */
  private applyTimingDefaults(): void {
    const scene = this.scene;
    const animation = this.animations.find((a) => a.id === this.animationSelect.value);
    const timing = {
      ...ANIMATION_DEFAULTS,
      ...(scene && animation?.defaults ? animation.defaults(scene) : {}),
    };
    this.numbers.fps.value = String(timing.fps);
    this.numbers.duration.value = String(timing.duration);
    this.loop.checked = timing.loop;
  }

  private get format(): AnimationFormat {
    return formatInfo(this.formatSelect.value as AnimationFormat).id;
  }

  private settings(): AnimationSettings {
    return {
      fps: this.numbers.fps.valueAsNumber,
      duration: this.numbers.duration.valueAsNumber,
      width: this.numbers.width.valueAsNumber,
      height: this.numbers.height.valueAsNumber,
      loop: this.loop.checked,
    };
  }

  /** The frame source of the current settings, or the reason there is none (shown in the summary). */
  private source(): { source: ExportFrameSource } | { problem: string; field?: string } {
    const scene = this.scene;
    const animation = this.animations.find((a) => a.id === this.animationSelect.value);
    if (!scene || !animation)
      return { problem: t("export:noAnimation", { kind: scene?.kind ?? t("export:newScene") }) };
    try {
      return { source: animation.create(scene, this.settings()) };
    } catch (error) {
      if (error instanceof AnimlabInputError) return { problem: error.message, field: error.field };
      return { problem: errorMessage(error) };
    }
  }

  /** Re-checks the settings and the codec after every change. */
  private refresh(): void {
    if (this.running) return;
    const result = this.source();
    for (const [name, input] of Object.entries(this.numbers)) {
      if ("field" in result && result.field === name) input.setAttribute("aria-invalid", "true");
      else input.removeAttribute("aria-invalid");
    }
    const check = ++this.check;
    if ("problem" in result) {
      this.summary.textContent = result.problem;
      this.summary.dataset.valid = "false";
      this.showCodec(null);
      this.updateExportButton(false);
      return;
    }
    const { source } = result;
    const { timing } = validateAnimationSettings(this.settings());
    const warning =
      this.format === "gif" && gifTimingWarning(source.fps) !== null
        ? t("export:gifWarning", { fps: formatNumber(source.fps) })
        : null;
    const summary = t("export:summary", {
      count: source.frameCount,
      width: source.width,
      height: source.height,
      duration: formatNumber(timing.duration, 12),
      fps: formatNumber(source.fps, 12),
    });
    this.summary.textContent = warning ? t("export:withWarning", { summary, warning }) : summary;
    this.summary.dataset.valid = "true";
    this.summary.dataset.frames = String(source.frameCount);
    const format = this.format;
    if (format !== "webm" && format !== "mp4") {
      this.showCodec(null);
      this.updateExportButton(true);
      return;
    }
    this.updateExportButton(false);
    void videoSupport(format, source).then((support) => {
      if (check !== this.check) return; // the settings changed meanwhile
      this.showCodec(support.ok ? null : support.reason);
      this.updateExportButton(support.ok);
    });
  }

  private showCodec(reason: string | null): void {
    this.codecOk = reason === null;
    this.codecNote.hidden = reason === null;
    this.codecNote.textContent = reason ?? "";
  }

  private updateExportButton(ready: boolean): void {
    this.exportButton.disabled = !ready || !this.codecOk || this.running !== null;
  }

  private async run(): Promise<void> {
    const result = this.source();
    const scene = this.scene;
    if (this.running || !scene || "problem" in result) return;
    const { source } = result;
    const format = this.format;
    const info = formatInfo(format);
    const animation = this.animationSelect.value;
    const name = `${fileStem(scene.title)}-${animation}${info.extension}`;
    const controller = new AbortController();
    this.running = controller;
    this.setState("running", t("export:exporting", { name }));
    this.resetProgress(source.frameCount);
    try {
      const blob = await exportAnimation(source, this.encoderFor(format), {
        signal: controller.signal,
        onProgress: ({ done, total, secondsLeft }) => {
          this.progress.value = done;
          this.progress.dataset.done = String(done);
          const left = done < total ? timeLeft(secondsLeft) : "";
          this.progressText.textContent = left
            ? t("export:progressLeft", { done, total, left })
            : t("export:progress", { done, total });
        },
      });
      if (controller.signal.aborted) throw new DOMException("cancelled", "AbortError");
      downloadBlob(blob, name);
      const message = t("export:exported", {
        name,
        count: source.frameCount,
        width: source.width,
        height: source.height,
      });
      this.setState("done", message);
      this.onExported(message);
    } catch (error) {
      if (isAbort(error)) this.setState("cancelled", t("export:cancelled"));
      else this.setState("error", t("export:failed", { message: errorMessage(error) }));
    } finally {
      this.running = null;
      this.fieldset.disabled = false;
      this.cancelButton.textContent = t("export:close");
      this.refresh();
    }
  }

  private encoderFor(format: AnimationFormat): EncoderFactory {
    switch (format) {
      case "gif":
        return createGifEncoder;
      case "webm":
      case "mp4":
        return videoEncoderFactory(format);
      case "avi":
        return createAviEncoder;
      case "png-zip": {
        const { timing } = validateAnimationSettings(this.settings());
        return pngZipEncoderFactory(timing.firstFrame, timing.totalFrames);
      }
      case "svg":
        return animatedSvgEncoderFactory(this.scene!, this.settings());
    }
  }

  private resetProgress(total = 1): void {
    this.progress.max = total;
    this.progress.value = 0;
    this.progress.dataset.done = "0";
    this.progressText.textContent = "";
  }

  private setState(state: DialogState, message: string): void {
    this.element.dataset.state = state;
    this.statusText.dataset.state = state;
    this.statusText.textContent = message;
    const running = state === "running";
    this.fieldset.disabled = running;
    this.cancelButton.textContent = running ? t("export:cancel") : t("export:close");
    this.exportButton.disabled = running || this.exportButton.disabled;
  }
}
