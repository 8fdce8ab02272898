import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";

/** One value of the readout: "v = 174.63 units/s", its raw value in data-value. */
export interface ReadoutValue {
  /** Test id suffix and data key: `plot-readout-<key>`. */
  key: string;
  label: string;
  /** Raw value (data-value) and its displayed text. */
  value: number;
  text: string;
  unit?: string;
}

const IDLE = t("motion:plots.idle");

/**
 * The line of values under the pointer, in the plots area's bar: t, s, v, a while a time plot
 * is hovered, U, segment and u, A while A(u) is. Each value is a span with its raw number, so
 * a test reads what the user reads and checks it against core.
 */
export class PlotReadout {
  readonly element: HTMLElement;

  constructor() {
    this.element = el("p", {
      className: "plot-readout",
      testId: "plot-readout",
      attrs: { "aria-live": "polite" },
    });
    this.show(null);
  }

  show(values: readonly ReadoutValue[] | null): void {
    this.element.dataset.active = String(values !== null);
    if (!values) {
      this.element.replaceChildren(el("span", { className: "hint", text: IDLE }));
      return;
    }
    this.element.replaceChildren(
      ...values.map((value) => {
        const span = el("span", { className: "readout-value", testId: `plot-readout-${value.key}` }, [
          el("span", { className: "readout-label", text: `${value.label} = ` }),
          `${value.text}${value.unit ? ` ${value.unit}` : ""}`,
        ]);
        span.dataset.value = String(value.value);
        span.dataset.text = value.text;
        return span;
      }),
    );
  }
}
