import { loadExamples, prefetchExamples } from "../examples.js";
import { t } from "../i18n/index.js";
import { unrestorableAutosaves } from "../labs/autosaveCheck.js";
import type { Lab } from "../labs/lab.js";
import type { LabStartup } from "../labs/labContext.js";
import { LabSet } from "../labs/labSet.js";
import { LAB_ENTRIES } from "../labs/registry.js";
import { LAB_KINDS, type LabKind } from "../state/editableScene.js";
import { readOpenLab } from "../state/openLabMemory.js";
import { studioPersistence } from "../state/persistence.js";
import { browserStorage, localStorageIfAllowed } from "../state/storage.js";
import { askConflict } from "../ui/conflictDialog.js";
import { el } from "../ui/dom.js";
import { installFileDrop } from "../ui/fileDrop.js";
import { FirstStepHint } from "../ui/firstStepHint.js";
import { LabSwitcher } from "../ui/labSwitcher.js";
import { PanelDrawer } from "../ui/panelDrawer.js";
import { installShortcuts, ShortcutsSheet } from "../ui/shortcuts.js";
import { errorMessage, StatusBar } from "../ui/statusBar.js";
import { StorageWarning } from "../ui/storageWarning.js";
import { Toolbar } from "../ui/toolbar.js";
import type { VersionsPanel } from "../ui/versionsPanel.js";
import { LazyStudioCommands } from "./lazyStudioCommands.js";
import { installUnloadGuard } from "./unloadGuard.js";

const WORKSPACE_ID = "lab-workspace";

/**
 * Builds the studio into `root`: the header (lab switcher, toolbar), the open lab's panels
 * and the shared status line, and starts on the lab that was open last (or the Path lab). Only
 * that lab's code is fetched and built at start; each other lab is when first opened
 * (labs/labSet.ts), each on its autosaved scene or its default example, and kept from then on.
 */
export function startStudio(root: HTMLElement): void {
  void openStudio(root);
}

