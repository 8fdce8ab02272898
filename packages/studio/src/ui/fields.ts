import { t } from "../i18n/index.js";
import { el, uniqueId } from "./dom.js";
import { fieldText } from "./format.js";

/**
 * Labelled form controls for the parameter panel. Each control has a <label> and a stable
 * data-testid. Value callbacks report live changes ("input" events, e.g. while a slider is
 * dragged) and the end of a gesture ("change"), which the panel uses to close an undo group.
 * A callback returns false when the value was refused; the control is then marked invalid.
 */
export interface SliderFieldOptions {
  testId: string;
  label: string;
  min: number;
  max: number;
  step: number;
  /** Upper bound of the number box when it exceeds the slider's (e.g. grain). */
  numberMax?: number;
  hint?: string;
  onInput: (value: number) => boolean;
  onEnd: () => void;
}

export class SliderField {
  readonly element: HTMLElement;
  readonly range: HTMLInputElement;
  readonly number: HTMLInputElement;
  private value = Number.NaN;

  constructor(private readonly options: SliderFieldOptions) {
    const id = uniqueId(options.testId);
    this.range = el("input", {
      testId: `${options.testId}-range`,
      attrs: {
        type: "range",
        id,
        min: String(options.min),
        max: String(options.max),
        step: String(options.step),
      },
    });
    this.number = el("input", {
      testId: `${options.testId}-number`,
      className: "number",
      attrs: {
        type: "number",
        min: String(options.min),
        max: String(options.numberMax ?? options.max),
        step: String(options.step),
        "aria-label": t("toast.numberBox", { label: options.label }),
        inputmode: "decimal",
      },
    });
    const label = el("label", { text: options.label, attrs: { for: id } });
    this.element = el("div", { className: "field slider-field" }, [
      label,
      el("div", { className: "slider-row" }, [this.range, this.number]),
      options.hint ? el("p", { className: "hint", text: options.hint }) : null,
    ]);
    this.range.addEventListener("input", () => this.report(this.range.valueAsNumber));
    this.range.addEventListener("change", () => options.onEnd());
    this.number.addEventListener("input", () => {
      if (this.number.value.trim() === "") return; // still typing ("-", "0.")
      this.report(Number(this.number.value));
    });
    this.number.addEventListener("change", () => {
      this.options.onEnd();
      this.showValue(true); // a refused or empty entry reverts to the scene's value
    });
    // Rounded while not focused, the full value while it is (to read or edit every digit).
    this.number.addEventListener("focus", () => {
      if (Number.isFinite(this.value)) this.number.value = String(this.value);
    });
    this.number.addEventListener("blur", () => this.showValue(false));
  }

  /** Shows the scene's value (leaves a focused number box alone while it reads the same). */
  setValue(value: number): void {
    this.value = value;
    this.showValue(false);
  }

  setDisabled(disabled: boolean): void {
    this.range.disabled = disabled;
    this.number.disabled = disabled;
  }

  private showValue(force: boolean): void {
    const value = this.value;
    this.range.value = String(Math.min(Math.max(value, this.options.min), this.options.max));
    const focused = document.activeElement === this.number;
    const typing = focused && Number(this.number.value) === value;
    if (force || !typing) this.number.value = focused ? String(value) : fieldText(value);
    if (force) this.setInvalid(false);
  }

  private report(value: number): void {
    this.setInvalid(!this.options.onInput(value));
  }

  private setInvalid(invalid: boolean): void {
    if (invalid) this.number.setAttribute("aria-invalid", "true");
    else this.number.removeAttribute("aria-invalid");
  }
}

export interface CheckboxFieldOptions {
  testId: string;
  label: string;
  onChange: (checked: boolean) => void;
}

export class CheckboxField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;

  constructor(options: CheckboxFieldOptions) {
    const id = uniqueId(options.testId);
    this.input = el("input", { testId: options.testId, attrs: { type: "checkbox", id } });
    this.input.addEventListener("change", () => options.onChange(this.input.checked));
    this.element = el("div", { className: "field checkbox-field" }, [
      this.input,
      el("label", { text: options.label, attrs: { for: id } }),
    ]);
  }

  setChecked(checked: boolean): void {
    this.input.checked = checked;
  }
}

export interface SelectFieldOptions<T extends string> {
  testId: string;
  label: string;
  options: readonly { value: T; label: string }[];
  onChange: (value: T) => void;
}

export class SelectField<T extends string> {
  readonly element: HTMLElement;
  readonly select: HTMLSelectElement;
  private values: readonly T[];

  constructor(options: SelectFieldOptions<T>) {
    const id = uniqueId(options.testId);
    this.select = el(
      "select",
      { testId: options.testId, className: "control", attrs: { id } },
      options.options.map((option) => el("option", { text: option.label, attrs: { value: option.value } })),
    );
    this.values = options.options.map((option) => option.value);
    this.select.addEventListener("change", () => {
      const value = this.values.find((v) => v === this.select.value);
      if (value !== undefined) options.onChange(value);
    });
    this.element = el("div", { className: "field select-field" }, [
      el("label", { text: options.label, attrs: { for: id } }),
      this.select,
    ]);
  }

  setValue(value: T): void {
    this.select.value = value;
  }

  /**
   * Replaces the options (e.g. one per keyframe of the scene) when they differ from the shown
   * ones; the selected value is kept if it is still offered.
   */
  setOptions(options: readonly { value: T; label: string }[]): void {
    const shown = [...this.select.options];
    const same =
      shown.length === options.length &&
      options.every((o, i) => shown[i]!.value === o.value && shown[i]!.textContent === o.label);
    if (same) return;
    const selected = this.select.value;
    this.values = options.map((option) => option.value);
    this.select.replaceChildren(
      ...options.map((option) => el("option", { text: option.label, attrs: { value: option.value } })),
    );
    if (this.values.includes(selected as T)) this.select.value = selected;
  }

