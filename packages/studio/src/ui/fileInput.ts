import { el } from "./dom.js";

/**
 * A hidden file chooser (a visible button opens it with `.click()`): out of the tab order,
 * named by `label`; each chosen file goes to `onFile`, and the input is cleared so the same
 * file can be chosen again.
 */
export function hiddenFileInput(
  testId: string,
  accept: string,
  label: string,
  onFile: (file: File) => void,
): HTMLInputElement {
  const input = el("input", {
    testId,
    className: "visually-hidden",
    attrs: { type: "file", accept, "aria-label": label, tabindex: "-1" },
  });
  input.addEventListener("change", () => {
    const file = input.files?.[0];
    input.value = "";
    if (file) onFile(file);
  });
  return input;
}