async function openStudio(root: HTMLElement): Promise<void> {
  const status = new StatusBar();
  window.addEventListener("error", (event) =>
    status.error(t("status.unexpected", { message: event.message })),
  );
  window.addEventListener("unhandledrejection", (event) =>
    status.error(t("status.unexpected", { message: errorMessage(event.reason) })),
  );

  const storage = browserStorage();
  const initial: LabKind = (storage && readOpenLab(storage, LAB_KINDS)) || "path";
  const labSet = new LabSet(LAB_ENTRIES);
  // The opened lab's code and messages are fetched while the examples are parsed below.
  labSet.fetch(initial).catch(() => undefined); // a failure is reported by the build below
  const { examples, defaults, errors } = loadExamples();
  labSet.start({ status, storage, examples, defaultScenes: defaults });
  // Tabs, versions, crashes and refused storage (issue 18): state/persistence.ts.
  const persistence = studioPersistence();
  persistence.resolveConflict = askConflict;
  const titleOf = (kind: LabKind) => t(`labs.${kind}.title`);
  // Autosaves the schema refuses are reported at start, for the labs not built yet too.
  const checked = storage
    ? unrestorableAutosaves(
        storage,
        LAB_KINDS.filter((kind) => kind !== initial),
      )
    : [];
  let opened: LabStartup;
  try {
    opened = await labSet.build(initial);
  } catch (error) {
    root.replaceChildren(status.element);
    status.error(t("status.fromError", { from: titleOf(initial), message: errorMessage(error) }));
    return;
  }
  const commands = new LazyStudioCommands(labSet, persistence, initial, status, storage);

  const tabs = LAB_ENTRIES.map(({ kind }) => ({
    kind,
    title: titleOf(kind),
    summary: t(`labs.${kind}.summary`),
  }));
  const switcher = new LabSwitcher(tabs, WORKSPACE_ID, (kind) => commands.switchTo(kind));
  const left = el("aside", {
    className: "side-panel left",
    attrs: { id: "panel-parameters", role: "tabpanel", "aria-label": t("panels.parameters") },
  });
  const stage = el("div", { className: "lab-stage" });
  const right = el("aside", {
    className: "side-panel right",
    attrs: { id: "panel-explain", role: "tabpanel", "aria-label": t("panels.explain") },
  });
  const workspace = el("div", { className: "workspace", attrs: { id: WORKSPACE_ID, role: "tabpanel" } });
  // Below 1280 px the two side panels share a drawer with tabs (ui/panelDrawer.ts).
  const drawer = new PanelDrawer(
    workspace,
    { parameters: "panel-parameters", explain: "panel-explain" },
    localStorageIfAllowed(),
  );
  const uiMemory = localStorageIfAllowed();
  const firstStep = new FirstStepHint(uiMemory);
  workspace.append(
    left,
    el("main", { className: "stage" }, [firstStep.element, stage, status.element]),
    drawer.tabs,
    right,
  );
  const sheet = new ShortcutsSheet();
  const help = el("button", {
    className: "button help-button",
    text: t("toolbar.help"),
    testId: "shortcuts-button",
    attrs: { type: "button", "aria-label": t("toolbar.helpLabel"), title: t("toolbar.helpTitle") },
  });
  help.addEventListener("click", () => sheet.show());
  const versionsButton = el("button", {
    className: "button versions-button",
    text: t("toolbar.versions"),
    testId: "versions-button",
    attrs: { type: "button", title: t("toolbar.versionsTitle") },
  });
  const toolbar = new Toolbar(commands, examples, switcher.element, titleOf, [
    versionsButton,
    drawer.toggle,
    help,
  ]);
  const layout = el("div", { className: "studio" }, [toolbar.element, workspace]);
  // On phones the toolbar has no room for it: Versions… goes into the "More" menu there.
  const phone = window.matchMedia("(max-width: 767.98px)");
  const placeVersions = () => {
    const overflow = toolbar.element.querySelector(".toolbar-overflow");
    if (phone.matches && overflow) overflow.append(versionsButton);
    else toolbar.element.insertBefore(versionsButton, drawer.toggle);
  };
  placeVersions();
  phone.addEventListener("change", placeVersions);
  const storageWarning = new StorageWarning(() => commands.save());
  root.replaceChildren(layout, storageWarning.element);
  if (persistence.versions) {
    const versions = persistence.versions;
    // The panel draws every kind of scene (core's sceneDrawing): fetched when first opened.
    let panel: Promise<VersionsPanel> | undefined;
    const openPanel = async () => {
      const { VersionsPanel } = await import("../ui/versionsPanel.js");
      return new VersionsPanel(versions, (_kind, text, from) => {
        try {
          commands.load(JSON.parse(text), from);
        } catch (error) {
          status.error(t("status.restoreFailed", { from, message: errorMessage(error) }));
        }
      });
    };
    versionsButton.addEventListener("click", () => {
      panel ??= openPanel();
      panel.then(
        (shown) => shown.show(commands.lab.kind, titleOf(commands.lab.kind)),
        (error: unknown) => {
          panel = undefined;
          status.error(t("status.fromError", { from: t("toolbar.versions"), message: errorMessage(error) }));
        },
      );
    });
    persistence.versions.failed.on((error) => status.warning(error.message));
  } else versionsButton.hidden = true;
  persistence.health.on(({ ok, lab, error }) => {
    if (!ok) storageWarning.show(error?.message ?? t("status.saveRefused", { lab: titleOf(lab) }));
    else if (!persistence.storageFailing) storageWarning.hide();
  });
  persistence.followed.on((kind) => status.info(t("status.followed", { lab: titleOf(kind) })));
  // Without storage, any edit made is only in this tab.
  installUnloadGuard(persistence, () => !storage && labSet.built.some((lab) => lab.commands.store.canUndo));
  installShortcuts(commands, sheet);
  installFileDrop(document.body, commands);

  // Only the open lab's panels are in the document, so ids and test ids stay unique.
  const show = (lab: Lab) => {
    status.setHint(lab.hint);
    firstStep.show(lab.kind);
    left.replaceChildren(lab.panels.parameters);
    stage.replaceChildren(lab.panels.stage);
    right.replaceChildren(lab.panels.explain);
    switcher.show(lab.kind);
    layout.dataset.lab = lab.kind;
    workspace.setAttribute("aria-label", titleOf(lab.kind));
  };

  let frame = 0;
  const render = () => {
    frame = 0;
    const lab = commands.lab;
    try {
      lab.render();
    } catch (error) {
      status.error(t("status.drawFailed", { message: errorMessage(error) }));
    }
    const { scene } = lab;
    layout.dataset.dimension = "path" in scene ? String(scene.path.dimension) : "2";
    toolbar.update(lab.commands.store.canUndo, lab.commands.store.canRedo);
    document.title = t("documentTitle", { scene: scene.title, lab: titleOf(lab.kind) });
  };
  const scheduleRender = () => {
    if (frame === 0) frame = requestAnimationFrame(render);
  };
  // A lab built later whose own build refused its autosave (not the schema: reported at start)
  // says so once it is shown.
  const unrestored = new Map<LabKind, Error>();
  const warnedAtStart = new Set(checked.map(({ kind }) => kind));
  const wire = ({ lab, restored, restoreError }: LabStartup) => {
    lab.changed.on(() => {
      if (lab === commands.lab) scheduleRender();
    });
    if (lab !== opened.lab && restored === "invalid" && !warnedAtStart.has(lab.kind))
      unrestored.set(lab.kind, restoreError ?? new Error(""));
  };
  wire(opened);
  labSet.added.on(wire);
  // While a lab's code is fetched (its first opening) the workspace says it is busy.
  commands.loading.on((kind) => {
    if (kind) workspace.setAttribute("aria-busy", "true");
    else workspace.removeAttribute("aria-busy");
    layout.style.cursor = kind ? "progress" : "";
  });
  commands.switched.on((lab) => {
    show(lab);
    scheduleRender();
    const error = unrestored.get(lab.kind);
    if (!error) return;
    unrestored.delete(lab.kind);
    status.warning(t("status.restoreInvalid", { lab: titleOf(lab.kind), message: error.message }));
  });

  show(commands.lab);
  commands.lab.setActive(true);
  render();

  if (opened.restored === "restored") status.info(t("status.restored"));
  const invalid = [
    ...(opened.restored === "invalid"
      ? [{ kind: initial, error: opened.restoreError ?? new Error("") }]
      : []),
    ...checked,
  ].sort((a, b) => LAB_KINDS.indexOf(a.kind) - LAB_KINDS.indexOf(b.kind));
  for (const { kind, error } of invalid) {
    status.warning(t("status.restoreInvalid", { lab: titleOf(kind), message: error.message }));
  }
  if (!storage) storageWarning.show(t("status.storageRefused"));
  if (!storage) status.warning(t("status.autosaveOff"));
  for (const error of errors) status.error(t("status.exampleFailed", { message: error }));
  // The other examples' files, fetched once the first frame is up (the menu then opens at once).
  prefetchExamples();
}
