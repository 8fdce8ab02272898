import type { StudioCommands } from "../app/studioCommands.js";
import type { Example } from "../examples.js";
import { currentLanguage, switchLanguage, t } from "../i18n/index.js";
import type { LabKind } from "../state/editableScene.js";
import { el } from "./dom.js";
import { hiddenFileInput } from "./fileInput.js";
import { errorMessage } from "./statusBar.js";

function button(testId: string, text: string, title: string, onClick: () => void): HTMLButtonElement {
  const node = el("button", { className: "button", text, testId, attrs: { type: "button", title } });
  node.addEventListener("click", onClick);
  return node;
}

/**
 * "中文 / English": switches to the other language (i18n/index.ts: remembered, then a reload
 * that brings the open work back from its autosave). `refused`: storage is refused here.
 */
function languageButton(refused: () => void): HTMLButtonElement {
  const next = currentLanguage() === "zh-CN" ? "en" : "zh-CN";
  const node = button("language", "", t("language.title"), () => {
    if (!switchLanguage(next)) refused();
  });
  // The full label, and a short one for a full toolbar row (styles.css); both in both scripts.
  node.replaceChildren(
    el("span", { className: "language-full", text: t("language.label") }),
    el("span", { className: "language-short", text: t("language.short"), attrs: { "aria-hidden": "true" } }),
  );
  node.setAttribute("aria-label", t("language.label"));
  node.dataset.next = next;
  return node;
}

/**
 * The toolbar: the lab switcher, then Examples (grouped by lab), Open…, Save, Undo, Redo,
 * Export SVG, Export PNG, Export animation…, Fit view, acting on the open lab, and `trailing`
 * (the drawer's "Panels" toggle). Under 1280 px the Export and View groups fold into a "More"
 * menu (styles.css); the buttons are the same elements at every size.
 */
export class Toolbar {
  readonly element: HTMLElement;
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;

  constructor(
    actions: StudioCommands,
    examples: readonly Example[],
    labSwitcher: HTMLElement,
    labTitle: (kind: LabKind) => string,
    trailing: readonly HTMLElement[] = [],
  ) {
    const kinds = [...new Set(examples.map((example) => example.kind))];
    const menu = el(
      "select",
      { testId: "examples", className: "menu", attrs: { "aria-label": t("toolbar.examplesLabel") } },
      [
        el("option", { text: t("toolbar.examples"), attrs: { value: "" } }),
        ...kinds.map((kind) =>
          el(
            "optgroup",
            { attrs: { label: labTitle(kind) } },
            examples
              .filter((example) => example.kind === kind)
              .map((example) => el("option", { text: example.title, attrs: { value: example.id } })),
          ),
        ),
      ],
    );
    menu.addEventListener("change", () => {
      const example = examples.find((e) => e.id === menu.value);
      menu.value = "";
      if (!example) return;
      // The example's file is fetched on its first opening (examples.ts); a refusal is reported.
      example
        .load()
        .then((scene) => actions.load(scene, t("toolbar.exampleFrom", { title: example.title })))
        .catch((error: unknown) =>
          actions.status.error(t("status.exampleFailed", { message: errorMessage(error) })),
        );
    });

    const fileInput = hiddenFileInput(
      "open-file",
      ".json,application/json",
      t("toolbar.openFileLabel"),
      (file) => {
        void actions.openFile(file);
      },
    );

    this.undoButton = button("undo", t("toolbar.undo"), t("toolbar.undoTitle"), () => actions.undo());
    this.redoButton = button("redo", t("toolbar.redo"), t("toolbar.redoTitle"), () => actions.redo());
    const group = (label: string, children: Node[]) =>
      el("div", { className: "toolbar-group", attrs: { role: "group", "aria-label": label } }, children);

    const overflowId = "toolbar-overflow";
    const more = el("button", {
      className: "button toolbar-more",
      text: t("toolbar.more"),
      testId: "toolbar-more",
      attrs: {
        type: "button",
        "aria-haspopup": "true",
        "aria-controls": overflowId,
        title: t("toolbar.moreTitle"),
      },
    });
    this.element = el(
      "header",
      {
        className: "toolbar",
        testId: "toolbar",
        attrs: { role: "toolbar", "aria-label": t("toolbar.ariaLabel") },
      },
      [
        el("div", { className: "brand" }, [el("strong", { text: t("brand") })]),
        labSwitcher,
        group(t("toolbar.groupScene"), [
          menu,
          button("open", t("toolbar.open"), t("toolbar.openTitle"), () =>
            actions.chooseFile(() => fileInput.click()),
          ),
          fileInput,
          button("save", t("toolbar.save"), t("toolbar.saveTitle"), () => actions.save()),
        ]),
        group(t("toolbar.groupHistory"), [this.undoButton, this.redoButton]),
        more,
        el("div", { className: "toolbar-overflow", testId: "toolbar-overflow", attrs: { id: overflowId } }, [
          group(t("toolbar.groupExport"), [
            button("export-svg", t("toolbar.exportSvg"), t("toolbar.exportSvgTitle"), () =>
              actions.exportSvg(),
            ),
            button("export-png", t("toolbar.exportPng"), t("toolbar.exportPngTitle"), () => {
              actions.exportPng().catch((error: unknown) => actions.status.error(errorMessage(error)));
            }),
            button("export-animation", t("toolbar.exportAnimation"), t("toolbar.exportAnimationTitle"), () =>
              actions.exportAnimation(),
            ),
          ]),
          group(t("toolbar.groupView"), [
            button("fit-view", t("toolbar.fitView"), t("toolbar.fitViewTitle"), () => actions.fitView()),
          ]),
          group(t("toolbar.groupLanguage"), [
            languageButton(() => actions.status.warning(t("language.refused"))),
          ]),
        ]),
        ...trailing,
      ],
    );
    const overflow = this.element.querySelector<HTMLElement>(".toolbar-overflow");
    const setMoreOpen = (open: boolean) => {
      more.setAttribute("aria-expanded", String(open));
      if (overflow) overflow.dataset.open = String(open);
    };
    setMoreOpen(false);
    more.addEventListener("click", (event) => {
      event.stopPropagation();
      setMoreOpen(more.getAttribute("aria-expanded") !== "true");
    });
    // Choosing an item, clicking elsewhere or Escape closes the menu.
    overflow?.addEventListener("click", (event) => {
      if ((event.target as Element).closest("button")) setMoreOpen(false);
    });
    document.addEventListener("click", (event) => {
      if (!this.element.contains(event.target as Node)) setMoreOpen(false);
    });
    document.addEventListener("keydown", (event) => {
      if (event.key === "Escape") setMoreOpen(false);
    });
  }

  update(canUndo: boolean, canRedo: boolean): void {
    this.undoButton.disabled = !canUndo;
    this.redoButton.disabled = !canRedo;
  }
}
