import { drawingToSvg, type Scene, sceneDrawing } from "@animlab/core";
import { translatedDrawing } from "../render/coreTexts.js";
import type { LabKind } from "../state/editableScene.js";
import type { VersionHistory } from "../state/versionHistory.js";
import type { VersionEntry } from "../state/versionRetention.js";
import { clockTime } from "./conflictDialog.js";
import { el } from "./dom.js";
import { formatFixed } from "./format.js";
import "./persistence.css";
import { currentLanguage, t } from "../i18n/index.js";

/** How a version's time reads: "12:03:15" today, "16 Dec, 12:03:15" before. */
function versionTime(ms: number, now = Date.now()): string {
  const day = new Date(ms).toDateString();
  if (day === new Date(now).toDateString()) return clockTime(ms);
  return `${new Date(ms).toLocaleDateString(currentLanguage(), { day: "numeric", month: "short" })}, ${clockTime(ms)}`;
}

/**
 * A picture of a version (an SVG data URL): core's still drawing of a 2D scene, and of an FFD
 * scene core's line drawing of its mesh and lattice (versionFfdThumbnail.ts, fetched with the
 * first one); null for an FFD scene of a mesh file this browser does not have.
 */
async function thumbnailUrl(sceneText: string): Promise<string | null> {
  const scene = JSON.parse(sceneText) as Scene;
  const svg =
    scene.kind === "ffd"
      ? await (await import("./versionFfdThumbnail.js")).ffdThumbnailSvg(sceneText)
      : drawingToSvg(translatedDrawing(sceneDrawing(scene)), scene.title);
  return svg === null ? null : `data:image/svg+xml;charset=utf-8,${encodeURIComponent(svg)}`;
}

/**
 * The "Versions…" panel: the open lab's version history, newest first, each with a picture,
 * its time and why it was kept, and Restore (one undoable step, through `restore`). Pictures
 * are drawn one at a time after the list shows, so a long history opens at once.
 */
export class VersionsPanel {
  readonly element: HTMLDialogElement;
  private readonly list: HTMLOListElement;
  private readonly summary: HTMLParagraphElement;
  private readonly heading: HTMLHeadingElement;
  private generation = 0;

  constructor(
    private readonly versions: VersionHistory,
    private readonly restore: (kind: LabKind, sceneText: string, from: string) => void,
  ) {
    const close = el("button", {
      className: "button",
      text: t("versions.close"),
      testId: "versions-close",
      attrs: { type: "button" },
    });
    close.addEventListener("click", () => this.element.close());
    this.heading = el("h2", { text: t("versions.title"), attrs: { id: "versions-title" } });
    this.summary = el("p", { className: "version-label", testId: "versions-summary" });
    this.list = el("ol", { className: "versions-list", testId: "versions-list" });
    this.element = el(
      "dialog",
      { className: "persistence-dialog", testId: "versions", attrs: { "aria-labelledby": "versions-title" } },
      [this.heading, this.summary, this.list, el("div", { className: "dialog-actions" }, [close])],
    );
    this.element.addEventListener("click", (event) => {
      if (event.target === this.element) this.element.close();
    });
    this.element.addEventListener("close", () => this.generation++);
  }

  get open(): boolean {
    return this.element.open;
  }

  async show(kind: LabKind, labTitle: string): Promise<void> {
    if (!this.element.isConnected) document.body.append(this.element);
    const generation = ++this.generation;
    this.heading.textContent = t("versions.titleOf", { lab: labTitle });
    this.summary.textContent = t("versions.reading");
    this.list.replaceChildren();
    if (!this.element.open) this.element.showModal();
    const entries = await this.versions.list(kind);
    if (generation !== this.generation) return;
    const bytes = entries.reduce((sum, entry) => sum + entry.bytes, 0);
    this.summary.textContent =
      entries.length === 0
        ? t("versions.none")
        : t("versions.summary", {
            count: entries.length,
            kb: formatFixed(bytes / 1024, 0),
            mb: formatFixed(this.versions.budgetBytes / 1024 / 1024, 0),
          });
    const rows = entries.map((entry) => this.row(kind, entry, labTitle));
    this.list.replaceChildren(...rows.map((row) => row.element));
    for (const row of rows) {
      await new Promise((resolve) => setTimeout(resolve, 0)); // one picture at a time
      if (generation !== this.generation) return;
      await row.draw();
    }
  }

  private row(
    kind: LabKind,
    entry: VersionEntry,
    labTitle: string,
  ): { element: HTMLElement; draw: () => Promise<void> } {
    const thumb = el("div", { className: "version-thumb", testId: "version-thumb", text: "…" });
    const time = versionTime(entry.savedAt);
    const restore = el("button", {
      className: "button",
      text: t("versions.restore"),
      testId: "version-restore",
      attrs: { type: "button", title: t("versions.restoreTitle", { lab: labTitle }) },
    });
    restore.addEventListener("click", async () => {
      const record = await this.versions.read(kind, entry.id);
      if (!record) {
        restore.textContent = t("versions.gone");
        restore.disabled = true;
        return;
      }
      this.element.close();
      this.restore(kind, record.scene, t("versions.restoredFrom", { time }));
    });
    const element = el(
      "li",
      { className: "version-row", testId: "version-row", attrs: { "data-id": entry.id } },
      [
        thumb,
        el("div", {}, [
          el("div", { className: "version-time", text: time, testId: "version-time" }),
          el("div", { className: "version-label", text: entry.label ?? t("versions.autosaved") }),
        ]),
        restore,
      ],
    );
    const draw = async () => {
      const record = await this.versions.read(kind, entry.id);
      try {
        const url = record ? await thumbnailUrl(record.scene) : null;
        if (url)
          thumb.replaceChildren(
            el("img", {
              className: "version-thumb",
              attrs: { src: url, alt: t("versions.thumbAlt", { time }) },
            }),
          );
        else thumb.textContent = record ? t("versions.scene3d") : t("versions.goneThumb");
      } catch {
        thumb.textContent = t("versions.noPicture");
      }
    };
    return { element, draw };
  }
}