  setDisabled(disabled: boolean): void {
    this.select.disabled = disabled;
  }
}

export interface TextFieldOptions {
  testId: string;
  label: string;
  maxLength: number;
  onInput: (value: string) => boolean;
  onEnd: () => void;
}

export class TextField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;

  constructor(options: TextFieldOptions) {
    const id = uniqueId(options.testId);
    this.input = el("input", {
      testId: options.testId,
      className: "control",
      attrs: { type: "text", id, maxlength: String(options.maxLength), spellcheck: "false" },
    });
    this.input.addEventListener("input", () => {
      if (options.onInput(this.input.value)) this.input.removeAttribute("aria-invalid");
      else this.input.setAttribute("aria-invalid", "true");
    });
    this.input.addEventListener("change", () => options.onEnd());
    this.element = el("div", { className: "field text-field" }, [
      el("label", { text: options.label, attrs: { for: id } }),
      this.input,
    ]);
  }

  setValue(value: string): void {
    if (this.input.value !== value) this.input.value = value;
  }
}

export interface NumberFieldOptions {
  testId: string;
  label: string;
  step: number;
  onInput: (value: number) => boolean;
  onEnd: () => void;
}

/**
 * A labelled number box (e.g. a control point's coordinate). It shows the value rounded to 3
 * decimals (fieldText) and, while it has focus, in full precision.
 */
export class NumberField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  private value = Number.NaN;

  constructor(options: NumberFieldOptions) {
    const id = uniqueId(options.testId);
    this.input = el("input", {
      testId: options.testId,
      className: "number",
      attrs: { type: "number", id, step: String(options.step), inputmode: "decimal" },
    });
    this.input.addEventListener("input", () => {
      if (this.input.value.trim() === "") return;
      const ok = options.onInput(Number(this.input.value));
      if (ok) this.input.removeAttribute("aria-invalid");
      else this.input.setAttribute("aria-invalid", "true");
    });
    this.input.addEventListener("change", () => {
      options.onEnd();
      this.input.value = Number.isFinite(this.value) ? String(this.value) : "";
      this.input.removeAttribute("aria-invalid");
    });
    // Rounded while not focused, the full value while it is (to read or edit every digit).
    this.input.addEventListener("focus", () => {
      if (Number.isFinite(this.value)) this.input.value = String(this.value);
    });
    this.input.addEventListener("blur", () => {
      this.input.value = fieldText(this.value);
    });
    this.element = el("div", { className: "field number-field" }, [
      el("label", { text: options.label, attrs: { for: id } }),
      this.input,
    ]);
  }

  setValue(value: number): void {
    this.value = value;
    const focused = document.activeElement === this.input;
    const typing = focused && Number(this.input.value) === value;
    if (!typing)
      this.input.value = focused ? (Number.isFinite(value) ? String(value) : "") : fieldText(value);
  }

  setDisabled(disabled: boolean): void {
    this.input.disabled = disabled;
  }
}

export interface SegmentedOption<T> {
  readonly value: T;
  readonly label: string;
  readonly testId: string;
  /** What a screen reader says for it ("Alpha 0 (uniform)"); the label when absent. */
  readonly ariaLabel?: string;
}

export interface SegmentedControlOptions<T> {
  /** The group's name ("Alpha presets"). */
  label: string;
  options: readonly SegmentedOption<T>[];
  onSelect: (value: T) => void;
}

/**
 * A segmented control: a row of mutually exclusive choices (a radio group of buttons). The
 * option matching the scene's value is checked (`setValue`); none is when the value is none of
 * them (e.g. α = 0.3 between the presets). Arrow keys move between options, as in a radio group.
 */
export class SegmentedControl<T> {
  readonly element: HTMLElement;
  private readonly buttons: HTMLButtonElement[];

  constructor(private readonly options: SegmentedControlOptions<T>) {
    this.buttons = options.options.map((option) => {
      const button = el("button", {
        className: "segment",
        text: option.label,
        testId: option.testId,
        attrs: {
          type: "button",
          role: "radio",
          "aria-checked": "false",
          ...(option.ariaLabel ? { "aria-label": option.ariaLabel } : {}),
        },
      });
      button.addEventListener("click", () => options.onSelect(option.value));
      return button;
    });
    this.element = el(
      "div",
      { className: "segmented", attrs: { role: "radiogroup", "aria-label": options.label } },
      this.buttons,
    );
    this.element.addEventListener("keydown", (event) => {
      const step = { ArrowLeft: -1, ArrowUp: -1, ArrowRight: 1, ArrowDown: 1 }[event.key];
      const at = this.buttons.indexOf(document.activeElement as HTMLButtonElement);
      if (step === undefined || at < 0) return;
      event.preventDefault();
      const next = (at + step + this.buttons.length) % this.buttons.length;
      this.buttons[next]!.focus();
      options.onSelect(this.options.options[next]!.value);
    });
  }

  /** Checks the option whose value equals `value` (none if no option does). */
  setValue(value: T | null): void {
    this.options.options.forEach((option, index) => {
      const checked = value !== null && Object.is(option.value, value);
      const button = this.buttons[index]!;
      button.setAttribute("aria-checked", String(checked));
      button.tabIndex = checked || (value === null && index === 0) ? 0 : -1;
    });
  }
}
