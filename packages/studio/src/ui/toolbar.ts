import type { StudioCommands } from "../app/studioCommands.js";
import type { Example } from "../examples.js";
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
      { testId: "examples", className: "menu", attrs: { "aria-label": "Load an example scene" } },
      [
        el("option", { text: "Examples…", attrs: { value: "" } }),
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
      if (example) actions.load(example.scene, `example “${example.title}”`);
    });

    const fileInput = hiddenFileInput("open-file", ".json,application/json", "Scene file to open", (file) => {
      void actions.openFile(file);
    });

    this.undoButton = button("undo", "Undo", "Undo (Ctrl+Z)", () => actions.undo());
    this.redoButton = button("redo", "Redo", "Redo (Ctrl+Shift+Z or Ctrl+Y)", () => actions.redo());
    const group = (label: string, children: Node[]) =>
      el("div", { className: "toolbar-group", attrs: { role: "group", "aria-label": label } }, children);

    const overflowId = "toolbar-overflow";
    const more = el("button", {
      className: "button toolbar-more",
      text: "More",
      testId: "toolbar-more",
      attrs: {
        type: "button",
        "aria-haspopup": "true",
        "aria-controls": overflowId,
        title: "Export and view",
      },
    });
    this.element = el(
      "header",
      { className: "toolbar", attrs: { role: "toolbar", "aria-label": "Studio" } },
      [
        el("div", { className: "brand" }, [el("strong", { text: "animlab" })]),
        labSwitcher,
        group("Scene", [
          menu,
          button("open", "Open…", "Open a scene file (.json); you can also drop one on the page", () =>
            actions.chooseFile(() => fileInput.click()),
          ),
          fileInput,
          button("save", "Save", "Download the scene as JSON", () => actions.save()),
        ]),
        group("History", [this.undoButton, this.redoButton]),
        more,
        el("div", { className: "toolbar-overflow", testId: "toolbar-overflow", attrs: { id: overflowId } }, [
          group("Export", [
            button("export-svg", "Export SVG", "Download the picture as SVG", () => actions.exportSvg()),
            button("export-png", "Export PNG", "Download the picture as PNG", () => {
              actions.exportPng().catch((error: unknown) => actions.status.error(errorMessage(error)));
            }),
            button(
              "export-animation",
              "Export animation…",
              "Export the scene's animation as GIF, WebM, MP4 or PNG frames",
              () => actions.exportAnimation(),
            ),
          ]),
          group("View", [
            button("fit-view", "Fit view", "Fit the view to the whole path", () => actions.fitView()),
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
